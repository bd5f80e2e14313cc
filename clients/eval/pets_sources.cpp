#include "pets_sources.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <opencv2/core/utility.hpp>

#include "intent/data/calibration.h"
#include "intent/data/data_file_error.h"
#include "intent/data/detections.h"
#include "intent/data/frame_folder.h"
#include "vision/colour_histogram.h"

namespace intent::eval_cli {

namespace {

constexpr double kSecondsPerFrame = 1.0 / 7.0;  // PETS09-S2L1 runs at 7 fps

// OpenCV's threads for the detection. MOG2 runs rows in parallel (8.0 ms a frame on one
// thread, 2.9 ms on two, measured here); JPEG decoding (3.4 ms) stays on one, so more than two
// threads gain little, and this is a shared two-core machine. Every pixel's model is
// independent, so the output is the same on any number of threads (checked: identical --out).
constexpr int kDetectionThreads = 2;

// Sets OpenCV's thread count for a scope and puts the caller's back afterwards.
class OpenCvThreads {
 public:
  explicit OpenCvThreads(int threads) : previous_(cv::getNumThreads()) { cv::setNumThreads(threads); }
  ~OpenCvThreads() { cv::setNumThreads(previous_); }
  OpenCvThreads(const OpenCvThreads&) = delete;
  OpenCvThreads& operator=(const OpenCvThreads&) = delete;

 private:
  int previous_;
};

// View 1's raw frames through the background detector. A frame with no file is a gap: no
// detections, and the background model does not see it either.
std::vector<tracking::DetectionFrame> detectInFrames(const data::FrameFolder& folder, const vision::Camera& camera,
                                                     std::int64_t frames,
                                                     const vision::BackgroundDetectorParams& params,
                                                     PetsDetections& out) {
  const OpenCvThreads threads(std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, kDetectionThreads));
  vision::BackgroundDetector detector(camera, params);
  std::vector<tracking::DetectionFrame> result(static_cast<std::size_t>(frames));
  const auto started = std::chrono::steady_clock::now();
  for (std::int64_t f = 1; f <= frames; ++f) {
    auto& frame = result[static_cast<std::size_t>(f - 1)];
    frame.frame = f;
    frame.stamp_s = static_cast<double>(f - 1) * kSecondsPerFrame;
    const auto image = folder.read(f);
    if (!image) {
      out.missing_frames.push_back(f);
      continue;
    }
    if (image->cols != camera.width() || image->rows != camera.height())
      throw data::DataFileError(folder.path(f), 0,
                                "image is " + std::to_string(image->cols) + "x" + std::to_string(image->rows) +
                                    ", camera " + camera.name() + " is " + std::to_string(camera.width()) + "x" +
                                    std::to_string(camera.height()));
    frame.detections = detector.detect(*image);
    // Each person's colours, inside the foreground only (the floor around them is not them).
    for (tracking::Detection& d : frame.detections)
      d.appearance = vision::colourHistogram(*image, d.box, detector.foreground()).mass;
  }
  out.detector_fps =
      static_cast<double>(frames) / std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace

PetsDetections petsDetections(const std::filesystem::path& dir, const std::string& setup, std::int64_t frames,
                              const vision::BackgroundDetectorParams& detector,
                              const vision::FootUncertaintyParams& foot) {
  PetsDetections out;
  const auto camera = [&](const std::string& view) {
    out.cameras.push_back(data::readTsaiCamera((dir / ("calibration_tsai/View_" + view + ".xml")).string()));
    out.ids.push_back("view-" + view);
    return out.cameras.back().get();
  };
  data::DetectionSourceParams source;
  source.frames = frames;
  source.seconds_per_frame = kSecondsPerFrame;
  source.foot = foot;
  if (setup == "mono") {
    source.min_score = 50.0;
    out.per_camera.push_back(
        data::readMotDetections((dir / "motchallenge_3dmot2015/det/det.txt").string(), *camera("001"), source));
  } else if (setup == "multi") {
    source.min_score = 0.5;
    int index = 0;
    for (const char* view : {"001", "003", "008"}) {
      source.camera = index++;
      out.per_camera.push_back(data::readKeypointDetections(
          (dir /
           ("detections_mot3d_keypointrcnn/keypointsrcnn_resnet50_fpn_View_" + std::string(view) + "_finetuned_2.json"))
              .string(),
          *camera(view), source));
    }
  } else if (setup == "frames") {
    const data::FrameFolder folder((dir / "img1").string());
    vision::BackgroundDetectorParams with_foot = detector;
    with_foot.foot = foot;
    out.per_camera.push_back(detectInFrames(folder, *camera("001"), frames, with_foot, out));
  } else {
    throw std::invalid_argument("unknown setup '" + setup + "'");
  }
  return out;
}

}  // namespace intent::eval_cli
