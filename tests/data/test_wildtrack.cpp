// The WILDTRACK reader: its cameras against its own annotations (read in place; skipped where
// the data is not there), and bad files named with what is wrong in them.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../test_data_dir.h"
#include "intent/data/data_file_error.h"
#include "intent/data/wildtrack.h"

namespace intent::data {
namespace {

std::string wildtrackDir() { return test::dataDir() + "/wildtrack"; }

#define REQUIRE_WILDTRACK()                                                                 \
  if (!std::filesystem::exists(wildtrackDir() + "/calibrations/extrinsic/extr_CVLab1.xml")) \
  GTEST_SKIP() << "WILDTRACK data not found at " << wildtrackDir() << " (set INTENT_DATA_DIR)"

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string writeTemp(const std::string& name, const std::string& text) {
  // A folder per test process (ctest runs them in parallel); the file name itself is data here.
  const auto folder = std::filesystem::temp_directory_path() / ("intent_wildtrack_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const auto path = folder / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(Wildtrack, PositionGridFollowsTheReadme) {
  EXPECT_NEAR(wildtrackPosition(0).x, -3.0, 1e-12);
  EXPECT_NEAR(wildtrackPosition(0).y, -9.0, 1e-12);
  EXPECT_NEAR(wildtrackPosition(481).x, -3.0 + 0.025, 1e-12);
  EXPECT_NEAR(wildtrackPosition(481).y, -9.0 + 0.025, 1e-12);
}

TEST(Wildtrack, AnnotatedGroundPositionsLandOnTheBoxFeetInEveryView) {
  REQUIRE_WILDTRACK();
  const auto cameras = readWildtrackCameras(wildtrackDir());
  ASSERT_EQ(cameras.size(), 7u);
  // Ten steps spread over the sequence keep the test quick.
  std::vector<WildtrackStep> steps;
  for (int frame = 0; frame < 1000; frame += 100) {
    char name[64];
    std::snprintf(name, sizeof name, "/annotations_positions/%08d.json", frame);
    steps.push_back(readWildtrackAnnotation(wildtrackDir() + name));
  }
  EXPECT_EQ(steps[3].index, 60);
  EXPECT_DOUBLE_EQ(steps[3].stamp_s, 30.0);
  std::vector<std::vector<double>> errors(cameras.size());
  for (const auto& step : steps)
    for (const auto& person : step.people)
      for (const auto& b : person.boxes) {
        const auto px =
            cameras[static_cast<std::size_t>(b.view)]->worldToImage({person.ground_m.x, person.ground_m.y, 0.0});
        ASSERT_TRUE(px.has_value()) << kWildtrackViews[static_cast<std::size_t>(b.view)];
        errors[static_cast<std::size_t>(b.view)].push_back(
            norm(*px - Vec2{b.box.left + 0.5 * b.box.width, b.box.top + b.box.height}));
      }
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    ASSERT_GT(errors[c].size(), 20u) << kWildtrackViews[c];
    std::printf("%s: median %.1f px over %zu boxes\n", kWildtrackViews[c], median(errors[c]), errors[c].size());
    EXPECT_LT(median(errors[c]), 20.0) << kWildtrackViews[c];  // the data README: 3.5-16 px
  }
}

TEST(Wildtrack, FootPointsThroughEachCameraLandNearTheAnnotatedPosition) {
  REQUIRE_WILDTRACK();
  const auto cameras = readWildtrackCameras(wildtrackDir());
  const std::vector<WildtrackStep> steps{
      readWildtrackAnnotation(wildtrackDir() + "/annotations_positions/00000000.json")};
  const auto views = wildtrackDetections(steps, cameras);
  ASSERT_EQ(views.size(), 7u);
  std::vector<double> errors;
  for (const auto& view : views)
    for (const auto& d : view[0].detections) {
      ASSERT_TRUE(d.file_ground_m.has_value());
      errors.push_back(norm(d.ground_m - *d.file_ground_m));
      EXPECT_GT(d.ground_covariance_m2.determinant(), 0.0);
    }
  ASSERT_GT(errors.size(), 50u);
  EXPECT_LT(median(errors), 0.5);
}

TEST(Wildtrack, BadAnnotationNamesFileAndJsonPath) {
  const auto path = writeTemp(
      "00000005.json",
      R"([{"personID": 1, "positionID": 10, "views": [{"viewNum": 9, "xmin": 0, "ymin": 0, "xmax": 1, "ymax": 1}]}])");
  try {
    readWildtrackAnnotation(path);
    FAIL() << "accepted viewNum 9";
  } catch (const DataFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": /0/views/0/viewNum"), std::string::npos) << e.what();
  }
  const auto nameless = writeTemp("people.json", "[]");
  EXPECT_THROW(readWildtrackAnnotation(nameless), DataFileError);
  std::filesystem::remove(path);
  std::filesystem::remove(nameless);
}

TEST(Wildtrack, BadCalibrationNamesFileAndNode) {
  const auto intrinsic =
      writeTemp("intr_bad.xml",
                "<?xml version=\"1.0\"?>\n<opencv_storage>\n<camera_matrix>1 2 3</camera_matrix>\n</opencv_storage>\n");
  try {
    readWildtrackCalibration("/nonexistent/extr.xml", intrinsic);
    FAIL() << "accepted a 3-number camera matrix";
  } catch (const DataFileError& e) {
    EXPECT_NE(std::string(e.what()).find(intrinsic + ":3: <camera_matrix>: expected 9 numbers"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(intrinsic);
}

}  // namespace
}  // namespace intent::data
