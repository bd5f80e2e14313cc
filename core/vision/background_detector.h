#pragma once
// People from a fixed camera by background subtraction: OpenCV's MOG2 (Zivkovic 2004) gives a
// foreground mask, morphology cleans it, connected components become boxes, and each box is
// kept only if it is about as tall in the image as a person standing at its foot point would be.
// The expected height comes from the calibration (vision/person_size.h), so the size gate
// needs no per-camera pixel numbers.
//
// Two repairs before the gate, each optional and measured in docs/tracking.md:
//   merge  pieces of one person stacked on top of each other (a torso and legs split by a
//          background of the same colour) join when together they make one person's height;
//   split  a blob as tall as a person but several persons wide (people walking side by side)
//          is cut into k boxes of about one person's width.
//
// The detector owns the background model, so frames must come in order; it does no I/O.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "tracking/detection.h"
#include "vision/camera.h"
#include "vision/foot_uncertainty.h"
#include "vision/person_size.h"

namespace cv {
class BackgroundSubtractorMOG2;
}

namespace intent::vision {

struct BackgroundDetectorParams {
  int camera = 0;                // index reported in each Detection
  FootUncertaintyParams foot{};  // each foot point's covariance

  // MOG2. history 500 frames (OpenCV's default): at PETS's 7 fps about 70 s, long enough that
  // a person standing still for a few seconds does not become background.
  int history_frames = 500;
  // Squared Mahalanobis distance beyond which a pixel is foreground (OpenCV's default, 16).
  double var_threshold = 16.0;
  // Shadows are marked by MOG2 and dropped: a shadow's box would put the feet off the person
  // (on PETS view 1, keeping them costs 23 MOTA points: docs/tracking.md).
  bool detect_shadows = true;
  // Share of the model each frame replaces; negative: OpenCV's own schedule, 1 / min(2 x frames
  // seen, history), fast at the start so that the people in the first frame fade out of the
  // background within a few seconds.
  double learning_rate = -1.0;

  // Cleaning, in pixels at the image's own resolution. Opening removes speckle smaller than
  // the kernel; closing fills gaps inside a body (a pixel-wide gap between arm and torso).
  int open_kernel_px = 3;
  int close_kernel_px = 7;
  // Components smaller than this are noise, whatever their place (a person 40 px tall and
  // 12 px wide covers far more).
  int min_component_area_px = 60;

  // The gate (vision/person_size.h): a box passes when its height is within a tolerance of a
  // person's expected at its foot point; the same gate as for every other detection source.
  PersonSizeGate size{};
  // A person's box is about this wide for its height (shoulders about 0.45 m, walking legs).
  double person_width_ratio = 0.4;
  // Boxes wider than max_width_ratio x their expected height are not one person (a car, a
  // crowd blob too short to split); 1.0 is two and a half person widths.
  double max_width_ratio = 1.0;

  // Merge pieces stacked vertically: they must overlap horizontally by at least this share of
  // the narrower one, and the joined box must still pass the height gate.
  bool merge_fragments = true;
  double merge_min_overlap = 0.5;

  // Split a box k = round(width / expected width) ways when it is at least split_min_people
  // expected widths wide. 1.6 rather than 2: two people walking side by side overlap a little
  // in the image, and one person's box rarely exceeds 1.3 widths (a stride, a swinging arm).
  bool split_wide = true;
  double split_min_people = 1.6;
};

class BackgroundDetector {
 public:
  // Keeps a reference to the camera, which must outlive the detector.
  BackgroundDetector(const Camera& camera, const BackgroundDetectorParams& params = {});
  ~BackgroundDetector();
  BackgroundDetector(BackgroundDetector&&) noexcept;
  BackgroundDetector& operator=(BackgroundDetector&&) noexcept;

  // One frame (8-bit, 1 or 3 channels, the camera's size; std::invalid_argument otherwise):
  // updates the background model and returns the people found, ordered left to right.
  std::vector<tracking::Detection> detect(const cv::Mat& image);

  // The cleaned foreground mask of the last frame (255 foreground), for inspection.
  const cv::Mat& foreground() const { return foreground_; }
  // Height in pixels a person would have with their feet at this pixel; nullopt where the
  // pixel's ray misses the ground or the head does not project.
  std::optional<double> expectedHeightPx(Vec2 foot_px) const;

  const BackgroundDetectorParams& params() const { return params_; }

 private:
  const Camera* camera_;
  BackgroundDetectorParams params_;
  cv::Ptr<cv::BackgroundSubtractorMOG2> model_;
  cv::Mat raw_, foreground_, labels_, stats_, centroids_;
  cv::Mat open_kernel_, close_kernel_;
};

}  // namespace intent::vision
