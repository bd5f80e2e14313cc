#pragma once
// `intent-eval tracking --pets DIR --setup S`: a tracker over PETS09-S2L1 on one setup's
// detections (pets_sources.h), its output lined up with the MOTChallenge 3D ground truth.
// Only hypotheses inside the ground truth's rectangle plus 1 m count (the area).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "metrics/clear_mot.h"
#include "ptracking_params.h"
#include "vision/background_detector.h"

namespace intent::eval_cli {

struct PetsRun {
  std::vector<metrics::Frame> frames;
  // The same, without the hypotheses view 1 cannot see: the ground truth was annotated in view 1
  // (every ground-truth point lies in its field of view), so a person that views 3 and 8 track
  // beyond it is unannotated, not false.
  std::vector<metrics::Frame> frames_in_view1;
  // All of `frames`, with a track's stays in view 1 after over 1 s away from it numbered as new
  // identities, as the annotation numbers people who come back into view 1 (annotated_identities.h).
  std::vector<metrics::Frame> frames_annotated_identities;
  std::vector<std::vector<Vec2>> footprints;  // the floor each camera sees (ground polygons), camera order
  std::string area;                           // the area of interest used, for the report
  double tracker_fps = 0.0;                   // frames per second of tracking alone
  double detector_fps = 0.0;                  // frames per second of reading frames and detecting (setup frames)
  std::vector<std::int64_t> missing_frames;   // frames with no image (setup frames)
};

// The frames to track and score, MOTChallenge numbers, both included (--frames A:B): the tracker
// starts at `first` with nothing known, as a live session that starts there does.
struct FrameRange {
  std::int64_t first = 1;
  std::optional<std::int64_t> last;  // nullopt: the ground truth's last frame
};

// tracker: kalman, ptracking or ptracking-local. out_path: where to write the counted
// hypotheses as a MOT 3D file. Throws data::DataFileError for a missing or bad file,
// std::invalid_argument for a range outside the ground truth's frames.
PetsRun runPets(const std::filesystem::path& dir, const std::string& setup, const std::string& tracker,
                const std::optional<std::string>& out_path, const vision::BackgroundDetectorParams& detector,
                const PTrackingParams& ptracking = {}, const FrameRange& range = {});

}  // namespace intent::eval_cli
