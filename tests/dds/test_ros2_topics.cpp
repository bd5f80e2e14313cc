// rt/intent/people, rt/intent/intents and rt/intent/people_poses of the real intentd (the demo
// site with an external DDS robot, which turns DDS on), read by this test's own Cyclone
// participant as a ROS 2 node would: the ROS 2 type names, ROS 2's default QoS for people and
// intents and best effort (the sensor-data profile) for the poses. Every sample is compared
// with GET /v1/agents at the same stamp.

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "../server/server_process.h"
#include "intent/client/http_client.h"
#include "intent/dds/dds_entity.h"
#include "intent_msgs.h"
#include "ros2_geometry.h"

namespace {

using namespace intent;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

std::int64_t ns(const builtin_interfaces_msg_dds__Time_& t) { return std::int64_t{t.sec} * 1000000000 + t.nanosec; }

std::string typeName(dds_entity_t reader) {
  char name[256] = {};
  dds_get_type_name(dds_get_topic(reader), name, sizeof name);
  return name;
}

// The sample of a map whose stamp is the API's (rounded to 0.1 ms).
template <class T>
const T* at(const std::map<std::int64_t, T>& samples, double stamp_s) {
  for (const auto& [t, v] : samples)
    if (std::abs(static_cast<double>(t) * 1e-9 - stamp_s) < 6e-5) return &v;
  return nullptr;
}

struct PersonSample {
  std::string id;
  std::uint64_t track;
  double x, y, vx, vy, cov[4];
};
struct IntentSample {
  std::string id;
  bool robot;
  int most_likely;
  double expected_s;
  std::vector<std::pair<int, double>> goals;
  std::vector<std::pair<double, double>> path;
};

// The loopback configuration (CYCLONEDDS_URI) on a DDS domain of this test's own, for it and the
// intentd it starts: another intentd on the machine (a parallel test, another checkout's) also
// publishes rt/intent/people, and its samples must not mix with ours.
std::string isolatedDomainConfig() {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (!uri || std::string_view(uri).substr(0, 7) != "file://") return "";
  std::ifstream in(uri + 7);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string any = "Id=\"any\"";
  const auto at = xml.find(any);
  if (at == std::string::npos) return "";
  xml.replace(at, any.size(), "Id=\"" + std::to_string(100 + getpid() % 100) + "\"");
  const std::string path = "/tmp/intent-ros2-topics-" + std::to_string(getpid()) + ".xml";
  std::ofstream(path) << xml;
  return "file://" + path;
}

TEST(Ros2Topics, PeopleIntentsAndPosesMatchTheApi) {
  const std::string config = isolatedDomainConfig();
  ASSERT_FALSE(config.empty()) << "CYCLONEDDS_URI must name the loopback configuration file";
  setenv("CYCLONEDDS_URI", config.c_str(), 1);  // before this process's first DDS call, and for intentd
  test::ServerProcess server({"--port", "0", "--robot", "yb", "--duration", "40"});
  const auto api = client::parseUrl(server.url());

  const dds::Entity participant = dds::createParticipant();
  const dds::Reader<intent_msgs_msg_dds__People_> people(participant, &intent_msgs_msg_dds__People__desc,
                                                         "rt/intent/people", dds::QosKind::kCommands);
  const dds::Reader<intent_msgs_msg_dds__Intents_> intents(participant, &intent_msgs_msg_dds__Intents__desc,
                                                           "rt/intent/intents", dds::QosKind::kCommands);
  // The sensor-data profile a visualiser would use: best effort, keep last 5.
  const dds::Entity poses_topic(dds_create_topic(participant.get(), &geometry_msgs_msg_dds__PoseArray__desc,
                                                 "rt/intent/people_poses", nullptr, nullptr));
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 5);
  const dds::Entity poses(dds_create_reader(participant.get(), poses_topic.get(), qos, nullptr));
  dds_delete_qos(qos);
  ASSERT_GT(poses.get(), 0);

  EXPECT_EQ(typeName(people.handle()), "intent_msgs::msg::dds_::People_");
  EXPECT_EQ(typeName(intents.handle()), "intent_msgs::msg::dds_::Intents_");
  EXPECT_EQ(typeName(poses.get()), "geometry_msgs::msg::dds_::PoseArray_");

  std::map<std::int64_t, std::vector<PersonSample>> people_at;
  std::map<std::int64_t, std::vector<IntentSample>> intents_at;
  std::map<std::int64_t, std::vector<std::pair<double, double>>> poses_at;
  std::vector<json> answers;
  const auto deadline = Clock::now() + std::chrono::seconds(12);
  auto next_get = Clock::now();
  while (Clock::now() < deadline) {
    people.take([&](const intent_msgs_msg_dds__People_& m, std::int64_t) {
      EXPECT_STREQ(m.header.frame_id, "world");
      auto& v = people_at[ns(m.header.stamp)];
      for (std::uint32_t i = 0; i < m.people._length; ++i) {
        const auto& p = m.people._buffer[i];
        v.push_back(
            {p.id,
             p.track_id,
             p.position.x,
             p.position.y,
             p.velocity.x,
             p.velocity.y,
             {p.position_covariance[0], p.position_covariance[1], p.position_covariance[2], p.position_covariance[3]}});
      }
    });
    intents.take([&](const intent_msgs_msg_dds__Intents_& m, std::int64_t) {
      auto& v = intents_at[ns(m.header.stamp)];
      v.clear();
      for (std::uint32_t i = 0; i < m.intents._length; ++i) {
        const auto& in = m.intents._buffer[i];
        IntentSample s{in.agent_id, in.robot, in.most_likely_goal, in.expected_time_to_goal, {}, {}};
        for (std::uint32_t g = 0; g < in.goals._length; ++g)
          s.goals.emplace_back(in.goals._buffer[g].goal_id, in.goals._buffer[g].probability);
        for (std::uint32_t k = 0; k < in.predicted_path._length; ++k)
          s.path.emplace_back(in.predicted_path._buffer[k].x, in.predicted_path._buffer[k].y);
        v.push_back(std::move(s));
      }
    });
    void* samples[8] = {};
    dds_sample_info_t infos[8];
    const dds_return_t n = dds_take(poses.get(), samples, infos, 8, 8);
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto& m = *static_cast<const geometry_msgs_msg_dds__PoseArray_*>(samples[i]);
      auto& v = poses_at[ns(m.header.stamp)];
      for (std::uint32_t k = 0; k < m.poses._length; ++k)
        v.emplace_back(m.poses._buffer[k].position.x, m.poses._buffer[k].position.y);
    }
    if (n > 0) dds_return_loan(poses.get(), samples, n);
    if (Clock::now() >= next_get) {
      client::HttpRequest get;
      get.target = "/v1/agents";
      answers.push_back(json::parse(client::fetch(api, get).body));
      next_get = Clock::now() + std::chrono::milliseconds(250);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }

  int matched = 0, with_people = 0, intents_matched = 0;
  bool saw_path = false;
  for (const auto& a : answers) {
    const auto* ps = at(people_at, a["stamp"].get<double>());
    const auto* pa = at(poses_at, a["stamp"].get<double>());
    if (!ps || !pa) continue;  // a sample this test missed (best effort) or taken after the deadline
    std::vector<json> persons;
    for (const auto& g : a["agents"])
      if (g["kind"] == "person") persons.push_back(g);
    ASSERT_EQ(ps->size(), persons.size()) << a.dump();
    ASSERT_EQ(pa->size(), persons.size());
    for (std::size_t i = 0; i < persons.size(); ++i) {
      const auto& p = (*ps)[i];
      const json& g = persons[i];
      EXPECT_EQ(p.id, g["id"]);
      EXPECT_EQ("p" + std::to_string(p.track), g["id"].get<std::string>());
      EXPECT_NEAR(p.x, g["position"][0].get<double>(), 6e-5);
      EXPECT_NEAR(p.y, g["position"][1].get<double>(), 6e-5);
      EXPECT_NEAR(p.vx, g["velocity"][0].get<double>(), 6e-5);
      EXPECT_NEAR(p.vy, g["velocity"][1].get<double>(), 6e-5);
      EXPECT_NEAR(p.cov[1], g["covariance"][0][1].get<double>(), 1e-6);
      EXPECT_NEAR(p.cov[3], g["covariance"][1][1].get<double>(), 1e-6);
      EXPECT_NEAR((*pa)[i].first, p.x, 1e-12);
    }
    ++matched;
    if (!persons.empty()) ++with_people;
    const auto* is = at(intents_at, a["inference_stamp"].get<double>());
    if (!is) continue;
    ASSERT_EQ(is->size(), a["agents"].size());
    for (std::size_t i = 0; i < is->size(); ++i) {
      const auto& s = (*is)[i];
      const json& g = a["agents"][i];
      EXPECT_EQ(s.id, g["id"]);
      EXPECT_EQ(s.robot, g["kind"] == "robot");
      EXPECT_EQ(s.most_likely, g["most_likely_goal"].get<int>());
      EXPECT_NEAR(s.expected_s, g["expected_time_to_goal_s"].get<double>(), 6e-5);
      ASSERT_EQ(s.goals.size(), g["goals"].size());
      for (std::size_t k = 0; k < s.goals.size(); ++k) {
        EXPECT_EQ(s.goals[k].first, g["goals"][k]["id"].get<int>());
        EXPECT_NEAR(s.goals[k].second, g["goals"][k]["p"].get<double>(), 6e-7);
      }
      ASSERT_EQ(s.path.size(), g["predicted_path"].size());
      for (std::size_t k = 0; k < s.path.size(); ++k) {
        EXPECT_NEAR(s.path[k].first, g["predicted_path"][k][0].get<double>(), 6e-5);
        EXPECT_NEAR(s.path[k].second, g["predicted_path"][k][1].get<double>(), 6e-5);
      }
      saw_path = saw_path || !s.path.empty();
    }
    ++intents_matched;
  }
  std::printf(
      "%zu API answers; %d matched by people and poses samples (%d with people), %d by an intents sample; "
      "%zu people, %zu intents, %zu poses samples taken\n",
      answers.size(), matched, with_people, intents_matched, people_at.size(), intents_at.size(), poses_at.size());
  EXPECT_GE(matched, 10) << "API answers matched by a people and a poses sample";
  EXPECT_GE(with_people, 5);
  EXPECT_GE(intents_matched, 5);
  EXPECT_TRUE(saw_path) << "some agent had a predicted path";
  EXPECT_EQ(server.stop(SIGTERM), 0);
  std::remove(config.c_str() + 7);
}

}  // namespace
