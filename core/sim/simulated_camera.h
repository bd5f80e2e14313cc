#pragma once
// An overhead camera simulated on the ground plane: it sees the people inside its field of view
// and reports their foot points with noise, misses some, reports some clutter, and cannot see a
// person hidden behind someone nearer to it. Deterministic for a given seed.
//
// Occlusion: the camera hangs at height_m above its foot point; a person A standing between the
// foot point and person B (laterally within occlusion_width_m of the line from the foot to B)
// hides B when A's head, projected from the camera onto the ground, reaches B.

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "geometry/vec2.h"
#include "inference/goal_set.h"
#include "tracking/detection.h"

namespace intent::sim {

struct SimulatedCameraParams {
  int camera = 0;  // written into every Detection
  Vec2 foot_m;     // the point on the ground below the camera
  double height_m = 3.0;
  inference::Region field_of_view;          // the ground the image covers, m
  double noise_std_m = 0.08;                // foot-point noise per axis
  double calibration_std_m = 0.1;           // the error the camera reports on top (its calibration)
  double miss_probability = 0.05;           // per visible person and frame
  double false_positives_per_frame = 0.05;  // mean of a Poisson count, uniform over the view
  double person_height_m = 1.7;
  double occlusion_width_m = 0.3;
  std::uint64_t seed = 1;
};

class SimulatedCamera {
 public:
  explicit SimulatedCamera(const SimulatedCameraParams& params);  // throws std::invalid_argument

  // One frame of the people at these positions (true ground points, m).
  std::vector<tracking::Detection> observe(std::span<const Vec2> people);
  const SimulatedCameraParams& params() const { return params_; }
  bool sees(Vec2 p) const;
  // True when some other person hides people[i] from this camera.
  bool occluded(std::span<const Vec2> people, std::size_t i) const;

 private:
  SimulatedCameraParams params_;
  std::mt19937_64 rng_;
};

}  // namespace intent::sim
