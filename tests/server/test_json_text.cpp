// json_text writes what nlohmann::json::dump() writes, for the values the snapshot's JSON has
// and the awkward ones it may meet (non-finite, negative zero, tiny and huge numbers, ids that
// need escaping or are UTF-8); and the snapshot's agent and track texts equal agentJson()'s and
// trackJson()'s dumps for such values.

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "snapshot/json_text.h"
#include "snapshot/snapshot_json.h"

namespace intent::server {
namespace {

using nlohmann::json;

std::string written(double v) {
  std::string out;
  json_text::number(out, v);
  return out;
}

TEST(JsonText, NumbersAsDumpWritesThem) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const double v : {0.0, -0.0, 1.0, -1.5, 0.1, 1e-4, 1.2345e-5, 1e-7, 123456789.1234, 1e15, 1e16, 1e21, 1e300,
                         -2.5e-310, std::nan(""), inf, -inf, 1.0 / 3.0, 0.30000000000000004})
    EXPECT_EQ(written(v), json(v).dump()) << v;
  for (const long long v : {0LL, -1LL, 42LL, std::numeric_limits<long long>::min()}) {
    std::string out;
    json_text::integer(out, v);
    EXPECT_EQ(out, json(v).dump());
  }
  std::string out;
  json_text::integer(out, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(out, json(std::numeric_limits<std::uint64_t>::max()).dump());
}

TEST(JsonText, StringsAsDumpWritesThem) {
  for (const std::string s : {"p12", "", "a \"quoted\" id", "back\\slash", "tab\there", "caf\xc3\xa9", "\x01"}) {
    std::string out;
    json_text::string(out, s);
    EXPECT_EQ(out, json(s).dump()) << s;
  }
  std::string out;
  EXPECT_THROW(json_text::string(out, "\xff not UTF-8"), json::type_error);  // as dump() refuses it
}

TEST(JsonText, SnapshotTextsAreTheTreesDumped) {
  Snapshot s;
  s.stamp_s = 12.30000001;
  s.tick = 7;
  s.inference_stamp_s = -0.0;
  s.goals = {{3, "door", {1, 2}, 1.0}, {-4, "kiosk \"b\"", {5, 6}, 0.5}};
  AgentView person;
  person.id = "p\xc3\xa9\"1";
  person.position = {1.23456789, -0.00001};
  person.velocity = {std::nan(""), 1e21};
  person.covariance = {1e-9, -0.0, 2.5};
  person.posterior = {0.999999, 1e-300};
  person.most_likely_goal = -4;
  person.expected_time_to_goal_s = std::numeric_limits<double>::infinity();
  person.predicted_path = {{1, 2}, {3.00005, -4.00004}};
  AgentView robot;
  robot.id = "r1";
  robot.robot = true;
  robot.command = Vec2{0.5, -0.25};
  robot.posterior = {0.5};  // fewer than the goals
  s.agents = {person, robot};
  s.tracks = {{std::numeric_limits<std::uint64_t>::max(), {1e-5, 2}, {3, 4}, {1, 0.5, 1}, 0.05}};
  serialise(s);
  EXPECT_EQ(*s.agents_json, agentsJson(s).dump());
  EXPECT_EQ(*s.tracks_json, tracksJson(s).dump());
  EXPECT_EQ(*s.stream_json, streamJson(s).dump());
  EXPECT_EQ(streamDocument(s).dump(), streamJson(s).dump());  // by text: NaN is no NaN's equal
  EXPECT_EQ(&streamDocument(s), &streamDocument(s));          // built once
}

}  // namespace
}  // namespace intent::server
