#pragma once
// PTracking's local estimation for one camera (Previtali & Iocchi; Bordallo et al. 2015,
// Algorithm 2), on the ground plane:
//   predict   particles shared by all targets move with constant velocity plus noise;
//   propose   a share of the particles is redrawn around this step's detections (how new people
//             and manoeuvres enter the cloud);
//   weigh     each particle by the sum of Gaussian likelihoods of the detections, plus clutter;
//   resample  systematic (SIR);
//   cluster   KClusterize -> a Gaussian mixture, each component's velocity from its particles,
//             pieces of one detection's cloud merged into one component;
//   associate components to tracks by distance to the tracks' predictions (Hungarian, gated);
//             delayed birth, coasting, deletion.
// The mixture is what a camera shares with the others (its Belief); the tracks are its local view.

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "tracking/detection.h"
#include "tracking/kclusterize.h"
#include "tracking/messages.h"
#include "tracking/track_book.h"

namespace intent::tracking {

struct LocalTrackerParams {
  std::size_t particles = 500;       // shared by all targets
  double velocity_noise_mps2 = 1.0;  // std of the velocity random walk, per second
  double position_noise_mps = 0.2;   // std of the position jitter, per second
  double observation_std_m = 0.2;    // foot-point noise
  double proposal_fraction = 0.25;   // share of particles redrawn around detections each step
  double clutter_weight = 1e-3;      // likelihood of a particle no detection explains
  // The cloud around a person is about observation_std wide; KClusterize fragments clouds wider
  // than about q/4, so q is set to 4 x 0.2 m here rather than DESIGN's 0.45 m. Measured on
  // PETS09-S2L1 mono with 0.2 m noise: q 0.45 m gives MOTA -3.7, 0.6 m 73.1, 0.8 m 77.0.
  KClusterizeParams clusters = [] {
    KClusterizeParams c;
    c.q_m = 0.8;
    return c;
  }();
  // Clusters start at this step's detections (the detector has told people apart, even two
  // closer than q); KClusterize clusters only the particles no detection is near.
  bool seed_with_detections = false;
  // Components nearest to the same detection (within the track gate) are pieces of one
  // person's cloud and are merged into one (tracking/one_per_detection.h).
  bool one_component_per_detection = true;
  // A component carrying less than this share of one detection's mass (1 / detections) is
  // the tail of some cloud, not a person.
  double min_component_share = 0.2;
  TrackBookParams tracks{};  // association gate 1 m, birth after 2, deletion after 1 s
  std::uint64_t seed = 1;    // the only source of randomness
};

struct Particle {
  Vec2 position;  // m
  Vec2 velocity;  // m/s
  double weight;
};

class LocalTracker {
 public:
  explicit LocalTracker(const LocalTrackerParams& params = {});

  // One camera frame's detections at a stamp (increasing). Returns the confirmed tracks a
  // component updated at this stamp (same shape as the Kalman baseline's output).
  std::vector<TrackEstimate> update(double stamp_s, std::span<const Detection> detections);

  // The mixture of the last update: what this camera would send.
  std::span<const BeliefComponent> belief() const { return belief_; }
  std::span<const Particle> particles() const { return particles_; }

 private:
  void predict(double dt);
  void propose(std::span<const Detection> detections, double fraction);
  void weigh(std::span<const Detection> detections);
  void resample();
  void clusterize(std::span<const Detection> detections);

  LocalTrackerParams params_;
  std::mt19937_64 rng_;
  std::vector<Particle> particles_;
  std::vector<Particle> scratch_;
  std::vector<BeliefComponent> belief_;
  TrackBook book_;
  double last_stamp_ = 0.0;
  bool started_ = false;
};

}  // namespace intent::tracking
