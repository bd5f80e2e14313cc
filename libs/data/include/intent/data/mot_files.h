#pragma once
// MOTChallenge 3D files: "frame,id,bb_left,bb_top,bb_width,bb_height,conf,x,y,z", one object
// per line, frames from 1, boxes in pixels, x y z in metres on the ground plane.

#include <cstdint>
#include <string>
#include <vector>

#include "metrics/clear_mot.h"

namespace intent::data {

struct MotRow {
  std::int64_t frame;
  std::int64_t id;                                  // -1 in detection files
  double box_left, box_top, box_width, box_height;  // px
  double confidence;
  double x, y, z;    // m
  std::size_t line;  // 1-based, for messages
};

// The largest frame number a file may hold: the readers lay out every frame from the first to
// the last (readMotDetections, alignFrames), and one frame number of 2.9e10 asked for a
// terabyte (fuzz_mot_detections). MOTChallenge sequences have a few thousand frames; 10^6 is
// 9 hours at 30 fps.
inline constexpr std::int64_t kMaxMotFrame = 1'000'000;

// Throws DataFileError naming file and line for a malformed line, a non-finite value, a frame
// below 1 or above kMaxMotFrame, or a non-integer frame or id.
std::vector<MotRow> readMot3d(const std::string& path);

// Frames first_frame..last_frame (every one, empty or not) with the ground truth and the
// hypotheses on the ground plane. A hypothesis outside the truth's frame range is an error
// naming its file and line.
std::vector<metrics::Frame> alignFrames(const std::vector<MotRow>& truth, const std::string& truth_path,
                                        const std::vector<MotRow>& hypotheses, const std::string& hyp_path);

}  // namespace intent::data
