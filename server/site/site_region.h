#pragma once
// A rectangle of floor in the site file ({"min": [x, y], "max": [x, y]}, m), shared by the floor,
// the cameras' fields of view and the checks that a point lies on the floor.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/vec2.h"
#include "inference/goal_set.h"

namespace intent::server {

// Throws json_check::JsonError at path for a bad member or when max does not exceed min.
inference::Region parseRegion(const nlohmann::json& j, const std::string& path);
bool insideRegion(const inference::Region& r, Vec2 p);  // boundary included
// Its four corners, counter-clockwise from min.
std::vector<Vec2> regionCorners(const inference::Region& r);

}  // namespace intent::server
