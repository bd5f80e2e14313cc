#pragma once
// The values that travel between a site's trackers: each camera's Belief (its Gaussian mixture,
// a few numbers per person, which is why the network load is low) and fusion's Tracks. Plain
// values; a transport serialises them as they are. Each carries a version so a receiver can
// refuse a message laid out differently from what it understands instead of misreading it.

#include <cstdint>
#include <vector>

#include "geometry/covariance2.h"
#include "geometry/vec2.h"
#include "tracking/appearance.h"
#include "tracking/kclusterize.h"

namespace intent::tracking {

inline constexpr std::uint32_t kBeliefVersion = 1;
inline constexpr std::uint32_t kTrackVersion = 1;

// One person as a camera believes them to be. The covariance is where the camera thinks the
// person may be (its particle cloud plus its own foot-point error there, long along its viewing
// ray), so that fusion can weigh views against each other.
struct BeliefComponent {
  GaussianComponent gaussian;  // weight, mean (m), covariance (m^2)
  Vec2 velocity_mps;
  Appearance appearance{};  // colour histogram of the supporting detection; empty without images
};

struct Belief {
  std::uint32_t version = kBeliefVersion;
  int camera = 0;
  double stamp_s = 0.0;  // the camera's data stamp, not a wall clock
  std::vector<BeliefComponent> components;
};

struct Track {
  std::uint32_t version = kTrackVersion;
  std::uint64_t id = 0;  // stable global identity
  Vec2 position_m;
  Vec2 velocity_mps;
  Covariance2 covariance_m2;  // position
  double age_s = 0.0;         // since birth
  std::vector<int> cameras;   // the cameras whose latest beliefs have it (none: missed, predicted)
  double existence = 1.0;     // probability that the person is still there
};

}  // namespace intent::tracking
