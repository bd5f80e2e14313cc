#pragma once
// `intent-eval tracking --mcap FILE.mcap --gt GT.txt`: CLEAR MOT of the fused tracks an intentd
// recording published (channel /intent/snapshot) against a MOTChallenge 3D ground truth, e.g. a
// PETS09-S2L1 session recorded live or reprocessed (`intentd --replay F --reprocess --record G`).
// Only frames that have a snapshot are scored: intentd infers (and so publishes tracks) at its
// inference rate, not at every camera frame, and a short recording covers only part of the truth.

#include <cstdint>
#include <string>

#include "metrics/clear_mot.h"

namespace intent::eval_cli {

struct RecordingEvalParams {
  // Camera frames per second of the recorded site: a snapshot whose newest camera data is
  // stamped t (s, the cameras' last_stamp; site time when it has none) is frame round(t * fps) + 1
  // (MOTChallenge frames count from 1; PETS frame k is stamped k / fps by replay cameras and camera nodes).
  double frames_per_second = 7.0;
  double threshold_m = 1.0;  // CLEAR MOT gate, ground plane
  // Hypotheses count only inside the ground truth's bounding rectangle plus this margin (m), as
  // `--pets` does: nobody outside it is annotated, so a track there is no evidence of an error.
  double area_margin_m = 1.0;
};

struct RecordingEvalRun {
  metrics::ClearMotResult result;
  std::size_t snapshots = 0;         // on /intent/snapshot
  std::size_t duplicate_frames = 0;  // snapshots mapping to a frame a later one also maps to (last one kept)
  std::size_t by_camera_stamps = 0;  // snapshots framed by their cameras' last stamps
  std::size_t by_site_time = 0;      // ... by site time (no camera stamp in them)
  std::int64_t first_frame = 0, last_frame = 0;  // recorded span, MOT frame numbers
  std::int64_t truth_first = 0, truth_last = 0;  // the ground truth's own span
  std::string area;                              // the counted area, for the report
};

// Throws intent::data::DataFileError naming the file for anything wrong with either file: not
// an MCAP file, no /intent/snapshot channel, a snapshot that is not the expected JSON, a
// snapshot outside the ground truth's frames.
RecordingEvalRun runRecordingEval(const std::string& mcap_path, const std::string& gt_path,
                                  const RecordingEvalParams& params);

// Runs and prints (a table, or one JSON object); the exit status: 0, or 1 for a bad file.
int reportRecordingEval(const std::string& mcap_path, const std::string& gt_path, const RecordingEvalParams& params,
                        bool as_json);

}  // namespace intent::eval_cli
