#pragma once
// WILDTRACK (Chavdarova et al., CVPR 2018): seven overlapping calibrated cameras and ground-plane
// annotations of everyone on a 12 m x 36 m grid. The folder holds
//   calibrations/extrinsic/extr_<view>.xml        rvec (Rodrigues), tvec; world to camera, cm
//   calibrations/intrinsic_zero/intr_<view>.xml   camera_matrix, distortion_coefficients (zero):
//                                                 the undistorted images the boxes were drawn on
//   annotations_positions/NNNNNNNN.json           every 5th video frame (10 fps -> 2 Hz)
// Errors name the file and, for JSON, the path of what is wrong.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tracking/detection.h"
#include "vision/foot_uncertainty.h"
#include "vision/person_size.h"
#include "vision/pinhole_camera.h"

namespace intent::data {

// viewNum 0..6 in the annotations.
inline constexpr std::array<const char*, 7> kWildtrackViews = {"CVLab1", "CVLab2", "CVLab3", "CVLab4",
                                                               "IDIAP1", "IDIAP2", "IDIAP3"};

struct WildtrackParams {
  int image_width = 1920, image_height = 1080;  // px; the files do not say
  double seconds_per_step = 0.5;                // one annotation file per 5 frames of 10 fps video
  int frames_per_step = 5;                      // file name (video frame) / this = step index
  vision::FootUncertaintyParams foot{};         // each foot point's covariance
  // Boxes not a standing person's height at their foot point are dropped, as for every
  // detection source (vision/person_size.h); nullopt keeps them all.
  std::optional<vision::PersonSizeGate> person_size = vision::PersonSizeGate{};
};

// One person's box in one view (only visible ones are kept).
struct WildtrackBox {
  int view = 0;  // 0..6, index into kWildtrackViews
  tracking::BoxPx box;
};

struct WildtrackPerson {
  std::int64_t id = 0;  // personID
  Vec2 ground_m;        // from positionID on the 480-column, 2.5 cm grid
  std::vector<WildtrackBox> boxes;
};

struct WildtrackStep {
  std::int64_t index = 0;  // video frame / frames_per_step, from 0
  double stamp_s = 0.0;    // index x seconds_per_step
  std::vector<WildtrackPerson> people;
};

// The grid's ground position of a positionID, metres: X = -3 + 0.025 (id mod 480),
// Y = -9 + 0.025 (id div 480).
Vec2 wildtrackPosition(std::int64_t position_id);

// One camera from its two XML files (world unit: centimetres).
vision::PinholeCalibration readWildtrackCalibration(const std::string& extrinsic_path,
                                                    const std::string& intrinsic_path,
                                                    const WildtrackParams& params = {});
// The seven cameras in viewNum order, named as kWildtrackViews.
std::vector<std::unique_ptr<vision::PinholeCamera>> readWildtrackCameras(const std::string& dir,
                                                                         const WildtrackParams& params = {});

// One annotation file; its step index comes from the file name.
WildtrackStep readWildtrackAnnotation(const std::string& path, const WildtrackParams& params = {});
// Every annotations_positions/*.json, in step order.
std::vector<WildtrackStep> readWildtrackAnnotations(const std::string& dir, const WildtrackParams& params = {});

// Per view (outer index = viewNum), one DetectionFrame per step: each visible box's bottom
// centre through that view's camera onto the ground, with its foot-point covariance. Boxes whose
// foot ray misses the ground are left out. DetectionFrame::frame is the step index.
std::vector<std::vector<tracking::DetectionFrame>> wildtrackDetections(
    const std::vector<WildtrackStep>& steps, const std::vector<std::unique_ptr<vision::PinholeCamera>>& cameras,
    const WildtrackParams& params = {});

}  // namespace intent::data
