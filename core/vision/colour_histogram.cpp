#include "vision/colour_histogram.h"

#include "tracking/appearance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace intent::vision {

ColourHistogram colourHistogram(const cv::Mat& bgr, const tracking::BoxPx& box, const cv::Mat& mask,
                                const ColourHistogramParams& params) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("colourHistogram: expected an 8-bit BGR image");
  if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != bgr.size()))
    throw std::invalid_argument("colourHistogram: the mask must be 8-bit, one channel, the image's size");
  if (params.hue_bins < 1 || params.saturation_bins < 1 || params.grey_value_bins < 1 || params.min_saturation > 254)
    throw std::invalid_argument("colourHistogram: every bin count must be at least 1, min_saturation below 255");
  ColourHistogram h{params.hue_bins, params.saturation_bins, params.grey_value_bins, {}};
  h.mass.assign(static_cast<std::size_t>(params.hue_bins * params.saturation_bins + params.grey_value_bins), 0.0);

  const int x0 = std::clamp(static_cast<int>(std::floor(box.left)), 0, bgr.cols);
  const int y0 = std::clamp(static_cast<int>(std::floor(box.top)), 0, bgr.rows);
  const int x1 = std::clamp(static_cast<int>(std::ceil(box.left + box.width)), 0, bgr.cols);
  const int y1 = std::clamp(static_cast<int>(std::ceil(box.top + box.height)), 0, bgr.rows);
  if (x1 <= x0 || y1 <= y0) return h;
  cv::Mat hsv;
  cv::cvtColor(bgr(cv::Rect(x0, y0, x1 - x0, y1 - y0)), hsv, cv::COLOR_BGR2HSV);  // H 0..179, S and V 0..255

  const int chromatic = params.hue_bins * params.saturation_bins;
  const int s_span = 256 - params.min_saturation;
  double total = 0.0;
  for (int y = 0; y < hsv.rows; ++y) {
    const auto* px = hsv.ptr<cv::Vec3b>(y);
    const auto* m = mask.empty() ? nullptr : mask.ptr<unsigned char>(y0 + y) + x0;
    for (int x = 0; x < hsv.cols; ++x) {
      if (m && m[x] == 0) continue;
      const int hue = px[x][0], sat = px[x][1], val = px[x][2];
      int bin;
      if (sat >= params.min_saturation && val >= params.min_value)
        bin = std::min(hue * params.hue_bins / 180, params.hue_bins - 1) * params.saturation_bins +
              (sat - params.min_saturation) * params.saturation_bins / s_span;
      else bin = chromatic + val * params.grey_value_bins / 256;
      h.mass[static_cast<std::size_t>(bin)] += 1.0;
      total += 1.0;
    }
  }
  if (total > 0.0)
    for (double& v : h.mass) v /= total;
  return h;
}

double bhattacharyyaDistance(const ColourHistogram& a, const ColourHistogram& b) {
  if (a.hue_bins != b.hue_bins || a.saturation_bins != b.saturation_bins || a.grey_value_bins != b.grey_value_bins ||
      a.mass.size() != b.mass.size())
    throw std::invalid_argument("bhattacharyyaDistance: histograms with different bins");
  return tracking::bhattacharyyaDistance(a.mass, b.mass);
}

}  // namespace intent::vision
