#include "site/site_region.h"

#include "intent/json/json_check.h"

namespace intent::server {

using namespace json_check;

inference::Region parseRegion(const nlohmann::json& j, const std::string& path) {
  onlyMembers(j, {"min", "max"}, path);
  const Point2 lo = point(member(j, "min", path), childPath(path, "min"));
  const Point2 hi = point(member(j, "max", path), childPath(path, "max"));
  if (!(hi.x > lo.x && hi.y > lo.y)) throw JsonError(path, "max must exceed min on both axes");
  return {{lo.x, lo.y}, {hi.x, hi.y}};
}

bool insideRegion(const inference::Region& r, Vec2 p) {
  return p.x >= r.min.x && p.x <= r.max.x && p.y >= r.min.y && p.y <= r.max.y;
}

std::vector<Vec2> regionCorners(const inference::Region& r) {
  return {r.min, {r.max.x, r.min.y}, r.max, {r.min.x, r.max.y}};
}

}  // namespace intent::server
