#include "wildtrack_eval.h"

#include "clear_mot_report.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "intent/data/data_file_error.h"
#include "intent/data/wildtrack.h"
#include "tracking/kalman_tracker.h"
#include "tracking/multi_camera_tracker.h"

namespace intent::eval_cli {

namespace {

using DetectionsPerView = std::vector<std::vector<tracking::DetectionFrame>>;

// A uniform draw in [0, 1) from the top 53 bits: unlike std::bernoulli_distribution, whose
// algorithm the standard leaves to the library, this gives the same drops everywhere.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Drops each detection with probability p, in a fixed order (step, view, box). Returns how many.
std::size_t dropDetections(DetectionsPerView& views, double p, std::uint64_t seed) {
  if (!(p > 0.0)) return 0;
  std::mt19937_64 rng(seed);
  std::size_t dropped = 0;
  const std::size_t steps = views.empty() ? 0 : views.front().size();
  for (std::size_t s = 0; s < steps; ++s)
    for (auto& view : views) {
      auto& dets = view[s].detections;
      const auto before = dets.size();
      std::erase_if(dets, [&](const tracking::Detection&) { return uniform01(rng) < p; });
      dropped += before - dets.size();
    }
  return dropped;
}

struct Area {
  double min_x, max_x, min_y, max_y;
  bool contains(Vec2 p) const { return p.x >= min_x && p.x <= max_x && p.y >= min_y && p.y <= max_y; }
};

// One tracker's hypotheses at a step, already on the ground.
using StepTracker = std::function<std::vector<tracking::TrackEstimate>(std::size_t step, double stamp_s)>;

// Runs a tracker over every step, lining its hypotheses (inside the area) up with the truth.
std::vector<metrics::Frame> track(const std::vector<data::WildtrackStep>& steps, const Area& area,
                                  const StepTracker& tracker, double& fps) {
  std::vector<metrics::Frame> frames(steps.size());
  const auto started = std::chrono::steady_clock::now();
  for (std::size_t s = 0; s < steps.size(); ++s)
    for (const auto& t : tracker(s, steps[s].stamp_s))
      if (area.contains(t.position_m)) frames[s].hypotheses.push_back({static_cast<std::int64_t>(t.id), t.position_m});
  fps = static_cast<double>(steps.size()) /
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  for (std::size_t s = 0; s < steps.size(); ++s) {
    frames[s].number = steps[s].index + 1;
    for (const auto& person : steps[s].people) frames[s].truth.push_back({person.id, person.ground_m});
  }
  return frames;
}

}  // namespace

WildtrackRun runWildtrack(const std::string& dir, const WildtrackEvalParams& params) {
  data::WildtrackParams site;
  site.foot = params.ptracking.foot;
  const auto cameras = data::readWildtrackCameras(dir, site);
  const auto steps = data::readWildtrackAnnotations(dir, site);
  DetectionsPerView views = data::wildtrackDetections(steps, cameras, site);
  WildtrackRun run;
  run.steps = steps.size();
  run.boxes_dropped = dropDetections(views, params.drop_probability, params.seed);
  for (const auto& view : views)
    for (const auto& frame : view) run.boxes_kept += frame.detections.size();

  const double m = params.area_margin_m;
  const Area area{-3.0 - m, 9.0 + m, -9.0 - m, 27.0 + m};
  metrics::ClearMotParams mot;
  mot.threshold_m = params.threshold_m;

  // The design, as a site runs it: a particle filter per view, the views' beliefs fused.
  std::vector<tracking::TrackedCamera> tracked;
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    std::string id = "C";  // appended, not concatenated: g++ 12 misreports -Wrestrict on the latter
    id += std::to_string(c + 1);
    tracked.push_back({std::move(id), cameras[c]->groundFootprint()});
  }
  tracking::MultiCameraTracker ptrack({params.ptracking.local, params.ptracking.fusion}, std::move(tracked));
  const auto fused = [&](std::size_t s, double stamp) {
    for (std::size_t c = 0; c < views.size(); ++c) ptrack.addDetections(c, stamp, views[c][s].detections);
    std::vector<tracking::TrackEstimate> out;
    for (const auto& t : ptrack.update(stamp))
      out.push_back(
          {t.id, t.position_m, t.velocity_mps, t.covariance_m2.xx, t.covariance_m2.xy, t.covariance_m2.yy, t.age_s});
    return out;
  };
  run.fusion_frames = track(steps, area, fused, run.fusion_fps);
  run.fusion = metrics::evaluateClearMot(run.fusion_frames, mot);

  // The baseline: every view's foot points in one Kalman tracker.
  tracking::KalmanTracker kalman;
  std::vector<tracking::Detection> all;
  const auto naive = [&](std::size_t s, double stamp) {
    all.clear();
    for (const auto& view : views) all.insert(all.end(), view[s].detections.begin(), view[s].detections.end());
    return kalman.update(stamp, all);
  };
  run.naive = metrics::evaluateClearMot(track(steps, area, naive, run.naive_fps), mot);
  return run;
}

int reportWildtrack(const std::string& dir, const WildtrackEvalParams& params, bool as_json,
                    const std::optional<std::string>& out_path) {
  WildtrackRun run;
  try {
    run = runWildtrack(dir, params);
    if (out_path) {
      std::ofstream out(*out_path);
      for (const auto& frame : run.fusion_frames)
        for (const auto& h : frame.hypotheses)
          out << frame.number << ',' << h.id << ",-1,-1,-1,-1,1," << h.position.x << ',' << h.position.y << ",0\n";
      out.flush();
      if (!out) throw data::DataFileError(*out_path, 0, "cannot write");
    }
  } catch (const data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  }
  if (as_json) {
    nlohmann::json out = clearMotJson(run.fusion, params.threshold_m);
    out["dataset"] = "wildtrack";
    out["tracker"] = "ptracking";
    out["tracker_fps"] = run.fusion_fps;
    out["drop"] = params.drop_probability;
    out["seed"] = params.seed;
    out["boxes_kept"] = run.boxes_kept;
    out["boxes_dropped"] = run.boxes_dropped;
    out["naive"] = clearMotJson(run.naive, params.threshold_m);
    out["naive"]["tracker"] = "kalman";
    out["naive"]["tracker_fps"] = run.naive_fps;
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::printf("WILDTRACK, 7 views, %zu steps at 2 Hz, %zu boxes (%zu dropped, p %.2f, seed %llu), gate %.2f m\n",
              run.steps, run.boxes_kept, run.boxes_dropped, params.drop_probability,
              static_cast<unsigned long long>(params.seed), params.threshold_m);
  const auto row = [](const char* name, const metrics::ClearMotResult& r, double fps) {
    std::printf("  %-30s MOTA %6.1f %%  MOTP %5.1f %%  IDF1 %5.1f %%  FP %5zu  FN %5zu  IDSW %4zu  %8.0f steps/s\n",
                name, 100.0 * r.mota, r.motp, 100.0 * r.idf1, r.false_positives, r.false_negatives, r.id_switches, fps);
  };
  row("fusion (filter per view)", run.fusion, run.fusion_fps);
  row("naive (one Kalman, all views)", run.naive, run.naive_fps);
  return 0;
}

}  // namespace intent::eval_cli
