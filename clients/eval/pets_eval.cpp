#include "pets_eval.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <span>
#include <stdexcept>
#include <string>

#include "geometry/polygon.h"
#include "intent/data/data_file_error.h"
#include "intent/data/mot_files.h"
#include "metrics/annotated_identities.h"
#include "pets_sources.h"
#include "tracking/kalman_tracker.h"
#include "tracking/multi_camera_tracker.h"

namespace intent::eval_cli {

namespace {

// The ground truth's last frame and its extent plus a margin: where hypotheses are counted.
struct TruthExtent {
  std::int64_t frames = 0;
  double min_x = 1e18, max_x = -1e18, min_y = 1e18, max_y = -1e18;
  bool contains(Vec2 p) const { return p.x >= min_x && p.x <= max_x && p.y >= min_y && p.y <= max_y; }
};

TruthExtent truthExtent(const std::vector<data::MotRow>& truth, double margin_m) {
  TruthExtent e;
  for (const auto& r : truth) {
    e.frames = std::max(e.frames, r.frame);
    e.min_x = std::min(e.min_x, r.x), e.max_x = std::max(e.max_x, r.x);
    e.min_y = std::min(e.min_y, r.y), e.max_y = std::max(e.max_y, r.y);
  }
  e.min_x -= margin_m, e.max_x += margin_m, e.min_y -= margin_m, e.max_y += margin_m;
  return e;
}

void writeHypotheses(const std::string& path, const std::vector<data::MotRow>& hypotheses) {
  std::ofstream out(path);
  if (!out) throw data::DataFileError(path, 0, "cannot write");
  for (const auto& h : hypotheses) out << h.frame << ',' << h.id << ",-1,-1,-1,-1,1," << h.x << ',' << h.y << ",0\n";
}

}  // namespace

// Runs the tracker over PETS09-S2L1 on one setup's detections and lines its output up with the
// ground truth. Only where the detections come from depends on the setup.
PetsRun runPets(const std::filesystem::path& dir, const std::string& setup, const std::string& tracker_name,
                const std::optional<std::string>& out_path, const vision::BackgroundDetectorParams& detector,
                const PTrackingParams& ptracking, const FrameRange& asked) {
  namespace d = data;
  const std::string gt_path = (dir / "motchallenge_3dmot2015/gt/gt.txt").string();
  const auto truth = d::readMot3d(gt_path);
  const double margin = 1.0;
  const TruthExtent extent = truthExtent(truth, margin);
  const std::int64_t frames = extent.frames;
  const FrameRange range{asked.first, asked.last.value_or(frames)};
  if (range.first < 1 || *range.last > frames || range.first > *range.last)
    throw std::invalid_argument("--frames " + std::to_string(range.first) + ":" + std::to_string(*range.last) +
                                " is not within the ground truth's frames 1.." + std::to_string(frames));

  const PetsDetections detections = petsDetections(dir, setup, frames, detector, ptracking.foot);
  const auto& sources = detections.per_camera;
  tracking::KalmanTracker kalman;
  tracking::LocalTracker local(ptracking.local);  // ptracking-local: view 1's filter's own tracks
  // PTracking: the site's chain, one filter per camera and their beliefs fused (with one camera
  // too, as a site with one camera runs), named as the sites name them.
  PetsRun run;
  std::vector<tracking::TrackedCamera> cameras;
  for (std::size_t c = 0; c < detections.cameras.size(); ++c) {
    run.footprints.push_back(detections.cameras[c]->groundFootprint());
    cameras.push_back({detections.ids[c], run.footprints.back()});
  }
  tracking::MultiCameraTracker ptrack({ptracking.local, ptracking.fusion}, std::move(cameras));
  std::size_t frame_index = 0;
  const auto track = [&](double stamp, std::span<const tracking::Detection> dets) {
    if (tracker_name == "kalman") return kalman.update(stamp, dets);
    if (tracker_name == "ptracking-local") return local.update(stamp, dets);
    for (std::size_t c = 0; c < sources.size(); ++c) ptrack.addDetections(c, stamp, sources[c][frame_index].detections);
    std::vector<tracking::TrackEstimate> estimates;
    for (const auto& t : ptrack.update(stamp))
      estimates.push_back(
          {t.id, t.position_m, t.velocity_mps, t.covariance_m2.xx, t.covariance_m2.xy, t.covariance_m2.yy, t.age_s});
    return estimates;
  };
  const std::vector<Vec2>& view1 = run.footprints.front();
  std::vector<d::MotRow> hypotheses, hypotheses_in_view1;
  const auto started = std::chrono::steady_clock::now();
  std::vector<tracking::Detection> all;
  for (std::int64_t f = range.first; f <= *range.last; ++f) {
    all.clear();
    for (const auto& s : sources) {
      const auto& dets = s[static_cast<std::size_t>(f - 1)].detections;
      all.insert(all.end(), dets.begin(), dets.end());
    }
    const double stamp = sources.front()[static_cast<std::size_t>(f - 1)].stamp_s;
    frame_index = static_cast<std::size_t>(f - 1);
    for (const auto& t : track(stamp, all)) {
      if (!extent.contains(t.position_m)) continue;
      hypotheses.push_back(
          {f, static_cast<std::int64_t>(t.id), -1, -1, -1, -1, 1.0, t.position_m.x, t.position_m.y, 0.0, 0});
      if (insidePolygon(view1, t.position_m)) hypotheses_in_view1.push_back(hypotheses.back());
    }
  }
  run.detector_fps = detections.detector_fps;
  run.missing_frames = detections.missing_frames;
  run.tracker_fps = static_cast<double>(*range.last - range.first + 1) /
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  char area[160];
  std::snprintf(area, sizeof area, "x %.2f..%.2f m, y %.2f..%.2f m (ground truth's extent plus %.0f m)", extent.min_x,
                extent.max_x, extent.min_y, extent.max_y, margin);
  run.area = area;
  if (out_path) writeHypotheses(*out_path, hypotheses);
  if (hypotheses.empty()) return run;
  // Only the frames tracked are scored.
  const auto in_range = [&](std::vector<metrics::Frame> all) {
    std::erase_if(all, [&](const metrics::Frame& f) { return f.number < range.first || f.number > *range.last; });
    return all;
  };
  run.frames = in_range(d::alignFrames(truth, gt_path, hypotheses, "tracker output"));
  if (!hypotheses_in_view1.empty())
    run.frames_in_view1 = in_range(d::alignFrames(truth, gt_path, hypotheses_in_view1, "tracker output"));
  // The annotation's identities: a return to view 1 after over 1 s elsewhere is a new person.
  run.frames_annotated_identities = metrics::renumberStays(run.frames, view1);
  return run;
}

}  // namespace intent::eval_cli
