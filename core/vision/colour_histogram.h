#pragma once
// The colour of a person's box as a normalised HSV histogram, and the Bhattacharyya distance
// between two of them: what PTracking keeps per track to give identities back when a group of
// people occluding each other splits up. Pure functions of the pixels.
//
// Hue is only meaningful where a pixel has colour, so pixels darker or greyer than the
// thresholds below go to a separate row of value bins instead (a dark coat and a white shirt
// still differ).

#include <vector>

#include <opencv2/core.hpp>

#include "tracking/detection.h"

namespace intent::vision {

struct ColourHistogramParams {
  int hue_bins = 16;        // over OpenCV's 0..180 hue (2 degrees per unit)
  int saturation_bins = 4;  // over min_saturation..255
  int grey_value_bins = 4;  // over 0..255, for the pixels without a reliable hue
  int min_saturation = 40;  // 0..255: below, hue is noise
  int min_value = 40;       // 0..255: below, hue is noise
};

struct ColourHistogram {
  int hue_bins = 0, saturation_bins = 0, grey_value_bins = 0;
  // hue_bins x saturation_bins chromatic bins (hue major), then grey_value_bins; sums to 1, or
  // all zero when the region held no pixel.
  std::vector<double> mass;
};

// The histogram of an 8-bit BGR image inside a box (clipped to the image). An optional 8-bit
// mask of the image's size restricts it to non-zero pixels (a foreground mask: the person,
// not the floor around them). Throws std::invalid_argument for another image type or mask size.
ColourHistogram colourHistogram(const cv::Mat& bgr, const tracking::BoxPx& box, const cv::Mat& mask = {},
                                const ColourHistogramParams& params = {});

// sqrt(1 - sum_i sqrt(a_i b_i)): 0 for identical histograms, 1 for disjoint ones (and when
// either is empty). Throws std::invalid_argument when the bin layouts differ.
double bhattacharyyaDistance(const ColourHistogram& a, const ColourHistogram& b);

}  // namespace intent::vision
