// BackgroundDetector on synthetic frames: a still, textured background, then coloured
// rectangles moving over it, seen through PETS 2009 view 1's calibration (so the gate works on
// real perspective: a person is about 75 px tall mid image, 120 px near the bottom).

#include "vision/background_detector.h"

#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "pets_view1_camera.h"
#include "vision/tsai_camera.h"

namespace intent::vision {
namespace {

BackgroundDetectorParams testParams() {
  BackgroundDetectorParams p;
  p.learning_rate = 0.01;
  return p;
}

TsaiCamera view1() { return testing::petsView1Camera(); }

// Grey noise, the same every frame (a fixed seed): a background with texture but no motion.
cv::Mat background() {
  cv::Mat image(576, 768, CV_8UC3);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> grey(90, 110);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const auto g = static_cast<unsigned char>(grey(rng));
      image.at<cv::Vec3b>(y, x) = {g, g, g};
    }
  return image;
}

struct Rect {
  double foot_u, foot_v;  // bottom centre, px
  double width, height;   // px
};

// One frame: the background with saturated blue rectangles (not a shadow: MOG2 calls a pixel a
// shadow when it is a darker version of the background's own colour).
cv::Mat frameWith(const cv::Mat& bg, const std::vector<Rect>& rects) {
  cv::Mat image = bg.clone();
  for (const Rect& r : rects)
    cv::rectangle(image, cv::Point(static_cast<int>(r.foot_u - r.width / 2), static_cast<int>(r.foot_v - r.height)),
                  cv::Point(static_cast<int>(r.foot_u + r.width / 2) - 1, static_cast<int>(r.foot_v) - 1),
                  cv::Scalar(220, 60, 30), cv::FILLED);
  return image;
}

// Runs 8 frames of background, then `moving` frames in which the rectangles drift right by
// 4 px a frame; returns the detections of the last frame and where the rectangles ended up.
// The learning rate is fixed at 1 %: with OpenCV's schedule (1 / (2 x frames seen) early on) a
// uniform rectangle, which has no texture of its own, would turn into background within a few
// frames after a short background (a real person's pixels never stay that still).
std::vector<tracking::Detection> run(BackgroundDetector& detector, std::vector<Rect> rects, int moving,
                                     std::vector<Rect>* final_rects = nullptr) {
  const cv::Mat bg = background();
  for (int f = 0; f < 8; ++f) EXPECT_TRUE(detector.detect(bg).empty()) << "background frame " << f;
  std::vector<tracking::Detection> last;
  for (int f = 0; f < moving; ++f) {
    last = detector.detect(frameWith(bg, rects));
    for (Rect& r : rects) r.foot_u += 4.0;
  }
  for (Rect& r : rects) r.foot_u -= 4.0;
  if (final_rects) *final_rects = rects;
  return last;
}

TEST(BackgroundDetector, ExpectedHeightGrowsTowardsTheCamera) {
  const TsaiCamera camera = view1();
  const BackgroundDetector detector(camera, testParams());
  const auto far = detector.expectedHeightPx({400, 250});
  const auto near = detector.expectedHeightPx({400, 550});
  ASSERT_TRUE(far && near);
  EXPECT_GT(*far, 30.0);
  EXPECT_GT(*near, 1.3 * *far);
  EXPECT_FALSE(detector.expectedHeightPx({400, -2000}).has_value()) << "above the horizon";
}

TEST(BackgroundDetector, FindsOnePersonSizedMoverAtItsGroundPoint) {
  const TsaiCamera camera = view1();
  BackgroundDetector detector(camera, testParams());
  const double h = *detector.expectedHeightPx({300, 420});
  std::vector<Rect> where;
  const auto found = run(detector, {{300, 420, 0.4 * h, h}}, 6, &where);
  ASSERT_EQ(found.size(), 1u);
  const Vec2 truth = *camera.imageToGround({where[0].foot_u, where[0].foot_v});
  EXPECT_LT(norm(found[0].ground_m - truth), 0.15) << "foot point off the ground truth";
  EXPECT_NEAR(found[0].box.height, h, 2.0);
  EXPECT_NEAR(found[0].box.width, 0.4 * h, 2.0);
  EXPECT_GT(found[0].score, 0.9);
}

TEST(BackgroundDetector, GatesOutBlobsOfTheWrongSizeForTheirPlace) {
  const TsaiCamera camera = view1();
  BackgroundDetector detector(camera, testParams());
  const double h = *detector.expectedHeightPx({200, 420});
  const double h2 = *detector.expectedHeightPx({550, 420});
  // A knee-high box (a dog, a bag) and one twice a person's height (a van) move like people.
  const auto found = run(detector, {{200, 420, 0.4 * h, 0.4 * h}, {550, 420, 0.8 * h2, 2.0 * h2}}, 6);
  EXPECT_TRUE(found.empty()) << found.size() << " detections, first box height " << found[0].box.height;
}

TEST(BackgroundDetector, SplitsTwoPeopleSideBySide) {
  const TsaiCamera camera = view1();
  BackgroundDetectorParams params = testParams();
  BackgroundDetector detector(camera, params);
  const double h = *detector.expectedHeightPx({350, 450});
  const auto found = run(detector, {{350, 450, 0.8 * h, h}}, 6);
  EXPECT_EQ(found.size(), 2u);
  params.split_wide = false;
  BackgroundDetector whole(camera, params);
  EXPECT_EQ(run(whole, {{350, 450, 0.8 * h, h}}, 6).size(), 1u);
}

TEST(BackgroundDetector, MergesAPersonCutInTwoAcrossTheWaist) {
  const TsaiCamera camera = view1();
  BackgroundDetectorParams params = testParams();
  BackgroundDetector detector(camera, params);
  const double h = *detector.expectedHeightPx({350, 450});
  // Legs and torso, 12 px apart: more than the closing kernel bridges.
  const double legs = 0.45 * h, gap = 12.0;
  const std::vector<Rect> pieces{{350, 450, 0.4 * h, legs}, {350, 450 - legs - gap, 0.4 * h, h - legs - gap}};
  const auto found = run(detector, pieces, 6);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].box.height, h, 2.0);
  params.merge_fragments = false;
  BackgroundDetector apart(camera, params);
  EXPECT_TRUE(run(apart, pieces, 6).empty()) << "each piece alone is too short for a person";
}

TEST(BackgroundDetector, RefusesAnImageOfAnotherSize) {
  const TsaiCamera camera = view1();
  BackgroundDetector detector(camera, testParams());
  EXPECT_THROW(detector.detect(cv::Mat(100, 100, CV_8UC3, cv::Scalar::all(0))), std::invalid_argument);
}

}  // namespace
}  // namespace intent::vision
