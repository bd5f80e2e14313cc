// The pipeline's DDS inputs, in-process: a "dds" camera's beliefs become tracks like an
// in-process camera's, and a DDS robot's pose makes it an agent of kind robot and absorbs the
// camera track on it.

#include <gtest/gtest.h>

#include "intent/json/json_check.h"
#include "pipeline/pipeline.h"
#include "site/site_config.h"

namespace {

using namespace intent;
using namespace intent::server;
using intent::json_check::JsonError;

nlohmann::json ddsSite() {
  return {
      {"name", "dds"},
      {"floor", {{"min", {0, 0}}, {"max", {10, 10}}}},
      {"goals", {{{"id", 1}, {"name", "a"}, {"position", {1, 1}}}, {{"id", 2}, {"name", "b"}, {"position", {9, 9}}}}},
      {"cameras", {{{"id", "remote"}, {"source", "dds"}}}},
      {"robots", {{{"id", "yb"}, {"source", "dds"}}}},
      {"rates", {{"tracking_hz", 10}, {"inference_hz", 10}}}};
}

tracking::Belief personAt(Vec2 p) {
  tracking::Belief b;
  tracking::BeliefComponent c;
  c.gaussian = {1.0, p, {0.02, 0.0, 0.02}};
  b.components = {c};
  return b;
}

TEST(PipelineDds, RemoteBeliefsAreFusedAndRobotPosesJoinTheAgents) {
  Pipeline p(parseSite(ddsSite()));
  SnapshotPtr s;
  for (int i = 0; i < 20; ++i) {
    auto b = personAt({3.0 + 0.05 * i, 5.0});
    b.stamp_s = 100.0 + 0.1 * i;  // the camera's own clock, one frame per tick (a repeated stamp is data already fused)
    b.components.push_back(personAt({7.0, 2.0}).components[0]);  // the camera sees the robot too
    p.receiveBelief(0, b);
    p.setRobotPose("yb", {7.0, 2.0});
    s = p.tick();
  }
  ASSERT_TRUE(s);
  int people = 0, robots = 0;
  for (const auto& a : s->agents) {
    if (a.robot) {
      ++robots;
      EXPECT_EQ(a.id, "yb");
      EXPECT_EQ(a.position.x, 7.0);
    } else {
      ++people;
      EXPECT_NEAR(a.position.y, 5.0, 0.3);
    }
  }
  EXPECT_EQ(people, 1) << "the track on the robot is the robot, not a second person";
  EXPECT_EQ(robots, 1);
  ASSERT_EQ(s->cameras.size(), 1u);
  EXPECT_TRUE(s->cameras[0].live);
  EXPECT_EQ(s->cameras[0].source, "dds");

  // Silence: the camera goes stale, the robot leaves the agents.
  for (int i = 0; i < 20; ++i) s = p.tick();
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->cameras[0].live);
  for (const auto& a : s->agents) EXPECT_FALSE(a.robot);
  EXPECT_THROW(p.setRobotPose("nobody", {}), std::invalid_argument);
  EXPECT_THROW(p.receiveBelief(5, personAt({1, 1})), std::invalid_argument);
}

TEST(PipelineDds, SiteRefusesUnknownSources) {
  auto doc = ddsSite();
  doc["robots"][0]["source"] = "carrier-pigeon";
  EXPECT_THROW(parseSite(doc), JsonError);
  doc = ddsSite();
  doc["cameras"][0]["source"] = "telepathy";
  EXPECT_THROW(parseSite(doc), JsonError);
  // A DDS robot needs no simulated camera (a simulated one does).
  EXPECT_NO_THROW(parseSite(ddsSite()));
  doc = ddsSite();
  doc["robots"][0].erase("source");
  EXPECT_THROW(parseSite(doc), JsonError);
}

}  // namespace
