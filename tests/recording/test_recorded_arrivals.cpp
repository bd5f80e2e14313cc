// What reaches the pipeline between ticks (a new goal set, DDS beliefs, DDS robot poses) is part
// of the next tick's recorded inputs, and a reprocess that feeds them back, through their JSON
// form as --reprocess reads them, gives the live outputs byte for byte. Without them it would
// not: each test also checks that leaving them out changes the outputs, so that the equality
// proves something.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "intent/data/goals_json.h"
#include "pipeline/pipeline.h"
#include "recording/session_record.h"
#include "site/site_config.h"

namespace intent::server {
namespace {

using nlohmann::json;

std::vector<std::string> cameraIds(const Pipeline& p) {
  std::vector<std::string> ids;
  for (const auto& c : p.site().cameras) ids.push_back(c.id);
  return ids;
}

std::string outputs(const SnapshotPtr& s) {
  return *s->stream_json + data::goalsJson(s->goals).dump();  // agents, tracks, cameras; goals
}

// Reprocesses recorded inputs (JSON text, one per tick) through a fresh pipeline on site.
std::vector<std::string> reprocess(const json& site, const std::vector<std::string>& recorded) {
  Pipeline again(parseSite(site));
  std::vector<std::string> out;
  for (const auto& text : recorded)
    if (const auto s = again.tick(recording::inputsFromJson(json::parse(text)))) out.push_back(outputs(s));
  return out;
}

// Two reprocessings of the recording agree with each other and with the live outputs.
void expectReprocessEqualsLive(const json& site, const std::vector<std::string>& recorded,
                               const std::vector<std::string>& live_out) {
  const auto first = reprocess(site, recorded);
  const auto second = reprocess(site, recorded);
  ASSERT_EQ(first.size(), live_out.size());
  for (std::size_t i = 0; i < live_out.size(); ++i) EXPECT_EQ(first[i], live_out[i]) << "snapshot " << i + 1;
  EXPECT_EQ(first, second);
}

// The recording with these keys taken out of every tick's inputs.
std::vector<std::string> withoutKeys(const std::vector<std::string>& recorded, const std::vector<std::string>& keys) {
  std::vector<std::string> stripped;
  for (const auto& text : recorded) {
    json j = json::parse(text);
    for (const auto& k : keys) j.erase(k);
    stripped.push_back(j.dump());
  }
  return stripped;
}

std::vector<inference::Goal> twoNewGoals() {
  return {{7, "north door", {4.0, 5.5}, 0.5}, {8, "south door", {4.0, 0.5}, 0.5}};
}

TEST(RecordedArrivals, AGoalChangeMidwayIsReplayedAtItsTick) {
  const json site = demoSiteDocument();
  Pipeline live(parseSite(site));
  std::vector<std::string> recorded, live_out;
  for (int i = 0; i < 150; ++i) {
    if (i == 60) live.setGoals(twoNewGoals());  // PUT /v1/goals between two ticks
    const auto s = live.tick();
    const json in = recording::inputsJson(live.lastInputs(), cameraIds(live));
    EXPECT_EQ(in.contains("goals"), i == 60) << "tick " << i + 1;  // only on the tick after the change
    recorded.push_back(in.dump());
    if (s) live_out.push_back(outputs(s));
  }
  ASSERT_EQ(live_out.size(), 50u);
  EXPECT_NE(live_out.back().find("north door"), std::string::npos) << "the new goals are served";

  expectReprocessEqualsLive(site, recorded, live_out);

  // Without the recorded change the reprocess goes on with the old goals.
  const auto without = reprocess(site, withoutKeys(recorded, {"goals"}));
  EXPECT_NE(without.back(), live_out.back());
  EXPECT_EQ(without.back().find("north door"), std::string::npos);
}

json ddsSite() {
  return {
      {"name", "dds"},
      {"floor", {{"min", {0, 0}}, {"max", {10, 10}}}},
      {"goals", {{{"id", 1}, {"name", "a"}, {"position", {1, 1}}}, {{"id", 2}, {"name", "b"}, {"position", {9, 9}}}}},
      {"cameras", {{{"id", "remote"}, {"source", "dds"}}}},
      {"robots", {{{"id", "yb"}, {"source", "dds"}}}},
      {"rates", {{"tracking_hz", 30}, {"inference_hz", 10}}}};
}

tracking::Belief peopleAt(double t) {
  tracking::Belief b;
  b.stamp_s = t;
  for (const Vec2 p : {Vec2{2.0 + 0.4 * t, 5.0}, Vec2{8.0, 1.0 + 0.3 * t}}) {
    tracking::BeliefComponent c;
    c.gaussian = {0.5, p, {0.02, 0.001, 0.03}};
    c.velocity_mps = {0.4, 0.0};
    c.appearance = {0.25, 0.5, 0.25};
    b.components.push_back(c);
  }
  return b;
}

TEST(RecordedArrivals, DdsBeliefsAndRobotPosesAreReplayedAtTheirTicks) {
  const json site = ddsSite();
  Pipeline live(parseSite(site));
  std::vector<std::string> recorded, live_out;
  std::size_t beliefs = 0, poses = 0;
  for (int i = 0; i < 120; ++i) {
    const double t = live.time();
    // Irregular, as a network delivers them: none on some ticks, two on others.
    if (i % 3 != 1) {
      EXPECT_TRUE(live.receiveBelief(0, peopleAt(t)));
      ++beliefs;
    }
    if (i % 7 == 0) {
      EXPECT_TRUE(live.receiveBelief(0, peopleAt(t + 0.01)));
      ++beliefs;
    }
    if (i % 2 == 0 && i < 90) {  // then the robot falls silent and goes stale
      EXPECT_TRUE(live.setRobotPose("yb", {5.0 + 0.01 * i, 5.0}));
      ++poses;
    }
    const auto s = live.tick();
    recorded.push_back(recording::inputsJson(live.lastInputs(), cameraIds(live)).dump());
    if (s) live_out.push_back(outputs(s));
  }
  std::size_t recorded_beliefs = 0, recorded_poses = 0;
  for (const auto& text : recorded) {
    const json j = json::parse(text);
    recorded_beliefs += j.value("beliefs", json::array()).size();
    recorded_poses += j.value("robot_poses", json::array()).size();
  }
  EXPECT_EQ(recorded_beliefs, beliefs);
  EXPECT_EQ(recorded_poses, poses);
  // 40 inference ticks, and every other tick that took a belief publishes a snapshot too.
  ASSERT_GT(live_out.size(), 40u);
  EXPECT_NE(live_out[20].find("\"yb\""), std::string::npos) << "the DDS robot is an agent";
  EXPECT_NE(live_out[20].find("\"p1\""), std::string::npos) << "the remote camera's people are tracked";

  expectReprocessEqualsLive(site, recorded, live_out);

  const auto without = reprocess(site, withoutKeys(recorded, {"beliefs", "robot_poses"}));
  EXPECT_EQ(without[20].find("\"yb\""), std::string::npos);
  EXPECT_EQ(without[20].find("\"p1\""), std::string::npos);
}

TEST(RecordedArrivals, BeliefsAndPosesSurviveTheirJsonFormExactly) {
  TickInputs in;
  in.tick = 3;
  in.stamp_s = 0.1;
  in.cameras.resize(1);
  in.beliefs.push_back({0, peopleAt(1.0 / 3.0)});  // a stamp with no short decimal form
  in.robot_poses.push_back({"yb", {0.1 + 0.2, 1.0 / 7.0}, {-0.3, 2.0 / 3.0}, 1e9 + 1.0 / 3.0});
  in.robot_poses.push_back({"yb", {1.0, 1.0}, {0.0, 0.0}, std::nullopt});  // a pose with no stamp of its own
  in.goals = twoNewGoals();
  const json j = recording::inputsJson(in, {"remote"});
  EXPECT_EQ(j["beliefs"][0]["camera_id"], "remote");
  const TickInputs out = recording::inputsFromJson(json::parse(j.dump()));
  ASSERT_EQ(out.beliefs.size(), 1u);
  const auto& a = in.beliefs[0].belief;
  const auto& b = out.beliefs[0].belief;
  EXPECT_EQ(out.beliefs[0].camera, 0u);
  EXPECT_EQ(b.stamp_s, a.stamp_s);  // bitwise
  ASSERT_EQ(b.components.size(), a.components.size());
  for (std::size_t k = 0; k < a.components.size(); ++k) {
    EXPECT_EQ(b.components[k].gaussian.weight, a.components[k].gaussian.weight);
    EXPECT_EQ(b.components[k].gaussian.mean.x, a.components[k].gaussian.mean.x);
    EXPECT_EQ(b.components[k].gaussian.covariance.xy, a.components[k].gaussian.covariance.xy);
    EXPECT_EQ(b.components[k].velocity_mps.x, a.components[k].velocity_mps.x);
    EXPECT_EQ(b.components[k].appearance, a.components[k].appearance);
  }
  ASSERT_EQ(out.robot_poses.size(), 2u);
  EXPECT_EQ(out.robot_poses[0].robot, "yb");
  EXPECT_EQ(out.robot_poses[0].source_stamp_s, 1e9 + 1.0 / 3.0);  // bitwise
  EXPECT_FALSE(out.robot_poses[1].source_stamp_s);
  EXPECT_EQ(out.robot_poses[0].position.x, 0.1 + 0.2);
  EXPECT_EQ(out.robot_poses[0].velocity.y, 2.0 / 3.0);
  ASSERT_TRUE(out.goals);
  ASSERT_EQ(out.goals->size(), 2u);
  EXPECT_EQ((*out.goals)[1].name, "south door");
  EXPECT_EQ((*out.goals)[1].radius_m, 0.5);
}

TEST(RecordedArrivals, OldRecordingsWithoutTheNewFieldsStillRead) {
  // /intent/inputs as intentd wrote it before goals, beliefs and robot poses were recorded.
  const json old = json::parse(R"({"tick":1,"stamp":0.03333333333333333,"cameras":[{"camera":"cam-west",
      "has_frame":true,"source_stamp":0.03333333333333333,"detections":[]}],"robots":[]})");
  const TickInputs in = recording::inputsFromJson(old);
  EXPECT_FALSE(in.goals);
  EXPECT_TRUE(in.beliefs.empty());
  EXPECT_TRUE(in.robot_poses.empty());
  // And a tick with nothing arrived writes none of the keys (the file stays as small as before).
  const json again = recording::inputsJson(in, {"cam-west"});
  EXPECT_FALSE(again.contains("goals") || again.contains("beliefs") || again.contains("robot_poses"));
}

TEST(RecordedArrivals, ArrivalsBeyondTheTickLimitAreRefusedNotRecorded) {
  Pipeline p(parseSite(ddsSite()));
  for (std::size_t i = 0; i < Pipeline::kMaxArrivalsPerTick; ++i) ASSERT_TRUE(p.receiveBelief(0, peopleAt(0.0)));
  EXPECT_FALSE(p.receiveBelief(0, peopleAt(0.0)));
  p.tick();
  EXPECT_EQ(p.lastInputs().beliefs.size(), Pipeline::kMaxArrivalsPerTick);
  EXPECT_TRUE(p.receiveBelief(0, peopleAt(0.0))) << "the limit is per tick";
}

}  // namespace
}  // namespace intent::server
