#include "metrics/annotated_identities.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

#include "geometry/polygon.h"

namespace intent::metrics {

namespace {

struct Absence {
  std::int64_t stay = 0;         // stays in the annotated view so far, minus one
  std::int64_t frames_away = 0;  // reports outside it in a row since last in it
  bool seen_inside = false;
};

}  // namespace

std::vector<Frame> renumberStays(std::vector<Frame> frames, std::span<const Vec2> annotated_view,
                                 const AnnotatedIdentityParams& params) {
  if (params.min_frames_away < 1) throw std::invalid_argument("min_frames_away must be at least 1");
  std::unordered_map<std::int64_t, Absence> tracks;
  std::vector<std::vector<std::int64_t>> stays(frames.size());
  std::int64_t most_stays = 1;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (const FrameObject& h : frames[f].hypotheses) {
      Absence& a = tracks[h.id];
      if (insidePolygon(annotated_view, h.position)) {
        if (a.seen_inside && a.frames_away >= params.min_frames_away) ++a.stay;
        a.seen_inside = true;
        a.frames_away = 0;
      } else {
        ++a.frames_away;
      }
      stays[f].push_back(a.stay);
      most_stays = std::max(most_stays, a.stay + 1);
    }
  }
  std::int64_t stride = 10;
  while (stride <= most_stays) stride *= 10;
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (std::size_t i = 0; i < frames[f].hypotheses.size(); ++i) {
      std::int64_t& id = frames[f].hypotheses[i].id;
      id = id * stride + stays[f][i];
    }
  return frames;
}

}  // namespace intent::metrics
