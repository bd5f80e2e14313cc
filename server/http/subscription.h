#pragma once
// What a WS /v1/stream client asked for: {"agents": [ids], "fields": [names], "rate_hz": r,
// "region": {"min": [x, y], "max": [x, y]}}. Every member is optional; an empty list means all,
// rate 0 means every published snapshot, no region the whole floor.

#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "inference/goal_set.h"

namespace intent::server {

struct Subscription {
  std::set<std::string> agents;
  std::set<std::string> fields;  // agent fields to keep; "id" is always kept
  double rate_hz = 0.0;
  std::optional<inference::Region> region;  // agents whose position is inside (m, edges included)

  bool filters() const { return !agents.empty() || !fields.empty() || region.has_value(); }
  // Whether an agent with this id at this position is one the client asked for.
  bool keeps(const std::string& id, Vec2 position) const {
    if (!agents.empty() && !agents.contains(id)) return false;
    return !region || (position.x >= region->min.x && position.x <= region->max.x && position.y >= region->min.y &&
                       position.y <= region->max.y);
  }
  nlohmann::json toJson() const;  // as the "subscribed" reply states it
};

// Throws JsonError (path and reason).
Subscription parseSubscription(const nlohmann::json& message);
// The stream message (streamJson form) restricted to what the subscription asks for.
nlohmann::json filtered(const nlohmann::json& message, const Subscription& s);

}  // namespace intent::server
