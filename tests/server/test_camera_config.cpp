// One configuration type per camera kind (server/site/camera_config.h): each parses what it
// should, and every refusal names the JSON path of the bad member and why.

#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "intent/json/json_check.h"
#include "site/camera_config.h"
#include "site/site_config.h"
#include "site_refusal.h"

namespace intent::server {
namespace {

using nlohmann::json;

const inference::Region kFloor{{0, 0}, {10, 6}};
constexpr double kTrackingHz = 30.0;

CameraConfig parse(const json& j) { return parseCamera(j, "/cameras/2", 2, kFloor, kTrackingHz); }

// "path: reason" of the refusal, or "accepted".
std::string refused(const json& j) {
  try {
    parse(j);
  } catch (const json_check::JsonError& e) {
    return e.path() + ": " + e.reason();
  }
  return "accepted";
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

json simulated() {
  return {{"id", "overhead"},
          {"source", "simulated"},
          {"simulated", {{"foot", {5, 3}}, {"height_m", 4.0}, {"field_of_view", {{"min", {0, 0}}, {"max", {10, 6}}}}}}};
}
json replay() {
  return {{"id", "view-001"},
          {"source", "replay"},
          {"rate_hz", 7},
          {"replay", {{"calibration", "cal.xml"}, {"detections", "det.txt"}, {"format", "motchallenge"}}}};
}
json frames() {
  return {{"id", "view-001"}, {"source", "frames"}, {"calibration", "cal.xml"}, {"frames", {{"folder", "img1"}}}};
}

TEST(SimulatedCameraConfig, ParsesItsModelAndTakesTheClockRateByDefault) {
  const CameraConfig c = parse(simulated());
  ASSERT_TRUE(c.is<SimulatedCameraConfig>());
  EXPECT_STREQ(cameraKindName(c.source), "simulated");
  const auto& s = *c.as<SimulatedCameraConfig>();
  EXPECT_EQ(s.params.camera, 2);
  EXPECT_EQ(s.params.height_m, 4.0);
  EXPECT_EQ(s.params.noise_std_m, 0.08);  // the default
  EXPECT_EQ(s.rate_hz, kTrackingHz);
  EXPECT_EQ(cameraRateHz(c), kTrackingHz);
  json j = simulated();
  j["rate_hz"] = 10;
  EXPECT_EQ(parse(j).as<SimulatedCameraConfig>()->rate_hz, 10.0);
  EXPECT_EQ(cameraFootprint(c).size(), 4u);
}

TEST(SimulatedCameraConfig, RefusalsNameThePath) {
  json j = simulated();
  j["simulated"]["foot"] = {20, 3};
  EXPECT_EQ(refused(j), "/cameras/2/simulated/foot: must be on the floor");
  j = simulated();
  j["rate_hz"] = 60;
  EXPECT_EQ(refused(j),
            "/cameras/2/rate_hz: a simulated camera gives at most one frame per clock tick: at most "
            "rates.tracking_hz (30 Hz)");
  j = simulated();
  j["rate_hz"] = 0;
  EXPECT_EQ(refused(j), "/cameras/2/rate_hz: must be in [0.1, 1000], got 0");
  j = simulated();
  j.erase("simulated");
  EXPECT_EQ(refused(j), "/cameras/2/simulated: is required");
  j = simulated();
  j["calibration"] = "cal.xml";
  EXPECT_TRUE(
      startsWith(refused(j), "/cameras/2/calibration: only an external, frames or dds camera has calibration here"))
      << refused(j);
}

TEST(ReplayCameraConfig, ParsesItsFileAndRate) {
  const CameraConfig c = parse(replay());
  ASSERT_TRUE(c.is<ReplayCameraConfig>());
  EXPECT_STREQ(cameraKindName(c.source), "replay");
  const auto& r = *c.as<ReplayCameraConfig>();
  EXPECT_EQ(r.calibration, "cal.xml");
  EXPECT_EQ(r.detections, "det.txt");
  EXPECT_EQ(r.format, "motchallenge");
  EXPECT_EQ(r.min_score, 0.5);
  EXPECT_EQ(r.rate_hz, 7.0);
  EXPECT_EQ(cameraCalibration(c), "cal.xml");
  json j = replay();
  j.erase("rate_hz");
  EXPECT_EQ(parse(j).as<ReplayCameraConfig>()->rate_hz, 7.0);  // the default, PETS 2009's
}

TEST(ReplayCameraConfig, RefusalsNameThePath) {
  json j = replay();
  j["replay"]["fps"] = 7;  // the old name of the rate
  EXPECT_EQ(refused(j),
            "/cameras/2/replay/fps: renamed: a camera has one rate, /cameras/2/rate_hz (Hz); move the value there");
  j = replay();
  j["replay"]["format"] = "yolo";
  EXPECT_EQ(refused(j), "/cameras/2/replay/format: must be \"keypoint_rcnn\" or \"motchallenge\"");
  j = replay();
  j["replay"].erase("detections");
  EXPECT_EQ(refused(j), "/cameras/2/replay/detections: is required");
  j = replay();
  j["calibration"] = "cal.xml";
  EXPECT_TRUE(startsWith(refused(j), "/cameras/2/calibration: only an external, frames or dds camera")) << refused(j);
  // Its default rate is above a slow clock's: said so, at the rate's path.
  j = replay();
  j.erase("rate_hz");
  try {
    parseCamera(j, "/cameras/0", 0, kFloor, 5.0);
    FAIL() << "a 7 Hz replay on a 5 Hz clock was accepted";
  } catch (const json_check::JsonError& e) {
    EXPECT_EQ(e.path(), "/cameras/0/rate_hz");
    EXPECT_NE(e.reason().find("its default is 7 Hz"), std::string::npos) << e.reason();
  }
}

TEST(FramesCameraConfig, ParsesItsFolderCalibrationAndRate) {
  const CameraConfig c = parse(frames());
  ASSERT_TRUE(c.is<FramesCameraConfig>());
  EXPECT_STREQ(cameraKindName(c.source), "frames");
  const auto& f = *c.as<FramesCameraConfig>();
  EXPECT_EQ(f.folder, "img1");
  EXPECT_EQ(f.calibration, "cal.xml");
  EXPECT_EQ(f.rate_hz, 7.0);
  EXPECT_EQ(f.record_every, 1);
  json j = frames();
  j["rate_hz"] = 25;
  j["frames"]["record_every"] = 5;
  EXPECT_EQ(parse(j).as<FramesCameraConfig>()->rate_hz, 25.0);
  EXPECT_EQ(parse(j).as<FramesCameraConfig>()->record_every, 5);
}

TEST(FramesCameraConfig, RefusalsNameThePath) {
  json j = frames();
  j["frames"]["fps"] = 7;
  EXPECT_TRUE(startsWith(refused(j), "/cameras/2/frames/fps: renamed: a camera has one rate, /cameras/2/rate_hz"))
      << refused(j);
  j = frames();
  j.erase("calibration");
  EXPECT_EQ(refused(j), "/cameras/2/calibration: a frames camera needs its calibration (Tsai XML)");
  j = frames();
  j["frames"]["record_every"] = 0;
  EXPECT_EQ(refused(j), "/cameras/2/frames/record_every: must be in [1, 100000], got 0");
  j = frames();
  j["field_of_view"] = {{"min", {0, 0}}, {"max", {5, 5}}};
  EXPECT_TRUE(startsWith(refused(j), "/cameras/2/field_of_view: only an external or dds camera has field_of_view here"))
      << refused(j);
}

TEST(ExternalCameraConfig, ParsesItsOptionalCalibrationAndFieldOfView) {
  const CameraConfig bare = parse({{"id", "door"}, {"source", "external"}});
  ASSERT_TRUE(bare.is<ExternalCameraConfig>());
  EXPECT_STREQ(cameraKindName(bare.source), "external");
  EXPECT_FALSE(cameraRateHz(bare));  // it sends at its own rate
  EXPECT_TRUE(cameraFootprint(bare).empty());
  const CameraConfig c =
      parse({{"id", "door"}, {"source", "external"}, {"field_of_view", {{"min", {1, 1}}, {"max", {4, 5}}}}});
  ASSERT_TRUE(c.as<ExternalCameraConfig>()->field_of_view);
  EXPECT_EQ(c.as<ExternalCameraConfig>()->field_of_view->max.y, 5.0);
  EXPECT_EQ(cameraFootprint(c).size(), 4u);
}

TEST(ExternalCameraConfig, RefusalsNameThePath) {
  EXPECT_TRUE(startsWith(refused({{"id", "door"}, {"source", "external"}, {"rate_hz", 10}}),
                         "/cameras/2/rate_hz: an external camera sends at its own rate"));
  EXPECT_EQ(refused({{"id", "door"}, {"source", "external"}, {"field_of_view", {{"min", {4, 1}}, {"max", {1, 5}}}}}),
            "/cameras/2/field_of_view: max must exceed min on both axes");
  EXPECT_EQ(refused({{"id", "door"}, {"source", "external"}, {"colour", true}}),
            "/cameras/2/colour: is not a known member");
  EXPECT_TRUE(startsWith(refused({{"id", "door"}, {"source", "external"}, {"simulated", json::object()}}),
                         "/cameras/2/simulated: only a simulated camera has simulated here"));
}

TEST(DdsCameraConfig, ParsesItsOptionalCalibrationAndFieldOfView) {
  const CameraConfig c = parse({{"id", "view-001"}, {"source", "dds"}, {"calibration", "cal.xml"}});
  ASSERT_TRUE(c.is<DdsCameraConfig>());
  EXPECT_STREQ(cameraKindName(c.source), "dds");
  EXPECT_EQ(cameraCalibration(c), "cal.xml");
  EXPECT_FALSE(cameraRateHz(c));
}

TEST(DdsCameraConfig, RefusalsNameThePath) {
  EXPECT_TRUE(startsWith(refused({{"id", "view-001"}, {"source", "dds"}, {"rate_hz", 7}}),
                         "/cameras/2/rate_hz: a dds camera node sends at its own rate"));
  EXPECT_TRUE(startsWith(refused({{"id", "cam/*"}, {"source", "dds"}}),
                         "/cameras/2/id: a DDS camera's id names its partition"));
  EXPECT_TRUE(startsWith(refused({{"id", "view-001"}, {"source", "dds"}, {"replay", json::object()}}),
                         "/cameras/2/replay: only a replay camera has replay here"));
}

TEST(CameraConfig, UnknownKindNamesTheKinds) {
  EXPECT_EQ(refused({{"id", "x"}, {"source", "usb"}}),
            "/cameras/2/source: must be \"simulated\", \"external\", \"replay\", \"frames\" or \"dds\"");
  EXPECT_EQ(refused({{"id", "x"}}), "/cameras/2/source: is required");
}

// In a whole site, a camera's rate is bounded by the site's clock, whatever order the file has.
TEST(CameraConfig, TheSiteClockBoundsTheRate) {
  json doc = demoSiteDocument();
  doc["rates"] = {{"tracking_hz", 10}, {"inference_hz", 5}};
  EXPECT_EQ(refusal(doc),
            "/cameras/0/rate_hz: a simulated camera gives at most one frame per clock tick: at most "
            "rates.tracking_hz (10 Hz)");  // the demo's cameras say 30
  for (auto& c : doc["cameras"]) c.erase("rate_hz");
  const SiteConfig site = parseSite(doc);
  EXPECT_EQ(site.cameras[0].as<SimulatedCameraConfig>()->rate_hz, 10.0);  // the clock's, by default
}

}  // namespace
}  // namespace intent::server
