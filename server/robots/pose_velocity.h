#pragma once
// A robot's velocity measured from its poses. A DDS robot's rt/<robot>/amcl_pose carries a
// position and a stamp but no velocity, and the command last sent to it is not what it does
// (its base limits acceleration, a watchdog may have stopped it, another server may drive it):
// what it does is what its successive poses say.
//
// A finite difference between the newest pose and the newest earlier one that is at least
// min_span_s older, provided that one is at most max_span_s older. Poses are placed on the
// clock their stamps are on (a pose's own stamp, or its arrival in site time when it carries
// none); only differences of stamps are used, so that clock's offset does not matter.

#include <deque>
#include <optional>

#include "geometry/vec2.h"

namespace intent::server {

struct PoseVelocityParams {
  // s: poses closer together than this are not differenced (a burst of samples, or one pose
  // sent twice): position noise over a tiny interval would read as a large velocity. Below the
  // demo's 30 Hz tick (33 ms), so that a simulated robot's velocity is over one tick.
  double min_span_s = 0.02;
  // s: two poses farther apart than this say nothing about the velocity now: unknown (zero).
  double max_span_s = 0.5;
};

class PoseVelocity {
 public:
  explicit PoseVelocity(PoseVelocityParams params = {});  // throws std::invalid_argument on bad spans

  // A pose at stamp_s (s, on the pose's clock). One at the newest stamp replaces the newest;
  // an older one is refused (false): a pose that arrives late must not move the robot back.
  bool add(double stamp_s, Vec2 position_m);
  // m/s; zero until two poses span at least min_span_s (and at most max_span_s).
  Vec2 velocity() const;
  std::optional<Vec2> position() const;
  std::optional<double> stamp() const;  // s, of the newest pose

 private:
  struct Pose {
    double stamp_s;
    Vec2 position_m;
  };
  PoseVelocityParams params_;
  std::deque<Pose> poses_;  // newest last; only those within max_span_s of the newest
};

}  // namespace intent::server
