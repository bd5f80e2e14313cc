// The server's pieces in-process: site files, request checks, the pipeline's determinism.

#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "http/subscription.h"
#include "intent/json/json_check.h"
#include "pipeline/pipeline.h"
#include "site/site_config.h"
#include "site_refusal.h"
#include "snapshot/snapshot_json.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer
namespace {

using nlohmann::json;

TEST(Site, DemoParsesWithDefaults) {
  const SiteConfig s = parseSite(demoSiteDocument());
  EXPECT_EQ(s.name, "demo-lab");
  EXPECT_EQ(s.goals.size(), 3u);
  EXPECT_EQ(s.cameras.size(), 2u);
  EXPECT_TRUE(s.simulation.enabled);
  EXPECT_EQ(s.walls.size(), 4u);  // the floor's boundary
  EXPECT_EQ(s.cameras[1].as<SimulatedCameraConfig>()->params.camera, 1);
  EXPECT_EQ(s.cameras[1].as<SimulatedCameraConfig>()->rate_hz, 30.0);
}

TEST(Site, RefusalsNameThePathAndTheReason) {
  json s = demoSiteDocument();
  s["goals"][0]["id"] = 2;
  EXPECT_EQ(refusal(s), "/goals/1/id: duplicate goal id 2");
  s = demoSiteDocument();
  s["floor"]["max"] = json::array({0, 6});
  EXPECT_EQ(refusal(s), "/floor: max must exceed min on both axes");
  s = demoSiteDocument();
  s["cameras"][0]["source"] = "usb";
  EXPECT_EQ(refusal(s), "/cameras/0/source: must be \"simulated\", \"external\", \"replay\", \"frames\" or \"dds\"");
  s = demoSiteDocument();
  s["cameras"][1]["simulated"]["foot"] = json::array({1, nullptr});
  EXPECT_EQ(refusal(s), "/cameras/1/simulated/foot/1: must be a number");
  // A DDS robot's id becomes its topics: DDS refuses a hyphen there, so the site does first.
  s = demoSiteDocument();
  s["robots"] = json::array({{{"id", "youbot-2"}, {"source", "dds"}}});
  EXPECT_EQ(refusal(s).substr(0, 14), "/robots/0/id: ");
  // A DDS camera's id becomes its partition, where '*' would match every camera's.
  s = demoSiteDocument();
  s["cameras"].push_back({{"id", "cam-*"}, {"source", "dds"}});
  EXPECT_EQ(refusal(s).rfind("/cameras/2/id: a DDS camera's id names its partition", 0), 0u) << refusal(s);
  s["cameras"][2]["id"] = "cam-3.left_1";
  EXPECT_EQ(refusal(s), "accepted");
  s = demoSiteDocument();
  s["rates"]["inference_hz"] = 60;
  EXPECT_EQ(refusal(s), "/rates/inference_hz: must not exceed tracking_hz");
  s = demoSiteDocument();
  s.erase("cameras");
  EXPECT_EQ(refusal(s), "/cameras: is required");
  s = demoSiteDocument();
  s["simulation"]["people"] = -1;
  EXPECT_EQ(refusal(s), "/simulation/people: must be in [0, 1000], got -1");
  EXPECT_EQ(refusal(json::array()), ": must be an object");
}

TEST(JsonCheck, PointerEscapes) {
  EXPECT_EQ(childPath("/a", "b/c~d"), "/a/b~1c~0d");
  EXPECT_EQ(childPath("", std::size_t{3}), "/3");
}

TEST(Subscription, ParsesAndFilters) {
  const Subscription s = parseSubscription(json::parse(R"({"agents":["p1"],"fields":["position"],"rate_hz":2})"));
  const json message = {
      {"type", "tick"},
      {"tracks", json::array()},
      {"agents",
       {{{"id", "p1"}, {"position", {1, 2}}, {"goals", json::array()}}, {{"id", "p2"}, {"position", {3, 4}}}}}};
  const json f = filtered(message, s);
  ASSERT_EQ(f["agents"].size(), 1u);
  EXPECT_EQ(f["agents"][0], json({{"id", "p1"}, {"position", {1, 2}}}));
  EXPECT_FALSE(f.contains("tracks"));
  EXPECT_THROW(parseSubscription(json::parse(R"({"rate_hz":-1})")), JsonError);
  EXPECT_THROW(parseSubscription(json::parse(R"({"agents":[3]})")), JsonError);
}

TEST(Pipeline, SameSiteSameSnapshotsAndPosteriorsSumToOne) {
  Pipeline a(parseSite(demoSiteDocument())), b(parseSite(demoSiteDocument()));
  SnapshotPtr sa, sb;
  for (int i = 0; i < 150; ++i) {
    if (auto s = a.tick()) sa = s;
    if (auto s = b.tick()) sb = s;
  }
  ASSERT_TRUE(sa && sb);
  EXPECT_EQ(sa->tick, 50u);
  EXPECT_DOUBLE_EQ(sa->stamp_s, 5.0);
  EXPECT_EQ(*sa->agents_json, *sb->agents_json);
  EXPECT_FALSE(sa->agents.empty());
  for (const auto& agent : sa->agents) {
    double sum = 0.0;
    for (double p : agent.posterior) sum += p;
    EXPECT_NEAR(sum, 1.0, 1e-9);
  }
  EXPECT_TRUE(sa->accuracy.available);
  EXPECT_EQ(sa->accuracy.truth_people, 6u);
  EXPECT_GE(sa->accuracy.matched_people, 3u);
}

TEST(Pipeline, TheDemoRobotDrivesItsClockwiseCycleThroughThePlannerAndBase) {
  // 90 s of site time: the robot (planner + omnidirectional base, as a real one) visits every
  // goal, never faster than its 0.6 m/s.
  const SiteConfig site = parseSite(demoSiteDocument());
  Pipeline p(site);
  std::set<std::uint64_t> visited;
  double fastest = 0.0, fastest_command = 0.0;
  for (int i = 0; i < 90 * 30; ++i) {
    const auto s = p.tick();
    if (!s) continue;
    for (const auto& a : s->agents) {
      if (!a.robot) continue;
      fastest = std::max(fastest, norm(a.velocity));
      // The planner's command travels with the robot's pose (and so into recordings).
      ASSERT_TRUE(a.command.has_value()) << "the demo robot's agent carries its command";
      fastest_command = std::max(fastest_command, norm(*a.command));
      for (const auto& g : site.goals)
        if (norm(a.position - g.position) < g.radius_m + 0.3) visited.insert(static_cast<std::uint64_t>(g.id));
    }
  }
  EXPECT_EQ(visited.size(), site.goals.size());
  EXPECT_LE(fastest, site.robots.front().speed_mps + 1e-9);
  EXPECT_LE(fastest_command, site.robots.front().speed_mps + 1e-9);
  EXPECT_GT(fastest_command, 0.3);
}

TEST(Pipeline, PostedDetectionsAreBoundedAndNewGoalsRestartInference) {
  Pipeline p(parseSite(demoSiteDocument()));
  PostedDetections d;
  d.camera = 0;
  d.points_m.assign(Pipeline::kMaxPendingPoints, Vec2{2, 2});
  EXPECT_TRUE(p.post(d));
  d.points_m.assign(1, Vec2{2, 2});
  EXPECT_FALSE(p.post(d));  // the camera's queue is full until the next tick
  p.tick();
  EXPECT_TRUE(p.post(d));
  p.setGoals({{5, "a", {1, 1}, 0.5}, {6, "b", {7, 5}, 0.5}});
  SnapshotPtr s;
  for (int i = 0; i < 30; ++i)
    if (auto n = p.tick()) s = n;
  ASSERT_TRUE(s);
  ASSERT_EQ(s->goals.size(), 2u);
  for (const auto& a : s->agents) {
    EXPECT_EQ(a.posterior.size(), 2u);
    EXPECT_TRUE(a.most_likely_goal == 5 || a.most_likely_goal == 6);
  }
}

}  // namespace
}  // namespace intent::server

namespace intent::server {
namespace {

TEST(Snapshot, SerialisedOnceMatchesTheDocuments) {
  Pipeline p(parseSite(demoSiteDocument()));
  SnapshotPtr s;
  for (int i = 0; i < 60; ++i)
    if (auto n = p.tick()) s = n;
  ASSERT_TRUE(s);
  EXPECT_EQ(nlohmann::json::parse(*s->agents_json), agentsJson(*s));
  EXPECT_EQ(nlohmann::json::parse(*s->tracks_json), tracksJson(*s));
  EXPECT_EQ(nlohmann::json::parse(*s->stream_json), streamJson(*s));
  EXPECT_EQ(streamDocument(*s), streamJson(*s));
}

}  // namespace
}  // namespace intent::server
