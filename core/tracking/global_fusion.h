#pragma once
// PTracking's global estimation: fuse the Gaussian mixtures that any subset of cameras sent
// recently into tracks with stable global identities. Particles are drawn from every fresh
// component, KClusterize merges the components that describe the same person from different
// views, and a TrackBook keeps the identities. A camera that is late or dead is simply not in
// the mixture: fusion never waits.

#include <map>
#include <random>
#include <span>
#include <vector>

#include "tracking/kclusterize.h"
#include "tracking/local_tracker.h"
#include "tracking/track_book.h"

namespace intent::tracking {

struct GlobalFusionParams {
  std::size_t particles_per_component = 40;  // drawn from each camera's component
  double freshness_s = 0.3;                  // a belief older than this is not fused
  // One person's views must fall in one cluster. Foot points from different cameras disagree
  // by up to about 1.5 m (PETS09-S2L1: 90th percentile 1.45 m in view 3, 0.39 m in view 1), so
  // q is 1.5 m here; people closer than q/2 to each other merge in the fused view. Measured
  // (multi MOTA): q 0.8 m 33.2, 1.2 m 61.0, 1.5 m 64.7, 2.0 m 64.3.
  KClusterizeParams clusters = [] {
    KClusterizeParams c;
    c.q_m = 1.5;
    return c;
  }();
  TrackBookParams tracks{};
  std::uint64_t seed = 1;
};

class GlobalFusion {
 public:
  explicit GlobalFusion(const GlobalFusionParams& params = {});

  // The latest belief of a camera (older ones from it are replaced).
  void receive(int camera, double stamp_s, std::span<const BeliefComponent> belief);
  // Fuses what is fresh at stamp_s (increasing). Returns the confirmed global tracks updated.
  std::vector<TrackEstimate> update(double stamp_s);
  // Cameras whose beliefs went into the last update.
  const std::vector<int>& lastCameras() const { return last_cameras_; }

 private:
  struct Received {
    double stamp_s;
    std::vector<BeliefComponent> belief;
  };
  GlobalFusionParams params_;
  std::mt19937_64 rng_;
  std::map<int, Received> latest_;
  TrackBook book_;
  std::vector<int> last_cameras_;
};

}  // namespace intent::tracking
