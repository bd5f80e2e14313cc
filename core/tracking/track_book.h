#pragma once
// The identities a tracker keeps: tracks predicted at constant velocity, matched to this
// step's observations (Hungarian on distance, gated, confirmed tracks first so that a
// candidate born a frame ago cannot take a briefly missed person's identity), delayed birth,
// deletion after a time unseen. Used by the per-camera PTracking filter and by global fusion.

#include <cstdint>
#include <span>
#include <vector>

#include "geometry/vec2.h"
#include "tracking/track_estimate.h"

namespace intent::tracking {

struct TrackBookParams {
  double gate_m = 1.0;       // an observation farther than this from a track's prediction is not it
  int hits_to_confirm = 2;   // delayed birth
  double max_coast_s = 1.0;  // deleted after this long unobserved
};

struct TrackObservation {
  Vec2 position_m;
  Vec2 velocity_mps;
  double covariance_xx, covariance_xy, covariance_yy;
};

struct BookTrack {
  std::uint64_t id;
  Vec2 position, velocity;
  int hits;
  double born_s, last_seen_s;
};

class TrackBook {
 public:
  explicit TrackBook(const TrackBookParams& params = {});
  // Stamps must increase. Returns the confirmed tracks an observation updated at this stamp.
  std::vector<TrackEstimate> update(double stamp_s, std::span<const TrackObservation> observations);
  std::span<const BookTrack> tracks() const { return tracks_; }

 private:
  TrackBookParams params_;
  std::vector<BookTrack> tracks_;
  std::uint64_t next_id_ = 1;
  double last_stamp_ = 0.0;
  bool started_ = false;
};

}  // namespace intent::tracking
