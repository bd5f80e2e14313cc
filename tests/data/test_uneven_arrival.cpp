// The site's tracking chain (tracking::MultiCameraTracker) on PETS09-S2L1 views 1, 3 and 8 when
// the cameras' beliefs do not arrive together: each camera runs its own filter on its frames
// (as a camera node does) and its belief reaches fusion up to one frame late, at random, and
// view 8's always 200 ms later still. Fusion runs at each arrival, as intentd's arrival ticks do.
// Scored against the ground truth at every frame with what had been fused before the next frame
// was due, it must be as good as the run where every camera's frame is fused in one step.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "../test_data_dir.h"
#include "intent/data/calibration.h"
#include "intent/data/detections.h"
#include "intent/data/mot_files.h"
#include "metrics/clear_mot.h"
#include "tracking/multi_camera_tracker.h"

namespace intent::tracking {
namespace {

constexpr double kFrame_s = 1.0 / 7.0;  // PETS09-S2L1

struct Pets {
  std::vector<TrackedCamera> cameras;
  std::vector<std::vector<DetectionFrame>> frames;  // [camera][frame - 1]
  std::vector<data::MotRow> truth;
  std::string truth_path;
  double min_x = 1e18, max_x = -1e18, min_y = 1e18, max_y = -1e18;  // the truth's extent + 1 m
};

Pets readPets(const std::string& dir) {
  Pets p;
  p.truth_path = dir + "/motchallenge_3dmot2015/gt/gt.txt";
  p.truth = data::readMot3d(p.truth_path);
  std::int64_t last = 0;
  for (const auto& r : p.truth) {
    last = std::max(last, r.frame);
    p.min_x = std::min(p.min_x, r.x - 1.0), p.max_x = std::max(p.max_x, r.x + 1.0);
    p.min_y = std::min(p.min_y, r.y - 1.0), p.max_y = std::max(p.max_y, r.y + 1.0);
  }
  data::DetectionSourceParams source;  // as intent-eval's multi setup and the sites read them
  source.min_score = 0.5;
  source.frames = last;
  for (const char* view : {"001", "003", "008"}) {
    const auto camera = data::readTsaiCamera(dir + "/calibration_tsai/View_" + view + ".xml");
    p.frames.push_back(data::readKeypointDetections(
        dir + "/detections_mot3d_keypointrcnn/keypointsrcnn_resnet50_fpn_View_" + view + "_finetuned_2.json", *camera,
        source));
    p.cameras.push_back({std::string("view-") + view, camera->groundFootprint()});
    ++source.camera;
  }
  return p;
}

// The tracks as they were at `at`, from an output of fusion at `fused_at` (constant velocity back).
void addHypotheses(const Pets& p, std::int64_t frame, const std::vector<Track>& tracks, double fused_at, double at,
                   std::vector<data::MotRow>& out) {
  for (const Track& t : tracks) {
    const Vec2 pos = t.position_m - t.velocity_mps * (fused_at - at);
    if (pos.x < p.min_x || pos.x > p.max_x || pos.y < p.min_y || pos.y > p.max_y) continue;
    out.push_back({frame, static_cast<std::int64_t>(t.id), -1, -1, -1, -1, 1.0, pos.x, pos.y, 0.0, 0});
  }
}

metrics::ClearMotResult score(const Pets& p, const std::vector<data::MotRow>& hypotheses) {
  return metrics::evaluateClearMot(data::alignFrames(p.truth, p.truth_path, hypotheses, "tracker output"));
}

metrics::ClearMotResult synchronous(const Pets& p) {
  MultiCameraTracker tracker({}, p.cameras);
  std::vector<data::MotRow> hypotheses;
  for (std::size_t f = 0; f < p.frames.front().size(); ++f) {
    const double stamp = static_cast<double>(f) * kFrame_s;
    for (std::size_t c = 0; c < p.cameras.size(); ++c) tracker.addDetections(c, stamp, p.frames[c][f].detections);
    addHypotheses(p, static_cast<std::int64_t>(f) + 1, tracker.update(stamp), stamp, stamp, hypotheses);
  }
  return score(p, hypotheses);
}

struct Arrival {
  double at_s;
  std::size_t camera, frame;
};

// Every camera's frame f is taken at f / 7 s and reaches fusion jitter (uniform, [0, one frame))
// plus delay_s[camera] later.
metrics::ClearMotResult uneven(const Pets& p, std::span<const double> delay_s, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Arrival> arrivals;
  for (std::size_t f = 0; f < p.frames.front().size(); ++f)
    for (std::size_t c = 0; c < p.cameras.size(); ++c) {
      const double jitter = static_cast<double>(rng() >> 11) * 0x1.0p-53 * kFrame_s;
      arrivals.push_back({static_cast<double>(f) * kFrame_s + jitter + delay_s[c], c, f});
    }
  std::stable_sort(arrivals.begin(), arrivals.end(),
                   [](const Arrival& a, const Arrival& b) { return a.at_s < b.at_s; });
  MultiCameraTracker tracker({}, p.cameras);
  std::vector<data::MotRow> hypotheses;
  std::vector<Track> latest;
  double latest_at = 0.0;
  std::size_t next = 0;
  for (std::size_t f = 0; f < p.frames.front().size(); ++f) {
    // Frame f is reported as it stood just before frame f + 1 was due.
    const double taken = static_cast<double>(f) * kFrame_s, report = taken + kFrame_s * 0.999;
    for (; next < arrivals.size() && arrivals[next].at_s <= report; ++next) {
      const Arrival& a = arrivals[next];
      tracker.addDetections(a.camera, static_cast<double>(a.frame) * kFrame_s, p.frames[a.camera][a.frame].detections);
      // Two arrivals at one instant are one step of fusion.
      if (next + 1 < arrivals.size() && arrivals[next + 1].at_s == a.at_s) continue;
      latest = tracker.update(a.at_s);
      latest_at = a.at_s;
    }
    addHypotheses(p, static_cast<std::int64_t>(f) + 1, latest, latest_at, taken, hypotheses);
  }
  return score(p, hypotheses);
}

std::string petsDir() { return test::dataDir() + "/pets09_s2l1"; }

TEST(UnevenArrival, JitterAndALateCameraTrackAsWellAsCamerasInStep) {
  if (!std::filesystem::exists(petsDir() + "/motchallenge_3dmot2015/gt/gt.txt"))
    GTEST_SKIP() << "PETS 2009 data not found at " << petsDir() << " (set INTENT_DATA_DIR)";
  const Pets p = readPets(petsDir());
  const metrics::ClearMotResult in_step = synchronous(p);
  const double delays[] = {0.0, 0.0, 0.2};  // view 8 200 ms behind the others
  for (const std::uint64_t seed : {1u, 2u}) {
    const metrics::ClearMotResult late = uneven(p, delays, seed);
    std::printf(
        "in step: MOTA %.1f %% IDF1 %.1f %%; jitter + view 8 200 ms late (seed %llu): MOTA %.1f %% IDF1 %.1f %%\n",
        100.0 * in_step.mota, 100.0 * in_step.idf1, static_cast<unsigned long long>(seed), 100.0 * late.mota,
        100.0 * late.idf1);
    EXPECT_GT(in_step.mota, 0.8);
    EXPECT_NEAR(late.mota, in_step.mota, 0.01) << "seed " << seed;
  }
}

}  // namespace
}  // namespace intent::tracking
