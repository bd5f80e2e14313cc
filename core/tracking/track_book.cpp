#include "tracking/track_book.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "metrics/hungarian.h"

namespace intent::tracking {

TrackBook::TrackBook(const TrackBookParams& params) : params_(params) {
  if (!(params_.gate_m > 0) || params_.hits_to_confirm < 1 || !(params_.max_coast_s >= 0))
    throw std::invalid_argument("TrackBookParams: gate must be > 0, hits_to_confirm >= 1, max_coast_s >= 0");
}

std::vector<TrackEstimate> TrackBook::update(double stamp_s, std::span<const TrackObservation> observations) {
  if (!std::isfinite(stamp_s) || (started_ && !(stamp_s > last_stamp_)))
    throw std::invalid_argument("TrackBook::update: stamp " + std::to_string(stamp_s) + " does not advance");
  const double dt = started_ ? stamp_s - last_stamp_ : 0.0;
  last_stamp_ = stamp_s;
  started_ = true;
  for (BookTrack& t : tracks_) t.position += t.velocity * dt;

  const std::size_t n = observations.size();
  std::vector<int> track_of(n, -1);
  for (const bool confirmed : {true, false}) {
    std::vector<std::size_t> rows, cols;
    for (std::size_t i = 0; i < tracks_.size(); ++i)
      if ((tracks_[i].hits >= params_.hits_to_confirm) == confirmed) rows.push_back(i);
    for (std::size_t c = 0; c < n; ++c)
      if (track_of[c] < 0) cols.push_back(c);
    std::vector<double> distance(rows.size() * cols.size());
    for (std::size_t a = 0; a < rows.size(); ++a)
      for (std::size_t b = 0; b < cols.size(); ++b)
        distance[a * cols.size() + b] = norm(observations[cols[b]].position_m - tracks_[rows[a]].position);
    const auto assign = metrics::gatedAssignment(distance, rows.size(), cols.size(), params_.gate_m);
    for (std::size_t a = 0; a < rows.size(); ++a)
      if (assign[a] >= 0) track_of[cols[static_cast<std::size_t>(assign[a])]] = static_cast<int>(rows[a]);
  }
  std::vector<TrackEstimate> out;
  for (std::size_t c = 0; c < n; ++c) {
    const TrackObservation& o = observations[c];
    if (track_of[c] < 0) {
      tracks_.push_back({next_id_++, o.position_m, o.velocity_mps, 0, stamp_s, stamp_s});
      track_of[c] = static_cast<int>(tracks_.size() - 1);
    }
    BookTrack& t = tracks_[static_cast<std::size_t>(track_of[c])];
    t.position = o.position_m;
    t.velocity = o.velocity_mps;
    ++t.hits;
    t.last_seen_s = stamp_s;
    // A track born here counts too: with hits_to_confirm = 1 it is confirmed at birth.
    if (t.hits >= params_.hits_to_confirm)
      out.push_back(
          {t.id, t.position, t.velocity, o.covariance_xx, o.covariance_xy, o.covariance_yy, stamp_s - t.born_s});
  }
  std::erase_if(tracks_, [&](const BookTrack& t) { return stamp_s - t.last_seen_s > params_.max_coast_s; });
  return out;
}

}  // namespace intent::tracking
