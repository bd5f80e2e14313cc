// intentd on a frames camera: PETS09-S2L1 view 1's images through the background detector.

#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "../test_data_dir.h"
#include "test_support.h"

namespace intent::test {
namespace {

using nlohmann::json;

std::string framesSitePath() { return sourceDir() + "/server/sites/pets09_s2l1_frames.json"; }

TEST(FramesSite, TracksAndAgentsAppear) {
  const std::string data = dataDirWith("pets09_s2l1/img1/000001.jpg");
  if (data.empty()) GTEST_SKIP() << "PETS09-S2L1's frames are not in " << dataDir();
  ServerProcess server({"--site", framesSitePath(), "--data", data, "--port", "0"});
  // MOG2 learns the background over the first second or two; people then show up.
  ASSERT_TRUE(waitUntil([&] { return !json::parse(get(server, "/v1/tracks").body)["tracks"].empty(); },
                        std::chrono::seconds(8)));
  ASSERT_TRUE(waitUntil([&] { return !json::parse(get(server, "/v1/agents").body)["agents"].empty(); },
                        std::chrono::seconds(4)));
  const json cameras = json::parse(get(server, "/v1/cameras").body)["cameras"];
  ASSERT_EQ(cameras.size(), 1u);
  EXPECT_EQ(cameras[0]["source"], "frames");
  EXPECT_EQ(cameras[0]["status"], "live");
}

TEST(FramesSite, MissingCalibrationIsRefusedNamingThePath) {
  json site = json::parse(std::ifstream(framesSitePath()));
  site["cameras"][0].erase("calibration");
  char path[] = "/tmp/intent-site-XXXXXX";
  close(mkstemp(path));
  std::ofstream(path) << site.dump();
  std::string out, err;
  EXPECT_EQ(runToCompletion({"--site", path, "--data", "/nonexistent", "--port", "0"}, out, err), 1);
  EXPECT_NE(err.find("/cameras/0/calibration"), std::string::npos) << err;
  unlink(path);
}

TEST(FramesSite, MissingFolderIsRefusedNamingIt) {
  const std::string data = dataDirWith("pets09_s2l1/calibration_tsai/View_001.xml");
  if (data.empty()) GTEST_SKIP() << "PETS09-S2L1 is not in " << dataDir();
  json site = json::parse(std::ifstream(framesSitePath()));
  site["cameras"][0]["frames"]["folder"] = "pets09_s2l1/no-such-folder";
  char path[] = "/tmp/intent-site-XXXXXX";
  close(mkstemp(path));
  std::ofstream(path) << site.dump();
  std::string out, err;
  EXPECT_EQ(runToCompletion({"--site", path, "--data", data, "--port", "0"}, out, err), 1);
  EXPECT_NE(err.find("pets09_s2l1/no-such-folder"), std::string::npos) << err;
  unlink(path);
}

}  // namespace
}  // namespace intent::test
