// REST API v1 against the real intentd on an ephemeral loopback port.

#include <signal.h>

#include <cmath>
#include <fstream>
#include <numeric>

#include <gtest/gtest.h>

#include "test_support.h"

namespace intent::test {
namespace {

using nlohmann::json;

class Api : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    server_ = new ServerProcess({"--demo", "--port", "0"}, {{"INTENT_TOKEN", kToken}});
    // Wait for the first inference ticks with agents in them.
    ASSERT_TRUE(waitUntil([] { return !json::parse(get(*server_, "/v1/agents").body)["agents"].empty(); },
                          std::chrono::seconds(5)));
  }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  static ServerProcess* server_;
};
ServerProcess* Api::server_ = nullptr;

void expectError(const client::HttpResponse& r, int status) {
  EXPECT_EQ(r.status, status) << r.body;
  const json body = json::parse(r.body, nullptr, false);
  ASSERT_TRUE(body.is_object()) << r.body;
  EXPECT_TRUE(body["error"].is_string()) << r.body;
  EXPECT_TRUE(body.contains("path")) << r.body;
  EXPECT_EQ(r.headers.at("content-type"), "application/json");
}

TEST_F(Api, HealthSaysOkWithLiveAccuracy) {
  const auto r = get(*server_, "/v1/health");
  ASSERT_EQ(r.status, 200);
  const json h = json::parse(r.body);
  EXPECT_EQ(h["status"], "ok");
  EXPECT_EQ(h["site"], "demo-lab");
  EXPECT_GT(h["tick"].get<int>(), 0);
  EXPECT_EQ(h["accuracy"]["people"], 6);
  EXPECT_EQ(h["cameras_live"], 2);
}

TEST_F(Api, AgentsCarryNormalisedPosteriorsOverTheSiteGoals) {
  const json a = json::parse(get(*server_, "/v1/agents").body);
  ASSERT_TRUE(a["stamp"].is_number());
  bool robot = false, person = false;
  for (const auto& agent : a["agents"]) {
    robot = robot || agent["kind"] == "robot";
    person = person || agent["kind"] == "person";
    ASSERT_EQ(agent["goals"].size(), 3u) << agent;
    double sum = 0.0, best = -1.0;
    int best_id = -1;
    for (const auto& g : agent["goals"]) {
      const double p = g["p"].get<double>();
      EXPECT_GE(p, 0.0);
      sum += p;
      if (p > best) best = p, best_id = g["id"].get<int>();
    }
    EXPECT_NEAR(sum, 1.0, 1e-4) << agent;
    EXPECT_EQ(agent["most_likely_goal"].get<int>(), best_id) << agent;
    EXPECT_EQ(agent["position"].size(), 2u);
    EXPECT_EQ(agent["velocity"].size(), 2u);
    EXPECT_EQ(agent["covariance"].size(), 2u);
    EXPECT_TRUE(agent["predicted_path"].is_array());
  }
  EXPECT_TRUE(robot);
  EXPECT_TRUE(person);
}

TEST_F(Api, OneAgentWithHistoryAndUnknownIs404) {
  const json robot = json::parse(get(*server_, "/v1/agents/youbot-1").body);
  EXPECT_EQ(robot["kind"], "robot");
  EXPECT_EQ(robot["history"]["goal_ids"], json::array({1, 2, 3}));
  EXPECT_GE(robot["history"]["entries"].size(), 1u);
  expectError(get(*server_, "/v1/agents/nobody"), 404);
}

TEST_F(Api, CamerasTracksSiteGoalsOpenApiAndMetrics) {
  const json c = json::parse(get(*server_, "/v1/cameras").body);
  ASSERT_EQ(c["cameras"].size(), 2u);
  for (const auto& cam : c["cameras"]) {
    EXPECT_EQ(cam["status"], "live");
    EXPECT_NEAR(cam["rate_hz"].get<double>(), 30.0, 3.0);
    EXPECT_TRUE(cam["last_stamp"].is_number());
  }
  EXPECT_TRUE(json::parse(get(*server_, "/v1/tracks").body)["tracks"].is_array());
  EXPECT_EQ(json::parse(get(*server_, "/v1/site").body)["name"], "demo-lab");
  EXPECT_EQ(json::parse(get(*server_, "/v1/goals").body)["goals"].size(), 3u);
  const json api = json::parse(get(*server_, "/openapi.json").body);
  EXPECT_EQ(api["openapi"], "3.0.3");
  EXPECT_TRUE(api["paths"].contains("/v1/stream"));
  const auto m = get(*server_, "/metrics");
  EXPECT_EQ(m.status, 200);
  EXPECT_NE(m.body.find("intent_stage_latency_ms{stage=\"inference\",stat=\"mean\"}"), std::string::npos);
  // Refused inference or prediction updates are counted, not swallowed: none on the demo site.
  EXPECT_NE(m.body.find("intent_pipeline_refusals_total{stage=\"inference\"} 0"), std::string::npos);
  EXPECT_NE(m.body.find("intent_pipeline_refusals_total{stage=\"prediction\"} 0"), std::string::npos);
  EXPECT_NE(m.body.find("intent_agents{kind=\"person\"}"), std::string::npos);
  EXPECT_NE(m.body.find("intent_camera_live{camera=\"cam-west\"} 1"), std::string::npos);
  EXPECT_NE(m.body.find("intent_http_responses_total{code=\"200\"}"), std::string::npos);
}

TEST_F(Api, BuiltInDemoIsTheShippedDemoFile) {
  std::ifstream in(sourceDir() + "/server/sites/demo.json");
  json file = json::parse(in);
  file.erase("$schema");
  EXPECT_EQ(json::parse(get(*server_, "/v1/site").body), file);
}

TEST_F(Api, StateChangesNeedTheToken) {
  const std::string goals = R"({"goals":[{"id":1,"position":[1,1]},{"id":2,"position":[7,1]}]})";
  expectError(send(*server_, "PUT", "/v1/goals", goals), 401);
  expectError(send(*server_, "PUT", "/v1/goals", goals, "wrong-token"), 401);
  expectError(send(*server_, "POST", "/v1/detections", R"({"camera":"cam-west","stamp":1,"points":[]})"), 401);
  expectError(send(*server_, "POST", "/v1/detections", R"({"camera":"cam-west","stamp":1,"points":[]})", "x"), 401);
  EXPECT_EQ(send(*server_, "PUT", "/v1/goals", goals).headers.at("www-authenticate"), "Bearer");
}

TEST_F(Api, EveryErrorCodeHasAJsonBody) {
  expectError(get(*server_, "/v1/nothing-here"), 404);
  const auto wrong_method = send(*server_, "DELETE", "/v1/agents", "");
  expectError(wrong_method, 405);
  EXPECT_EQ(wrong_method.headers.at("allow"), "GET, HEAD");
  expectError(send(*server_, "POST", "/v1/goals", "{}", kToken), 405);

  const auto malformed = send(*server_, "PUT", "/v1/goals", "{\"goals\": [", kToken);
  expectError(malformed, 400);
  EXPECT_TRUE(json::parse(malformed.body)["path"].is_null());

  const auto bad_point = send(*server_, "PUT", "/v1/goals", R"({"goals":[{"id":1,"position":[1,"x"]}]})", kToken);
  expectError(bad_point, 400);
  EXPECT_EQ(json::parse(bad_point.body)["path"], "/goals/0/position/1");
  const auto off_floor = send(*server_, "PUT", "/v1/goals", R"({"goals":[{"id":1,"position":[100,1]}]})", kToken);
  EXPECT_EQ(json::parse(off_floor.body)["path"], "/goals/0/position");
  const auto unknown_member = send(*server_, "PUT", "/v1/goals", R"({"goals":[],"extra":1})", kToken);
  EXPECT_EQ(json::parse(unknown_member.body)["path"], "/extra");
  const auto not_object = send(*server_, "POST", "/v1/detections", "[1,2]", kToken);
  expectError(not_object, 400);
  const auto camera =
      send(*server_, "POST", "/v1/detections", R"({"camera":"cam-nowhere","stamp":1,"points":[]})", kToken);
  expectError(camera, 400);
  EXPECT_EQ(json::parse(camera.body)["path"], "/camera");
  const auto huge =
      send(*server_, "POST", "/v1/detections", R"({"camera":"cam-west","stamp":1,"points":[[1e300,0]]})", kToken);
  EXPECT_EQ(json::parse(huge.body)["path"], "/points/0");
  const auto boxes =
      send(*server_, "POST", "/v1/detections", R"({"camera":"cam-west","stamp":1,"boxes":[[10,10,20,40]]})", kToken);
  EXPECT_EQ(json::parse(boxes.body)["path"], "/boxes") << boxes.body;  // no calibration
  const auto neither = send(*server_, "POST", "/v1/detections", R"({"camera":"cam-west","stamp":1})", kToken);
  EXPECT_EQ(json::parse(neither.body)["path"], "/points") << neither.body;
  const auto nan = send(*server_, "POST", "/v1/detections", R"({"camera":"cam-west","stamp":NaN,"points":[]})", kToken);
  expectError(nan, 400);

  expectError(send(*server_, "POST", "/v1/detections", std::string(70 * 1024, ' '), kToken), 413);
  expectError(get(*server_, "/v1/stream"), 426);
  // The server is still fine after all of that.
  EXPECT_EQ(json::parse(get(*server_, "/v1/health").body)["status"], "ok");
}

TEST_F(Api, PostedDetectionsAreAccepted) {
  const auto r = send(*server_, "POST", "/v1/detections",
                      R"({"camera":"cam-west","stamp":12.5,"points":[[2.0,2.0],[3.0,1.0]]})", kToken);
  ASSERT_EQ(r.status, 202) << r.body;
  EXPECT_EQ(json::parse(r.body)["accepted"], 2);
}

// Last in this suite: replaces the goals of the shared server.
TEST_F(Api, ZPutGoalsReplacesTheGoalSet) {
  const std::string goals =
      R"({"goals":[{"id":7,"name":"a","position":[1,1],"radius":0.5},{"id":8,"position":[7,5]}]})";
  const auto r = send(*server_, "PUT", "/v1/goals", goals, kToken);
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_TRUE(waitUntil([] { return json::parse(get(*server_, "/v1/goals").body)["goals"].size() == 2; },
                        std::chrono::seconds(3)));
  EXPECT_TRUE(waitUntil(
      [] {
        const json a = json::parse(get(*server_, "/v1/agents").body);
        return !a["agents"].empty() && a["agents"][0]["goals"].size() == 2;
      },
      std::chrono::seconds(3)));
}

TEST(ApiLoad, TwentyFourClientsAtOnce) {
  ServerProcess server({"--port", "0"});
  ASSERT_TRUE(waitUntil([&] { return !json::parse(get(server, "/v1/agents").body)["agents"].empty(); },
                        std::chrono::seconds(5)));
  std::vector<std::thread> clients;
  std::atomic<int> ok{0}, failed{0};
  for (int c = 0; c < 24; ++c)
    clients.emplace_back([&] {
      try {
        client::HttpConnection connection(endpointOf(server));
        for (int i = 0; i < 25; ++i) {
          client::HttpRequest req;
          req.target = i % 2 ? "/v1/agents" : "/v1/health";
          const auto r = connection.send(req);
          (r.status == 200 && json::accept(r.body) ? ok : failed)++;
        }
      } catch (const std::exception&) {
        failed++;
      }
    });
  for (auto& t : clients) t.join();
  EXPECT_EQ(ok.load(), 24 * 25);
  EXPECT_EQ(failed.load(), 0);
}

}  // namespace
}  // namespace intent::test
