#include "vision/colour_histogram.h"

#include <gtest/gtest.h>

#include <numeric>

#include <opencv2/imgproc.hpp>

namespace intent::vision {
namespace {

cv::Mat twoColours() {
  // Left half red, right half blue, a grey strip along the bottom.
  cv::Mat image(100, 100, CV_8UC3, cv::Scalar(0, 0, 200));
  image(cv::Rect(50, 0, 50, 100)).setTo(cv::Scalar(200, 0, 0));
  image(cv::Rect(0, 90, 100, 10)).setTo(cv::Scalar(128, 128, 128));
  return image;
}

double sum(const ColourHistogram& h) { return std::accumulate(h.mass.begin(), h.mass.end(), 0.0); }

TEST(ColourHistogram, IsNormalisedAndLaidOutAsDocumented) {
  const ColourHistogramParams p;
  const auto h = colourHistogram(twoColours(), {0, 0, 100, 100});
  EXPECT_EQ(h.mass.size(), static_cast<std::size_t>(p.hue_bins * p.saturation_bins + p.grey_value_bins));
  EXPECT_NEAR(sum(h), 1.0, 1e-12);
  double grey = 0.0;
  for (int i = p.hue_bins * p.saturation_bins; i < static_cast<int>(h.mass.size()); ++i)
    grey += h.mass[static_cast<std::size_t>(i)];
  EXPECT_NEAR(grey, 0.1, 1e-12) << "the grey strip has no hue";
}

TEST(ColourHistogram, DistanceIsZeroForTheSameColoursAndOneForDisjointOnes) {
  const cv::Mat image = twoColours();
  const auto red = colourHistogram(image, {0, 0, 50, 90});
  const auto red_again = colourHistogram(image, {10, 10, 30, 60});
  const auto blue = colourHistogram(image, {50, 0, 50, 90});
  EXPECT_NEAR(bhattacharyyaDistance(red, red_again), 0.0, 1e-7);
  EXPECT_NEAR(bhattacharyyaDistance(red, blue), 1.0, 1e-12);
  const auto mixed = colourHistogram(image, {25, 0, 50, 90});  // half red, half blue
  const double d = bhattacharyyaDistance(red, mixed);
  EXPECT_NEAR(d, std::sqrt(1.0 - std::sqrt(0.5)), 1e-9);
  EXPECT_DOUBLE_EQ(d, bhattacharyyaDistance(mixed, red)) << "symmetric";
}

TEST(ColourHistogram, MaskKeepsOnlyItsPixelsAndBoxesAreClipped) {
  const cv::Mat image = twoColours();
  cv::Mat mask(image.size(), CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(60, 0, 20, 80)).setTo(255);  // blue only
  const auto masked = colourHistogram(image, {0, 0, 100, 100}, mask);
  EXPECT_NEAR(bhattacharyyaDistance(masked, colourHistogram(image, {50, 0, 50, 90})), 0.0, 1e-7);
  const auto clipped = colourHistogram(image, {-40, -40, 60, 60});  // only 20 x 20 red inside
  EXPECT_NEAR(bhattacharyyaDistance(clipped, colourHistogram(image, {0, 0, 50, 90})), 0.0, 1e-7);
  const auto outside = colourHistogram(image, {200, 200, 10, 10});
  EXPECT_EQ(sum(outside), 0.0);
  EXPECT_EQ(bhattacharyyaDistance(outside, masked), 1.0);
}

TEST(ColourHistogram, RefusesOtherImagesAndMismatchedBins) {
  EXPECT_THROW(colourHistogram(cv::Mat(10, 10, CV_8UC1), {0, 0, 5, 5}), std::invalid_argument);
  EXPECT_THROW(colourHistogram(twoColours(), {0, 0, 5, 5}, cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
  ColourHistogramParams coarse;
  coarse.hue_bins = 8;
  EXPECT_THROW(bhattacharyyaDistance(colourHistogram(twoColours(), {0, 0, 5, 5}),
                                     colourHistogram(twoColours(), {0, 0, 5, 5}, {}, coarse)),
               std::invalid_argument);
}

}  // namespace
}  // namespace intent::vision
