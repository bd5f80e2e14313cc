// Starting, refusing and stopping the real intentd.

#include <signal.h>

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "../test_data_dir.h"
#include "test_support.h"

namespace intent::test {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;

TEST(Lifecycle, DurationEndsCleanly) {
  ServerProcess server({"--port", "0", "--duration", "1"});
  EXPECT_EQ(get(server, "/v1/health").status, 200);
  EXPECT_EQ(server.wait(milliseconds(5000)), 0);
}

TEST(Lifecycle, SigtermEndsCleanlyWithClientsConnected) {
  ServerProcess server({"--port", "0"});
  client::WsClient ws(endpointOf(server));
  ASSERT_TRUE(ws.read(milliseconds(2000)));
  client::HttpConnection idle(endpointOf(server));  // a keep-alive connection doing nothing
  EXPECT_EQ(server.stop(SIGTERM, milliseconds(3000)), 0);
  // The stream client is told goodbye (or sees the connection end), not left hanging.
  bool ended = false;
  for (int i = 0; i < 50 && !ended; ++i) ended = !ws.read(milliseconds(1000));
  EXPECT_TRUE(ended);
}

TEST(Lifecycle, SigintEndsCleanly) {
  ServerProcess server({"--port", "0"});
  EXPECT_EQ(server.stop(SIGINT, milliseconds(3000)), 0);
  EXPECT_NE(server.stderrText().find("INFO  signal 2: shutting down"), std::string::npos) << server.stderrText();
}

TEST(Lifecycle, BindsLoopbackByDefault) {
  ServerProcess server({"--port", "0"});
  EXPECT_EQ(server.url().rfind("http://127.0.0.1:", 0), 0u) << server.url();
}

std::string writeTemp(const std::string& text) {
  char path[] = "/tmp/intent-site-XXXXXX";
  const int fd = mkstemp(path);
  close(fd);
  std::ofstream(path) << text;
  return path;
}

TEST(Lifecycle, InvalidSiteIsRefusedNamingThePath) {
  std::ifstream in(sourceDir() + "/server/sites/demo.json");
  json site = json::parse(in);
  site["goals"][1]["radius"] = -1;
  const std::string path = writeTemp(site.dump());
  std::string out, err;
  EXPECT_EQ(runToCompletion({"--site", path, "--port", "0"}, out, err), 1);
  EXPECT_NE(err.find("/goals/1/radius"), std::string::npos) << err;
  EXPECT_NE(err.find("must be in"), std::string::npos) << err;

  site = json::parse(std::ifstream(sourceDir() + "/server/sites/demo.json"));
  site["cameras"][0]["sorce"] = "x";
  std::ofstream(path) << site.dump();
  EXPECT_EQ(runToCompletion({"--site", path, "--port", "0"}, out, err), 1);
  EXPECT_NE(err.find("/cameras/0/sorce"), std::string::npos) << err;

  std::ofstream(path) << "{\"name\": ";
  EXPECT_EQ(runToCompletion({"--site", path, "--port", "0"}, out, err), 1);
  unlink(path.c_str());
}

TEST(Lifecycle, BadArgumentsExit2) {
  std::string out, err;
  EXPECT_EQ(runToCompletion({"--port", "70000"}, out, err), 2);
  EXPECT_NE(err.find("--port"), std::string::npos) << err;
  EXPECT_NE(err.find("--help"), std::string::npos) << err;
  EXPECT_EQ(runToCompletion({"--frobnicate"}, out, err), 2);
  EXPECT_NE(err.find("--frobnicate"), std::string::npos) << err;
  EXPECT_EQ(runToCompletion({"--duration", "nan"}, out, err), 2);  // a number must be finite
  EXPECT_EQ(runToCompletion({"--speed", "2"}, out, err), 2);       // a replay's option without --replay
  EXPECT_NE(err.find("--replay"), std::string::npos) << err;
  EXPECT_EQ(runToCompletion({"--help"}, out, err), 0);
  EXPECT_NE(out.find("--pipeline-threads"), std::string::npos) << out;
}

TEST(Lifecycle, ShippedSitesStart) {
  for (const char* site : {"/server/sites/demo.json", "/tests/server/sites/crowd.json"}) {
    ServerProcess server({"--site", sourceDir() + site, "--port", "0", "--duration", "5"});
    EXPECT_EQ(json::parse(get(server, "/v1/health").body)["status"], "ok") << site;
  }
}

TEST(Lifecycle, ExternalCameraGoesLiveWhenFedAndStaleWhenNot) {
  ServerProcess server({"--site", sourceDir() + "/tests/server/sites/crowd.json", "--port", "0"},
                       {{"INTENT_TOKEN", kToken}});
  const auto door = [&] {
    const json cameras = json::parse(get(server, "/v1/cameras").body);  // kept: the loop refers into it
    for (const auto& c : cameras["cameras"])
      if (c["id"] == "door") return c;
    return json();
  };
  ASSERT_TRUE(waitUntil([&] { return door()["status"] == "stale"; }, std::chrono::seconds(3)));
  EXPECT_TRUE(door()["last_stamp"].is_null());
  const auto r = send(server, "POST", "/v1/detections", R"({"camera":"door","stamp":100.25,"points":[[6,4]]})", kToken);
  ASSERT_EQ(r.status, 202) << r.body;
  ASSERT_TRUE(waitUntil([&] { return door()["status"] == "live"; }, std::chrono::seconds(3)));
  EXPECT_EQ(door()["last_stamp"], 100.25);
}

}  // namespace
}  // namespace intent::test

namespace intent::test {
namespace {

TEST(Lifecycle, PetsSiteReplaysThreeViews) {
  const std::string data = dataDirWith("pets09_s2l1/calibration_tsai/View_001.xml");
  if (data.empty()) GTEST_SKIP() << "PETS09-S2L1 is not in " << dataDir();
  ServerProcess server({"--site", sourceDir() + "/server/sites/pets09_s2l1.json", "--data", data, "--port", "0"});
  ASSERT_TRUE(waitUntil([&] { return !json::parse(get(server, "/v1/agents").body)["agents"].empty(); },
                        std::chrono::seconds(6)));
  const json cameras = json::parse(get(server, "/v1/cameras").body);
  ASSERT_EQ(cameras["cameras"].size(), 3u);
  for (const auto& c : cameras["cameras"]) {
    EXPECT_EQ(c["source"], "replay");
    EXPECT_EQ(c["status"], "live");
  }
}

TEST(Lifecycle, ImageBoxesGoThroughTheCalibration) {
  const std::string data = dataDirWith("pets09_s2l1/calibration_tsai/View_001.xml");
  if (data.empty()) GTEST_SKIP() << "PETS09-S2L1 is not in " << dataDir();
  json site = json::parse(std::ifstream(sourceDir() + "/server/sites/pets09_s2l1.json"));
  site["cameras"] = json::array(
      {{{"id", "view-001"}, {"source", "external"}, {"calibration", "pets09_s2l1/calibration_tsai/View_001.xml"}}});
  char path[] = "/tmp/intent-site-XXXXXX";
  close(mkstemp(path));
  std::ofstream(path) << site.dump();
  ServerProcess server({"--site", path, "--data", data, "--port", "0"}, {{"INTENT_TOKEN", kToken}});
  // A person's box in the middle of the 768 x 576 image, and one whose foot is above the horizon.
  const auto ok =
      send(server, "POST", "/v1/detections", R"({"camera":"view-001","stamp":1,"boxes":[[370,250,30,80]]})", kToken);
  EXPECT_EQ(ok.status, 202) << ok.body;
  const auto sky =
      send(server, "POST", "/v1/detections", R"({"camera":"view-001","stamp":2,"boxes":[[370,-9000,30,10]]})", kToken);
  EXPECT_EQ(sky.status, 400) << sky.body;
  EXPECT_EQ(json::parse(sky.body)["path"], "/boxes/0");
  unlink(path);
}

TEST(Lifecycle, MissingReplayFileIsRefused) {
  std::string out, err;
  EXPECT_EQ(runToCompletion(
                {"--site", sourceDir() + "/server/sites/pets09_s2l1.json", "--data", "/nonexistent", "--port", "0"},
                out, err),
            1);
  EXPECT_NE(err.find("/nonexistent/pets09_s2l1/calibration_tsai/View_001.xml"), std::string::npos) << err;
}

}  // namespace
}  // namespace intent::test

namespace intent::test {
namespace {

TEST(Lifecycle, UnusableAddressIsRefusedNamingIt) {
  std::string out, err;
  EXPECT_EQ(runToCompletion({"--bind", "999.1.1.1", "--port", "0"}, out, err), 1);
  EXPECT_NE(err.find("cannot listen on 999.1.1.1:0"), std::string::npos) << err;
  ServerProcess first({"--port", "0"});
  EXPECT_EQ(runToCompletion({"--port", std::to_string(first.port())}, out, err), 1);
  EXPECT_NE(err.find("cannot listen on 127.0.0.1:" + std::to_string(first.port())), std::string::npos) << err;
}

}  // namespace
}  // namespace intent::test
