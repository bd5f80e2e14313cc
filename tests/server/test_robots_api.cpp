// /v1/robots against the real intentd: the demo's simulated robot (no DDS needed), and an
// external DDS robot added with --robot (over the loopback DDS configuration; skipped when DDS
// cannot start). The robot's motion over DDS is tests/dds/multiprocess_test.py's.

#include <gtest/gtest.h>

#include <memory>

#include "test_support.h"

namespace intent::test {
namespace {

using nlohmann::json;

TEST(RobotsApi, SimulatedRobotsAreListedButNotCommandable) {
  ServerProcess s({"--demo", "--port", "0"}, {{"INTENT_TOKEN", kToken}});
  ASSERT_TRUE(
      waitUntil([&] { return !json::parse(get(s, "/v1/agents").body)["agents"].empty(); }, std::chrono::seconds(5)));
  const json robots = json::parse(get(s, "/v1/robots").body)["robots"];
  ASSERT_EQ(robots.size(), 1u);
  EXPECT_EQ(robots[0]["id"], "youbot-1");
  EXPECT_EQ(robots[0]["source"], "simulated");
  EXPECT_EQ(get(s, "/v1/robots/youbot-1").status, 200);
  EXPECT_EQ(get(s, "/v1/robots/nobody").status, 404);
  EXPECT_EQ(send(s, "POST", "/v1/robots/youbot-1/goal", R"({"position":[2,2]})").status, 401);
  EXPECT_EQ(send(s, "POST", "/v1/robots/youbot-1/goal", R"({"position":[2,2]})", "wrong").status, 401);
  EXPECT_EQ(send(s, "POST", "/v1/robots/nobody/goal", R"({"position":[2,2]})", kToken).status, 404);
  EXPECT_EQ(send(s, "POST", "/v1/robots/youbot-1/goal", R"({"position":[2,2]})", kToken).status, 409);
  EXPECT_EQ(send(s, "POST", "/v1/robots/youbot-1/stop", "", kToken).status, 409);
  EXPECT_EQ(send(s, "DELETE", "/v1/robots", "", kToken).status, 405);
  EXPECT_EQ(send(s, "GET", "/v1/robots/youbot-1/goal", "").status, 405);
  EXPECT_EQ(get(s, "/v1/robots/youbot-1/dance").status, 404);
}

TEST(RobotsApi, DdsRobotGoalsAreCheckedAndStopIsImmediate) {
  std::unique_ptr<ServerProcess> s;
  try {
    s = std::make_unique<ServerProcess>(
        std::vector<std::string>{"--demo", "--robot", "yb", "--port", "0"},
        std::map<std::string, std::string>{
            {"INTENT_TOKEN", kToken},
            {"CYCLONEDDS_URI", "file://" + sourceDir() + "/tests/dds/cyclonedds-loopback.xml"}});
  } catch (const std::exception& e) {
    GTEST_SKIP() << "intentd with DDS did not start here: " << e.what();
  }
  const auto goal = [&](const std::string& body) { return send(*s, "POST", "/v1/robots/yb/goal", body, kToken); };
  EXPECT_EQ(goal(R"({"position":[2,2]})").status, 202);
  const json r = json::parse(get(*s, "/v1/robots/yb").body);
  EXPECT_EQ(r["source"], "dds");
  EXPECT_EQ(r["plan"], "single");
  EXPECT_EQ(r["goal"], json::array({2.0, 2.0}));
  EXPECT_FALSE(r["connected"]);                           // no robot process: no pose
  EXPECT_EQ(goal(R"({"position":[-1,2]})").status, 400);  // off the 8 x 6 m floor
  EXPECT_EQ(goal(R"({"position":[2]})").status, 400);
  EXPECT_EQ(goal(R"({"goal":"desk"})").status, 202);
  EXPECT_EQ(goal(R"({"goal":2})").status, 202);
  EXPECT_EQ(goal(R"({"goal":"moon"})").status, 400);
  EXPECT_EQ(goal(R"({"plan":"cycle"})").status, 202);
  EXPECT_EQ(json::parse(get(*s, "/v1/robots/yb").body)["plan"], "cycle");
  EXPECT_EQ(goal(R"({"plan":"dance"})").status, 400);
  EXPECT_EQ(goal(R"({"plan":"cycle","position":[1,1]})").status, 400);
  EXPECT_EQ(goal(R"({})").status, 400);
  EXPECT_EQ(goal("not json").status, 400);
  EXPECT_EQ(send(*s, "POST", "/v1/robots/yb/stop", "", kToken).status, 202);
  const json stopped = json::parse(get(*s, "/v1/robots/yb").body);
  EXPECT_EQ(stopped["plan"], "stop");
  EXPECT_TRUE(stopped["goal"].is_null());
  EXPECT_EQ(stopped["command"], json::array({0.0, 0.0}));
  EXPECT_NE(get(*s, "/metrics").body.find("intent_dds_commands_sent_total"), std::string::npos);
}

}  // namespace
}  // namespace intent::test
