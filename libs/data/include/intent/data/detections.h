#pragma once
// Detection sources read from files, turned into foot points on the ground plane through a
// camera's calibration: the bottom centre of each box. (The keypoint files' keypoint sits mid
// body, not at the feet, so the box is used there too.) Boxes that are not a standing person's
// height at their foot point are dropped (vision/person_size.h).

#include <optional>
#include <string>
#include <vector>

#include "tracking/detection.h"
#include "vision/camera.h"
#include "vision/foot_uncertainty.h"
#include "vision/person_size.h"

namespace intent::data {

struct DetectionSourceParams {
  int camera = 0;                        // index reported in each Detection
  double min_score = 0.0;                // detections scoring at or below this are dropped
  double seconds_per_frame = 1.0 / 7.0;  // PETS09-S2L1: 7 fps
  std::int64_t frames = 0;               // frames 1..frames are returned, empty or not (0: as in the file)
  vision::FootUncertaintyParams foot{};  // each foot point's covariance
  // Boxes not a standing person's height at their foot point are dropped (a cone, a bag, legs
  // hidden); nullopt keeps every box. The same gate as the frames detector's.
  std::optional<vision::PersonSizeGate> person_size = vision::PersonSizeGate{};
};

// A person seen in `camera` as image box `box`: the box's foot (bottom centre) on the ground with
// its foot-point covariance. nullopt when the foot ray misses the ground (no person stands
// there) or, with a person_size gate, when the box is not a standing person's height there (a
// cone, a bag, a box cut by the image border). Every box source goes through this.
std::optional<tracking::Detection> groundDetection(const vision::Camera& camera, const tracking::BoxPx& box,
                                                   const vision::FootUncertaintyParams& foot,
                                                   const std::optional<vision::PersonSizeGate>& person_size);

// MOTChallenge detections "frame,-1,left,top,width,height,score,x,y,z" (frames from 1).
std::vector<tracking::DetectionFrame> readMotDetections(const std::string& path, const vision::Camera& camera,
                                                        const DetectionSourceParams& params);

// mot3d keypoint-RCNN JSON (bboxes [x1,y1,x2,y2] per 0-based PETS frame, scores 0..1).
std::vector<tracking::DetectionFrame> readKeypointDetections(const std::string& path, const vision::Camera& camera,
                                                             const DetectionSourceParams& params);

}  // namespace intent::data
