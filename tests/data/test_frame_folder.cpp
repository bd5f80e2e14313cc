// FrameFolder on a made-up folder (gaps, stray files, a file that does not decode) and, where
// the data is there, PETS09-S2L1's view 1 frames through the background detector.

#include "intent/data/frame_folder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "../test_data_dir.h"
#include "intent/data/calibration.h"
#include "intent/data/data_file_error.h"
#include "intent/data/mot_files.h"
#include "vision/background_detector.h"

namespace intent::data {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("intent_frames_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void writeImage(const fs::path& p) {
  ASSERT_TRUE(cv::imwrite(p.string(), cv::Mat(6, 8, CV_8UC3, cv::Scalar(10, 20, 30))));
}

TEST(FrameFolder, ListsNumberedFramesAndReportsGapsAsGaps) {
  TempDir dir;
  for (const char* name : {"000001.jpg", "000002.jpg", "000004.jpg"}) writeImage(dir.path() / name);
  std::ofstream(dir.path() / "README.txt") << "not a frame\n";
  writeImage(dir.path() / "frame_0003.jpg");  // not digits only: not a frame
  const FrameFolder folder(dir.path().string());
  EXPECT_EQ(folder.first(), 1);
  EXPECT_EQ(folder.last(), 4);
  EXPECT_EQ(folder.gaps(), std::vector<std::int64_t>{3});
  EXPECT_TRUE(folder.has(2));
  EXPECT_FALSE(folder.has(3));
  EXPECT_FALSE(folder.read(3).has_value());
  EXPECT_FALSE(folder.read(9).has_value()) << "past the end";
  const auto image = folder.read(4);
  ASSERT_TRUE(image.has_value());
  EXPECT_EQ(image->cols, 8);
  EXPECT_EQ(image->type(), CV_8UC3);
}

TEST(FrameFolder, AFileThatDoesNotDecodeIsAnErrorNamingIt) {
  TempDir dir;
  writeImage(dir.path() / "000001.jpg");
  std::ofstream(dir.path() / "000002.jpg") << "this is no JPEG";
  const FrameFolder folder(dir.path().string());
  try {
    folder.read(2);
    FAIL() << "no error";
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.path(), (dir.path() / "000002.jpg").string());
    EXPECT_NE(std::string(e.what()).find("000002.jpg"), std::string::npos) << e.what();
  }
}

TEST(FrameFolder, NoFolderOrNoFramesIsAnError) {
  EXPECT_THROW(FrameFolder("/nonexistent/img1"), DataFileError);
  TempDir dir;
  std::ofstream(dir.path() / "README.txt") << "empty\n";
  EXPECT_THROW(FrameFolder(dir.path().string()), DataFileError);
  writeImage(dir.path() / "7.jpg");
  writeImage(dir.path() / "0007.jpg");
  EXPECT_THROW(FrameFolder(dir.path().string()), DataFileError) << "two files for frame 7";
}

std::string petsDir() { return test::dataDir() + "/pets09_s2l1"; }

#define REQUIRE_PETS_FRAMES()                 \
  if (!fs::is_directory(petsDir() + "/img1")) \
  GTEST_SKIP() << "PETS 2009 frames not found at " << petsDir() << "/img1 (set INTENT_DATA_DIR)"

TEST(PetsFrames, View1HasFrames1To795WithFrame689Missing) {
  REQUIRE_PETS_FRAMES();
  const FrameFolder folder(petsDir() + "/img1");
  EXPECT_EQ(folder.first(), 1);
  EXPECT_EQ(folder.last(), 795);
  EXPECT_EQ(folder.gaps(), std::vector<std::int64_t>{689}) << "the data README: 000689.jpg is missing";
  const auto image = folder.read(1);
  ASSERT_TRUE(image.has_value());
  EXPECT_EQ(image->cols, 768);
  EXPECT_EQ(image->rows, 576);
}

TEST(PetsFrames, ExpectedPersonHeightMatchesTheGroundTruthBoxes) {
  REQUIRE_PETS_FRAMES();
  const auto camera = readTsaiCamera(petsDir() + "/calibration_tsai/View_001.xml");
  const vision::BackgroundDetector detector(*camera);
  std::vector<double> ratios;
  for (const MotRow& r : readMot3d(petsDir() + "/motchallenge_3dmot2015/gt/gt.txt")) {
    // Boxes cut by the image border are shorter than the person.
    if (r.box_top < 1.0 || r.box_top + r.box_height > camera->height() - 1.0) continue;
    const auto h = detector.expectedHeightPx({r.box_left + 0.5 * r.box_width, r.box_top + r.box_height});
    if (h) ratios.push_back(r.box_height / *h);
  }
  ASSERT_GT(ratios.size(), 1000u);
  std::sort(ratios.begin(), ratios.end());
  // A 1.75 m person: the annotated boxes' median height is within 10 % of it.
  EXPECT_NEAR(ratios[ratios.size() / 2], 1.0, 0.1);
  std::printf("median annotated / expected height: %.3f over %zu boxes\n", ratios[ratios.size() / 2], ratios.size());
}

TEST(PetsFrames, TheDetectorFindsMostPeopleOfTheFirst60Frames) {
  REQUIRE_PETS_FRAMES();
  const auto camera = readTsaiCamera(petsDir() + "/calibration_tsai/View_001.xml");
  const auto gt = readMot3d(petsDir() + "/motchallenge_3dmot2015/gt/gt.txt");
  const FrameFolder folder(petsDir() + "/img1");
  vision::BackgroundDetector detector(*camera);
  std::size_t truths = 0, found = 0, detections = 0, explained = 0;
  for (std::int64_t f = 1; f <= 60; ++f) {
    const auto dets = detector.detect(*folder.read(f));
    if (f <= 20) continue;  // the background still holds the people of frame 1
    std::vector<Vec2> people;
    for (const MotRow& r : gt)
      if (r.frame == f) people.push_back({r.x, r.y});
    const auto near = [](Vec2 a, const auto& others, auto position) {
      return std::any_of(others.begin(), others.end(), [&](const auto& o) { return norm(position(o) - a) < 1.0; });
    };
    for (Vec2 p : people) found += near(p, dets, [](const tracking::Detection& d) { return d.ground_m; });
    for (const auto& d : dets) explained += near(d.ground_m, people, [](Vec2 v) { return v; });
    truths += people.size();
    detections += dets.size();
  }
  // Measured: 152 of 219 people found (0.69), 142 of 144 detections near a person. The bound
  // leaves room for a different OpenCV build; it catches a broken gate or foot point.
  std::printf("found %zu of %zu people, %zu of %zu detections near one\n", found, truths, explained, detections);
  EXPECT_GT(static_cast<double>(found) / static_cast<double>(truths), 0.6) << found << " of " << truths;
  EXPECT_GT(static_cast<double>(explained) / static_cast<double>(detections), 0.8) << explained << " of " << detections;
}

}  // namespace
}  // namespace intent::data
