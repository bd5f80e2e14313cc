#pragma once
// Where intent-eval's PETS09-S2L1 runs get their detections: one source per setup, each giving
// every camera's detections for frames 1..frames. The tracker and the scoring after it are the
// same whatever the source.
//   mono    view 1, MOTChallenge public ACF detections (score > 50)
//   multi   views 1, 3, 8, mot3d keypoint-RCNN detections (score > 0.5)
//   frames  view 1, MOG2 background subtraction on the raw frames img1/ (no detector file)

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tracking/detection.h"
#include "vision/background_detector.h"
#include "vision/foot_uncertainty.h"
#include "vision/tsai_camera.h"

namespace intent::eval_cli {

struct PetsDetections {
  std::vector<std::unique_ptr<vision::TsaiCamera>> cameras;
  std::vector<std::string> ids;  // the sites' names for them ("view-001", ...): they seed the filters
  std::vector<std::vector<tracking::DetectionFrame>> per_camera;  // [camera][frame - 1]
  // Set by the frames setup only.
  double detector_fps = 0.0;                 // frames per second of reading + detecting
  std::vector<std::int64_t> missing_frames;  // frames with no image (gaps, no detections)
};

// Throws data::DataFileError for a missing or bad file; std::invalid_argument for an unknown
// setup.
PetsDetections petsDetections(const std::filesystem::path& dir, const std::string& setup, std::int64_t frames,
                              const vision::BackgroundDetectorParams& detector = {},
                              const vision::FootUncertaintyParams& foot = {});

}  // namespace intent::eval_cli
