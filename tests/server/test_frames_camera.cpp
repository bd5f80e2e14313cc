// The frames camera in-process: its site checks, that the same folder gives the same detections
// (the background model starts over with every pass of the loop), and a broken frame file.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "../test_data_dir.h"
#include "cameras/frames_camera.h"
#include "intent/data/calibration.h"
#include "intent/data/data_file_error.h"
#include "intent/data/frame_folder.h"
#include "intent/json/json_check.h"
#include "pipeline/pipeline.h"
#include "site/site_config.h"
#include "site_refusal.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer
namespace {

using nlohmann::json;

json framesSite() {
  return json::parse(std::ifstream(std::string(INTENT_SOURCE_DIR) + "/server/sites/pets09_s2l1_frames.json"));
}

TEST(FramesSite, ParsesAndRefusesWhatItShould) {
  const SiteConfig s = parseSite(framesSite());
  ASSERT_EQ(s.cameras.size(), 1u);
  const auto* frames = s.cameras[0].as<FramesCameraConfig>();
  ASSERT_NE(frames, nullptr);
  EXPECT_EQ(frames->folder, "pets09_s2l1/img1");
  EXPECT_EQ(frames->rate_hz, 7.0);
  EXPECT_EQ(frames->record_every, 1);

  json j = framesSite();
  j["cameras"][0].erase("calibration");
  EXPECT_EQ(refusal(j), "/cameras/0/calibration: a frames camera needs its calibration (Tsai XML)");
  j = framesSite();
  j["cameras"][0]["frames"]["colour"] = true;
  EXPECT_EQ(refusal(j).rfind("/cameras/0/frames/colour", 0), 0u) << refusal(j);
  j = framesSite();
  j["cameras"][0]["frames"].erase("folder");
  EXPECT_EQ(refusal(j).rfind("/cameras/0/frames", 0), 0u) << refusal(j);
  j = framesSite();
  j["cameras"][0]["rate_hz"] = 0;
  EXPECT_EQ(refusal(j).rfind("/cameras/0/rate_hz", 0), 0u) << refusal(j);
  j = framesSite();
  j["cameras"][0]["source"] = "replay";
  EXPECT_NE(refusal(j), "accepted");
  j = framesSite();
  j["cameras"][0]["source"] = "external";
  EXPECT_EQ(refusal(j).rfind("/cameras/0/frames: only a frames camera has frames here", 0), 0u) << refusal(j);
  j["cameras"][0].erase("frames");
  EXPECT_EQ(refusal(j).rfind("/cameras/0/rate_hz: an external camera sends at its own rate", 0), 0u) << refusal(j);
}

std::string dataDir() { return test::dataDirWith("pets09_s2l1/img1/000001.jpg"); }

TEST(FramesSite, MissingFolderIsRefusedNamingIt) {
  const std::string data = dataDir();
  if (data.empty()) GTEST_SKIP() << "PETS09-S2L1's frames are not in INTENT_DATA_DIR";
  json j = framesSite();
  j["cameras"][0]["frames"]["folder"] = "pets09_s2l1/no-such-folder";
  SiteConfig s = parseSite(j);
  try {
    loadSiteData(s, data);
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("pets09_s2l1/no-such-folder"), std::string::npos) << e.what();
  }
}

// Two pipelines over the same folder, and a second pass of the loop, see the same detections.
TEST(FramesSite, SameFolderSameDetections) {
  const std::string data = dataDir();
  if (data.empty()) GTEST_SKIP() << "PETS09-S2L1's frames are not in INTENT_DATA_DIR";
  SiteConfig site = parseSite(framesSite());
  loadSiteData(site, data);
  Pipeline a(site), b(site);
  std::size_t detections = 0, images = 0;
  for (int t = 0; t < 40; ++t) {
    a.tick();
    b.tick();
    const auto& da = a.lastInputs().cameras.at(0).detections;
    const auto& db = b.lastInputs().cameras.at(0).detections;
    ASSERT_EQ(da.size(), db.size()) << "tick " << t;
    for (std::size_t i = 0; i < da.size(); ++i) {
      EXPECT_EQ(da[i].ground_m.x, db[i].ground_m.x);
      EXPECT_EQ(da[i].ground_m.y, db[i].ground_m.y);
      EXPECT_EQ(da[i].appearance, db[i].appearance);
      EXPECT_FALSE(da[i].appearance.empty());
    }
    detections += da.size();
    images += a.lastImages().size();
  }
  EXPECT_GT(detections, 20u);  // the first frames are background learning; people appear soon after
  EXPECT_EQ(images, 40u);      // record_every 1: every frame's JPEG
  ASSERT_FALSE(a.lastImages().empty());
  EXPECT_EQ(a.lastImages()[0].jpeg->substr(0, 2), "\xFF\xD8");  // a JPEG's start-of-image marker
}

// A file that is there but is no image fails its frame naming the file; the next frame goes on.
TEST(FramesSite, AFrameThatDoesNotDecodeIsAnErrorNamingIt) {
  const std::string data = dataDir();
  if (data.empty()) GTEST_SKIP() << "PETS09-S2L1's frames are not in INTENT_DATA_DIR";
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("intent-frames-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "000001.jpg") << "not a JPEG";
  fs::copy_file(fs::path(data) / "pets09_s2l1/img1/000001.jpg", dir / "000002.jpg",
                fs::copy_options::overwrite_existing);
  FramesCamera camera(std::make_shared<const data::FrameFolder>(dir.string()),
                      data::readTsaiCamera(data + "/pets09_s2l1/calibration_tsai/View_001.xml"), 0);
  ASSERT_EQ(camera.frames(), 2u);
  try {
    camera.detect(0);
    ADD_FAILURE() << "a broken file decoded";
  } catch (const data::DataFileError& e) {
    EXPECT_EQ(e.path(), (dir / "000001.jpg").string());
  }
  const auto next = camera.detect(1);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->number, 2);
  EXPECT_FALSE(next->jpeg.empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace intent::server
