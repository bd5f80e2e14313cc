// The pipeline as a function of its site and its inputs, in-process: feeding a live run's
// recorded TickInputs (through their JSON form, as --reprocess reads them from a file) into a
// fresh pipeline gives the same snapshots, byte for byte, clock and arrival ticks alike.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pipeline/pipeline.h"
#include "recording/session_record.h"
#include "site/site_config.h"

namespace intent::server {
namespace {

TEST(Reprocess, RecordedInputsReproduceTheLiveOutputs) {
  Pipeline live(parseSite(demoSiteDocument()));
  std::vector<std::string> camera_ids;
  for (const auto& c : live.site().cameras) camera_ids.push_back(c.id);
  std::vector<std::string> recorded;  // the inputs as the recorder writes them
  std::vector<std::string> outputs;
  for (int i = 0; i < 150; ++i) {  // 5 s of site time, 50 inference ticks
    const auto s = live.tick();
    recorded.push_back(recording::inputsJson(live.lastInputs(), camera_ids).dump());
    if (s) outputs.push_back(*s->agents_json + *s->tracks_json);
  }
  ASSERT_EQ(outputs.size(), 50u);

  Pipeline again(parseSite(demoSiteDocument()));
  std::vector<std::string> replayed;
  for (const auto& text : recorded) {
    const auto s = again.tick(recording::inputsFromJson(nlohmann::json::parse(text)));
    if (s) replayed.push_back(*s->agents_json + *s->tracks_json);
  }
  ASSERT_EQ(replayed.size(), outputs.size());
  for (std::size_t i = 0; i < outputs.size(); ++i) EXPECT_EQ(replayed[i], outputs[i]) << "inference tick " << i + 1;
  // Something was tracked, or the comparison would prove little.
  EXPECT_NE(outputs.back().find("\"p1\""), std::string::npos);
}

// A live session with a detector posting to an external camera: most posts get an arrival tick
// of their own between clock ticks, some are merged into a clock tick (arrived just before it).
TEST(Reprocess, ASessionWithArrivalTicksIsReproducedExactly) {
  nlohmann::json doc = demoSiteDocument();
  doc["cameras"].push_back({{"id", "door"}, {"source", "external"}});
  Pipeline live(parseSite(doc));
  std::vector<std::string> camera_ids;
  for (const auto& c : live.site().cameras) camera_ids.push_back(c.id);
  std::vector<std::string> recorded, outputs;
  std::size_t arrival_ticks = 0;
  const auto take = [&](const SnapshotPtr& s) {
    recorded.push_back(recording::inputsJson(live.lastInputs(), camera_ids).dump());
    if (s) outputs.push_back(*s->stream_json);  // all of it: agents, tracks, cameras, stamps
  };
  for (int i = 0; i < 150; ++i) {
    take(live.tick());         // clock tick i + 1; inference on every third
    if (i % 3 == 0) continue;  // the detector at 20 Hz against the clock's 30
    PostedDetections d;
    d.camera = 2;
    d.stamp_s = 100.0 + i;
    d.points_m = {{6.0 + 0.01 * i, 4.0}};  // somebody walking past the door
    ASSERT_TRUE(live.post(d));
    if (i % 3 == 2) continue;  // taken by the next clock tick, which runs no inference
    // An irregular fraction of the period, as wall-clock instants fall.
    const double phase = 0.1 + 0.8 * ((i * 37) % 100) / 100.0;
    take(live.tickOnArrival(live.time() + phase * (live.nextClockStamp() - live.time())));
    ++arrival_ticks;
  }
  take(live.tick());  // takes the last post
  ASSERT_EQ(arrival_ticks, 50u);
  ASSERT_EQ(outputs.size(), 150u) << "inference ticks plus every tick that took a post";

  Pipeline again(parseSite(doc));
  std::vector<std::string> replayed;
  for (const auto& text : recorded) {
    const auto s = again.tick(recording::inputsFromJson(nlohmann::json::parse(text)));
    if (s) replayed.push_back(*s->stream_json);
  }
  ASSERT_EQ(replayed.size(), outputs.size());
  for (std::size_t i = 0; i < outputs.size(); ++i) EXPECT_EQ(replayed[i], outputs[i]) << "snapshot " << i + 1;
  EXPECT_NE(outputs.back().find("\"p1\""), std::string::npos);
}

TEST(Reprocess, InputsSurviveTheirJsonFormExactly) {
  Pipeline live(parseSite(demoSiteDocument()));
  for (int i = 0; i < 10; ++i) live.tick();
  const TickInputs& in = live.lastInputs();
  const TickInputs out = recording::inputsFromJson(nlohmann::json::parse(recording::inputsJson(in, {}).dump()));
  ASSERT_EQ(out.cameras.size(), in.cameras.size());
  for (std::size_t c = 0; c < in.cameras.size(); ++c) {
    ASSERT_EQ(out.cameras[c].detections.size(), in.cameras[c].detections.size());
    for (std::size_t d = 0; d < in.cameras[c].detections.size(); ++d) {
      EXPECT_EQ(out.cameras[c].detections[d].ground_m.x, in.cameras[c].detections[d].ground_m.x);  // bitwise
      EXPECT_EQ(out.cameras[c].detections[d].ground_covariance_m2.xy,
                in.cameras[c].detections[d].ground_covariance_m2.xy);
    }
  }
  ASSERT_EQ(out.robots.size(), 1u);
  EXPECT_EQ(out.robots[0].id, "youbot-1");
  EXPECT_EQ(out.robots[0].velocity.y, in.robots[0].velocity.y);
  EXPECT_EQ(out.stamp_s, in.stamp_s);
  EXPECT_TRUE(out.on_clock);
  EXPECT_FALSE(out.arrived);
  // A recording from before arrival ticks: every tick on the clock.
  nlohmann::json old = recording::inputsJson(in, {});
  old.erase("on_clock");
  old.erase("arrived");
  EXPECT_TRUE(recording::inputsFromJson(old).on_clock);
}

}  // namespace
}  // namespace intent::server
