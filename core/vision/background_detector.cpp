#include "vision/background_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/background_segm.hpp>

#include "vision/foot_uncertainty.h"

namespace intent::vision {

namespace {

// A candidate person in pixels: half-open box [left, right) x [top, bottom) and the
// connected-component labels it is made of (more than one after a merge).
struct Blob {
  int left = 0, top = 0, right = 0, bottom = 0;
  std::vector<int> labels;
  int width() const { return right - left; }
  int height() const { return bottom - top; }
  Vec2 foot() const { return {0.5 * (left + right), static_cast<double>(bottom)}; }
};

Blob joined(const Blob& a, const Blob& b) {
  Blob j{std::min(a.left, b.left), std::min(a.top, b.top), std::max(a.right, b.right), std::max(a.bottom, b.bottom),
         a.labels};
  j.labels.insert(j.labels.end(), b.labels.begin(), b.labels.end());
  return j;
}

// The tight box of a blob's own pixels within columns [from, to); an empty box if it has none.
Blob tightWithin(const Blob& blob, const cv::Mat& labels, int from, int to) {
  Blob out{to, blob.bottom, from, blob.top, blob.labels};
  for (int y = blob.top; y < blob.bottom; ++y) {
    const int* row = labels.ptr<int>(y);
    for (int x = from; x < to; ++x) {
      if (std::find(blob.labels.begin(), blob.labels.end(), row[x]) == blob.labels.end()) continue;
      out.left = std::min(out.left, x), out.right = std::max(out.right, x + 1);
      out.top = std::min(out.top, y), out.bottom = std::max(out.bottom, y + 1);
    }
  }
  if (out.right <= out.left) return Blob{from, blob.top, from, blob.top, blob.labels};
  return out;
}

cv::Mat ellipse(int size_px) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(std::max(1, size_px), std::max(1, size_px)));
}

// The person-size gate on blobs: a box's height against a person standing at its foot point.
struct HeightGate {
  const Camera& camera;
  double person_height_m;
  double tol;  // relative height error accepted

  std::optional<double> expected(const Blob& b) const {
    return expectedPersonHeightPx(camera, b.foot(), person_height_m);
  }
  // The relative height error of a box against a person standing at its foot; nullopt when no
  // person could stand there.
  std::optional<double> heightError(const Blob& b) const {
    const auto e = expected(b);
    if (!e) return std::nullopt;
    return b.height() / *e - 1.0;
  }
  bool tallEnough(const Blob& b) const {
    const auto e = heightError(b);
    return e && std::abs(*e) <= tol;
  }
};

bool byBox(const Blob& a, const Blob& b) {
  return std::tie(a.left, a.top, a.right, a.bottom) < std::tie(b.left, b.top, b.right, b.bottom);
}

// The connected components large enough to matter, in box order. Labels are numbered in scan
// order by OpenCV; sorting by box keeps the output independent of how (or on how many threads)
// the labelling ran.
std::vector<Blob> componentBlobs(const cv::Mat& stats, int count, int min_area_px) {
  std::vector<Blob> blobs;
  for (int label = 1; label < count; ++label) {
    if (stats.at<int>(label, cv::CC_STAT_AREA) < min_area_px) continue;
    const int left = stats.at<int>(label, cv::CC_STAT_LEFT), top = stats.at<int>(label, cv::CC_STAT_TOP);
    blobs.push_back({left,
                     top,
                     left + stats.at<int>(label, cv::CC_STAT_WIDTH),
                     top + stats.at<int>(label, cv::CC_STAT_HEIGHT),
                     {label}});
  }
  std::sort(blobs.begin(), blobs.end(), byBox);
  return blobs;
}

// Greedy, first pair in box order first, until nothing joins. Only a piece that is not a
// person by itself is merged: two whole people one above the other stay two.
void mergeFragments(std::vector<Blob>& blobs, const HeightGate& gate, double min_overlap) {
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < blobs.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < blobs.size() && !merged; ++j) {
        const Blob &a = blobs[i], &b = blobs[j];
        const int overlap = std::min(a.right, b.right) - std::max(a.left, b.left);
        if (overlap < min_overlap * std::min(a.width(), b.width())) continue;
        if (gate.tallEnough(a) && gate.tallEnough(b)) continue;
        const Blob u = joined(a, b);
        const auto e = gate.heightError(u);
        if (!e || std::abs(*e) > gate.tol) continue;
        blobs[i] = u;
        blobs.erase(blobs.begin() + static_cast<std::ptrdiff_t>(j));
        merged = true;
      }
    }
  }
  std::sort(blobs.begin(), blobs.end(), byBox);
}

// A blob as tall as a person and at least split_min_people persons wide, cut into k boxes of
// about one person's width, each tight around its own pixels.
std::vector<Blob> splitWide(const std::vector<Blob>& blobs, const HeightGate& gate, const cv::Mat& labels,
                            const BackgroundDetectorParams& params) {
  std::vector<Blob> out;
  for (const Blob& b : blobs) {
    const auto expected = gate.expected(b);
    const double person_width = expected ? params.person_width_ratio * *expected : 0.0;
    if (!expected || !gate.tallEnough(b) || b.width() < params.split_min_people * person_width) {
      out.push_back(b);
      continue;
    }
    const int k = std::max(2, static_cast<int>(std::lround(b.width() / person_width)));
    for (int s = 0; s < k; ++s) {
      const int from = b.left + s * b.width() / k, to = b.left + (s + 1) * b.width() / k;
      const Blob slice = tightWithin(b, labels, from, to);
      if (slice.width() > 0) out.push_back(slice);
    }
  }
  return out;
}

// The blobs that pass the gate, as detections on the ground.
std::vector<tracking::Detection> toDetections(const std::vector<Blob>& blobs, const HeightGate& gate,
                                              const BackgroundDetectorParams& params) {
  std::vector<tracking::Detection> detections;
  for (const Blob& b : blobs) {
    const auto expected = gate.expected(b);
    if (!expected) continue;
    const double error = b.height() / *expected - 1.0;
    if (std::abs(error) > gate.tol || b.width() > params.max_width_ratio * *expected) continue;
    const auto ground = gate.camera.imageToGround(b.foot());
    const auto covariance = footCovariance(gate.camera, b.foot(), b.height(), params.foot);
    if (!ground || !covariance) continue;
    tracking::Detection d;
    d.camera = params.camera;
    d.ground_m = *ground;
    d.ground_covariance_m2 = *covariance;
    d.score = 1.0 - std::abs(error);  // 1 for exactly a person's height, 1 - tolerance at the gate
    d.box = {static_cast<double>(b.left), static_cast<double>(b.top), static_cast<double>(b.width()),
             static_cast<double>(b.height())};
    detections.push_back(d);
  }
  return detections;
}

}  // namespace

BackgroundDetector::BackgroundDetector(const Camera& camera, const BackgroundDetectorParams& params)
    : camera_(&camera),
      params_(params),
      model_(cv::createBackgroundSubtractorMOG2(params.history_frames, params.var_threshold, params.detect_shadows)),
      open_kernel_(ellipse(params.open_kernel_px)),
      close_kernel_(ellipse(params.close_kernel_px)) {
  checkPersonSizeGate(params.size);
  if (!(params.person_width_ratio > 0.0) || params.history_frames < 1)
    throw std::invalid_argument("BackgroundDetector: person width ratio and history must be positive");
}

BackgroundDetector::~BackgroundDetector() = default;
BackgroundDetector::BackgroundDetector(BackgroundDetector&&) noexcept = default;
BackgroundDetector& BackgroundDetector::operator=(BackgroundDetector&&) noexcept = default;

std::optional<double> BackgroundDetector::expectedHeightPx(Vec2 foot_px) const {
  return expectedPersonHeightPx(*camera_, foot_px, params_.size.person_height_m);
}

std::vector<tracking::Detection> BackgroundDetector::detect(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3) ||
      image.cols != camera_->width() || image.rows != camera_->height())
    throw std::invalid_argument("BackgroundDetector::detect: expected an 8-bit grey or BGR image of " +
                                std::to_string(camera_->width()) + "x" + std::to_string(camera_->height()));
  model_->apply(image, raw_, params_.learning_rate);
  // MOG2 marks shadows 127 and foreground 255: keep the foreground only.
  cv::threshold(raw_, foreground_, 200, 255, cv::THRESH_BINARY);
  cv::morphologyEx(foreground_, foreground_, cv::MORPH_OPEN, open_kernel_);
  cv::morphologyEx(foreground_, foreground_, cv::MORPH_CLOSE, close_kernel_);
  const int count = cv::connectedComponentsWithStats(foreground_, labels_, stats_, centroids_, 8, CV_32S);

  std::vector<Blob> blobs = componentBlobs(stats_, count, params_.min_component_area_px);
  const HeightGate gate{*camera_, params_.size.person_height_m, params_.size.height_tolerance};
  if (params_.merge_fragments) mergeFragments(blobs, gate, params_.merge_min_overlap);
  if (params_.split_wide) blobs = splitWide(blobs, gate, labels_, params_);
  return toDetections(blobs, gate, params_);
}

}  // namespace intent::vision
