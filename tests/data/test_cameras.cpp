// Camera models against the real PETS 2009 calibration and ground truth (read in place; skipped
// where the data is not there).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../test_data_dir.h"
#include "intent/data/calibration.h"
#include "intent/data/data_file_error.h"
#include "intent/data/detections.h"
#include "intent/data/mot_files.h"

namespace intent::data {
namespace {

std::string petsDir() { return test::dataDir() + "/pets09_s2l1"; }

#define REQUIRE_PETS()                                                        \
  if (!std::filesystem::exists(petsDir() + "/calibration_tsai/View_001.xml")) \
  GTEST_SKIP() << "PETS 2009 data not found at " << petsDir() << " (set INTENT_DATA_DIR)"

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double pointInPolygon(const std::vector<Vec2>& poly, Vec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      inside = !inside;
  return inside;
}

TEST(TsaiCamera, GroundTruthWorldPointsLandOnTheBoxFeetOfView1) {
  REQUIRE_PETS();
  const auto camera = readTsaiCamera(petsDir() + "/calibration_tsai/View_001.xml");
  const auto gt = readMot3d(petsDir() + "/motchallenge_3dmot2015/gt/gt.txt");
  std::vector<double> errors;
  for (const MotRow& r : gt) {
    const auto px = camera->worldToImage({r.x, r.y, 0.0});
    ASSERT_TRUE(px.has_value());
    errors.push_back(norm(*px - Vec2{r.box_left + 0.5 * r.box_width, r.box_top + r.box_height}));
  }
  EXPECT_LT(median(errors), 3.0);  // the data README measured 2.2 px
  EXPECT_LT(*std::max_element(errors.begin(), errors.end()), 4.0);
}

TEST(Cameras, PixelToGroundInvertsGroundToPixelForViews1_3_8InBothModels) {
  REQUIRE_PETS();
  const auto gt = readMot3d(petsDir() + "/motchallenge_3dmot2015/gt/gt.txt");
  for (const char* view : {"View_001", "View_003", "View_008"}) {
    const auto tsai = readTsaiCamera(petsDir() + "/calibration_tsai/" + view + ".xml");
    const vision::PinholeCamera pinhole(
        view, readPinholeCalibration(petsDir() + "/calibration_opencv_mot3d/calibration.json", view, tsai->width(),
                                     tsai->height()));
    std::vector<double> disagreement;
    for (std::size_t i = 0; i < gt.size(); i += 7) {
      const Vec2 world{gt[i].x, gt[i].y};
      // Distortion models hold inside the image only; views 3 and 8 do not see everyone.
      const auto seen = tsai->worldToImage({world.x, world.y, 0.0});
      if (!seen || seen->x < 0 || seen->y < 0 || seen->x >= tsai->width() || seen->y >= tsai->height()) continue;
      for (const vision::Camera* cam :
           {static_cast<const vision::Camera*>(tsai.get()), static_cast<const vision::Camera*>(&pinhole)}) {
        const auto px = cam->worldToImage({world.x, world.y, 0.0});
        ASSERT_TRUE(px.has_value()) << view;
        const auto back = cam->imageToGround(*px);
        ASSERT_TRUE(back.has_value()) << view;
        EXPECT_LT(norm(*back - world), 1e-3) << view << " " << cam->name();
      }
      const auto a = tsai->worldToImage({world.x, world.y, 0.0});
      const auto b = pinhole.worldToImage({world.x, world.y, 0.0});
      disagreement.push_back(norm(*a - *b));
    }
    ASSERT_GT(disagreement.size(), 50u) << view;
    EXPECT_LT(median(disagreement), 5.0) << view << ": the two calibrations should agree to a few pixels";
  }
}

TEST(Cameras, View1FootprintContainsTheGroundTruth) {
  REQUIRE_PETS();
  const auto camera = readTsaiCamera(petsDir() + "/calibration_tsai/View_001.xml");
  const auto footprint = camera->groundFootprint();
  ASSERT_GE(footprint.size(), 10u);
  const auto gt = readMot3d(petsDir() + "/motchallenge_3dmot2015/gt/gt.txt");
  std::size_t inside = 0;
  for (const MotRow& r : gt) inside += pointInPolygon(footprint, {r.x, r.y}) ? 1 : 0;
  EXPECT_GT(static_cast<double>(inside) / static_cast<double>(gt.size()), 0.97);
  const vision::Vec3 c = camera->centre();
  EXPECT_GT(c.z, 5.0);  // mounted high above the ground
}

TEST(Detections, BoxFeetThroughTheCalibrationAgreeWithTheFilesOwnWorldPoints) {
  REQUIRE_PETS();
  const auto camera = readTsaiCamera(petsDir() + "/calibration_tsai/View_001.xml");
  DetectionSourceParams p;
  p.min_score = 50.0;
  const auto frames = readMotDetections(petsDir() + "/motchallenge_3dmot2015/det/det.txt", *camera, p);
  ASSERT_EQ(frames.size(), 795u);
  std::vector<double> gaps;
  for (const auto& f : frames)
    for (const auto& d : f.detections) gaps.push_back(norm(d.ground_m - *d.file_ground_m));
  ASSERT_GT(gaps.size(), 3000u);
  EXPECT_LT(median(gaps), 0.2);  // metres: the file's columns are a check, not the input
  const auto kp = readKeypointDetections(
      petsDir() + "/detections_mot3d_keypointrcnn/keypointsrcnn_resnet50_fpn_View_001_finetuned_2.json", *camera,
      {0, 0.5, 1.0 / 7.0, 795});
  ASSERT_EQ(kp.size(), 795u);
  EXPECT_EQ(kp.front().frame, 1);               // PETS frame 0 is MOT frame 1
  EXPECT_GE(kp.front().detections.size(), 3u);  // the ground truth has 3 people in frame 1
}

// The keypoint detector also reports things that are not people (a traffic cone in the middle
// of PETS's view 1 and 3 scores up to 0.9). The size gate drops boxes that are not a standing
// person's height at their foot point, and keeps the people.
TEST(Detections, TheSizeGateDropsBoxesThatAreNotPeopleAndKeepsThePeople) {
  REQUIRE_PETS();
  const auto camera = readTsaiCamera(petsDir() + "/calibration_tsai/View_001.xml");
  const auto gt = readMot3d(petsDir() + "/motchallenge_3dmot2015/gt/gt.txt");
  const std::string path =
      petsDir() + "/detections_mot3d_keypointrcnn/keypointsrcnn_resnet50_fpn_View_001_finetuned_2.json";
  DetectionSourceParams gated{0, 0.5, 1.0 / 7.0, 795};
  DetectionSourceParams all = gated;
  all.person_size.reset();
  // Per detection: whether it lies within 1 m of a ground-truth person (a person), more than
  // 2 m from all of them (something else, or someone not annotated), or in between.
  const auto classify = [&](const std::vector<tracking::DetectionFrame>& frames) {
    std::size_t near = 0, far = 0;
    for (const auto& f : frames)
      for (const auto& d : f.detections) {
        double nearest = 1e9;
        for (const MotRow& r : gt)
          if (r.frame == f.frame) nearest = std::min(nearest, norm(d.ground_m - Vec2{r.x, r.y}));
        near += nearest <= 1.0;
        far += nearest > 2.0;
      }
    return std::pair{near, far};
  };
  const auto [near_all, far_all] = classify(readKeypointDetections(path, *camera, all));
  const auto [near_kept, far_kept] = classify(readKeypointDetections(path, *camera, gated));
  std::printf("near a person: %zu of %zu kept; far from everyone: %zu of %zu kept\n", near_kept, near_all, far_kept,
              far_all);
  ASSERT_GT(near_all, 4000u);
  EXPECT_GT(static_cast<double>(near_kept), 0.98 * static_cast<double>(near_all));
  EXPECT_LT(static_cast<double>(far_kept), 0.75 * static_cast<double>(far_all));
}

TEST(Calibration, AMissingValueNamesFileLineAndField) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("intent_bad_tsai_" + std::to_string(::getpid()) + ".xml")).string();
  std::ofstream(path) << "<Camera name=\"x\">\n<Geometry width=\"768\" height=\"576\" dpx=\"0.005\" dpy=\"0.005\"/>\n"
                         "<Intrinsic kappa1=\"0\" cx=\"1\" cy=\"1\" sx=\"1\"/>\n<Extrinsic tx=\"0\"/>\n</Camera>\n";
  try {
    readTsaiCamera(path);
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_NE(std::string(e.what()).find("<Intrinsic> has no focal"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// The attribute scanner (which replaced std::regex (\w+)\s*=\s*"([^"]*)"): spaces and line
// breaks around '=', words that are no attribute, a quoted value holding '=' and spaces, and a
// repeated name (the later wins) all read as the regex read them.
TEST(Calibration, AttributesReadAsTheRegexReadThem) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("intent_odd_tsai_" + std::to_string(::getpid()) + ".xml")).string();
  std::ofstream(path)
      << "<Camera stray name\n=\t\"View 1 = left\">\n"
         "<Geometry width =\"768\" height= \"576\" junk \"x\" dpx=\"0.005\" dpy=\"0.003\" dpy=\"0.004\"/>\n"
         "<Intrinsic focal=\"5.5\" kappa1=\"0\" cx=\"1\" cy=\"2\" sx=\"1\"/>\n"
         "<Extrinsic tx=\"1\" ty=\"2\" tz=\"3\" rx=\"0.1\" ry=\"0.2\" rz=\"0.3\" unclosed=\"/>\n</Camera>\n";
  std::string name;
  const vision::TsaiCalibration c = readTsaiCalibration(path, &name);
  EXPECT_EQ(name, "View 1 = left");
  EXPECT_EQ(c.width, 768);
  EXPECT_EQ(c.height, 576);
  EXPECT_EQ(c.dpy_mm, 0.004);
  EXPECT_EQ(c.cy_px, 2.0);
  EXPECT_EQ(c.rz_rad, 0.3);
  std::filesystem::remove(path);
}

// fuzz_tsai_calibration's finding: height="57422149053e+02" was cast to int (undefined
// behaviour, UBSan stopped the run); an image side is now a whole number of pixels in range.
TEST(Calibration, AnImageSideBeyondRangeNamesFileLineAndField) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("intent_big_tsai_" + std::to_string(::getpid()) + ".xml")).string();
  for (const char* height : {"57422149053e+02", "576.5", "0"}) {
    std::ofstream(path) << "<Camera name=\"x\">\n<Geometry width=\"768\" height=\"" << height
                        << "\" dpx=\"0.005\" dpy=\"0.005\"/>\n</Camera>\n";
    try {
      readTsaiCamera(path);
      FAIL() << height;
    } catch (const DataFileError& e) {
      EXPECT_EQ(e.line(), 2u);
      EXPECT_NE(std::string(e.what()).find("<Geometry> height must be a whole number of pixels in 1..100000"),
                std::string::npos)
          << e.what();
    }
  }
  std::filesystem::remove(path);
}

// fuzz_mot_detections' finding: a frame number of 28888888888 made readMotDetections lay out
// that many empty frames (ASan: a 1.8 TB allocation); a frame beyond kMaxMotFrame is refused
// naming the file and the line, by the reader every MOT file goes through.
TEST(Detections, AFrameBeyondAnySequenceNamesFileAndLine) {
  REQUIRE_PETS();
  const auto camera = readTsaiCamera(petsDir() + "/calibration_tsai/View_001.xml");
  const std::string finding = std::string(INTENT_FUZZ_FINDINGS_DIR) + "/mot_detections-frame-beyond-memory";
  ASSERT_TRUE(std::filesystem::exists(finding)) << finding;
  try {
    readMotDetections(finding, *camera, {});
    FAIL() << "read a frame number of 28888888888";
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_NE(std::string(e.what()).find("frame 28888888888 is beyond 1000000"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace intent::data
