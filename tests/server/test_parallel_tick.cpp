// The pipeline's tick on several workers gives the serial tick's results bit for bit: the
// concourse bench site (tests/bench/sites/concourse1000.json, 32 simulated cameras, 20 goals,
// 4 robots) with fewer people, every snapshot's published bytes compared.

#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "intent/runtime/thread_pool.h"
#include "pipeline/pipeline.h"
#include "site/site_config.h"
#include "snapshot/snapshot_json.h"

namespace intent::server {
namespace {

using nlohmann::json;

json concourse(std::size_t people) {
  json doc = json::parse(std::ifstream(std::string(INTENT_SOURCE_DIR) + "/tests/bench/sites/concourse1000.json"));
  doc["simulation"]["people"] = people;
  return doc;
}

TEST(ParallelTick, SameBytesOnOneTwoAndThreeWorkers) {
  const SiteConfig site = parseSite(concourse(160));
  Pipeline serial(site), two(site), three(site);
  two.setExecutor(std::make_unique<runtime::ThreadPool>(2));
  three.setExecutor(std::make_unique<runtime::ThreadPool>(3));
  std::size_t compared = 0, agents = 0;
  for (int i = 0; i < 30; ++i) {
    const SnapshotPtr a = serial.tick(), b = two.tick(), c = three.tick();
    ASSERT_EQ(a == nullptr, b == nullptr);
    ASSERT_EQ(a == nullptr, c == nullptr);
    if (!a) continue;
    ASSERT_EQ(*a->stream_json, *b->stream_json) << "tick " << i;
    ASSERT_EQ(*a->stream_json, *c->stream_json) << "tick " << i;
    ASSERT_EQ(*a->agents_json, *c->agents_json);
    ASSERT_EQ(*a->tracks_json, *c->tracks_json);
    agents = a->agents.size();
    ++compared;
  }
  EXPECT_EQ(compared, 30u);  // 10 Hz with inference on every tick: each one publishes
  EXPECT_GT(agents, 80u);    // people were tracked and inferred, not an empty site compared
}

TEST(ParallelTick, JoinedDocumentsAreTheDocumentsDumped) {
  Pipeline p(parseSite(concourse(60)));
  p.setExecutor(std::make_unique<runtime::ThreadPool>(2));
  SnapshotPtr s;
  for (int i = 0; i < 15; ++i) s = p.tick();
  ASSERT_TRUE(s);
  ASSERT_FALSE(s->agents.empty());
  EXPECT_EQ(*s->agents_json, agentsJson(*s).dump());
  EXPECT_EQ(*s->tracks_json, tracksJson(*s).dump());
  EXPECT_EQ(*s->stream_json, streamJson(*s).dump());
  EXPECT_EQ(streamDocument(*s), streamJson(*s));
}

TEST(Site, FieldOfViewOnlyForExternalAndDdsCameras) {
  json doc = concourse(10);
  doc["cameras"][0]["field_of_view"] = {{"min", {0, 0}}, {"max", {5, 5}}};
  try {
    parseSite(doc);
    FAIL() << "a simulated camera's field_of_view at the camera's level was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("field_of_view"), std::string::npos) << e.what();
  }
  doc["cameras"][0] = {{"id", "door"}, {"source", "dds"}, {"field_of_view", {{"min", {0, 0}}, {"max", {5, 5}}}}};
  EXPECT_TRUE(parseSite(doc).cameras[0].as<DdsCameraConfig>()->field_of_view.has_value());
}

}  // namespace
}  // namespace intent::server
