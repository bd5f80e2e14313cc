#pragma once
// What a WS /v1/stream client asked for: {"agents": [ids], "fields": [names], "rate_hz": r}.
// Every member is optional; an empty list means all, rate 0 means every published snapshot.

#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace intent::server {

struct Subscription {
  std::set<std::string> agents;
  std::set<std::string> fields;  // agent fields to keep; "id" is always kept
  double rate_hz = 0.0;

  bool filters() const { return !agents.empty() || !fields.empty(); }
};

// Throws JsonError (path and reason).
Subscription parseSubscription(const nlohmann::json& message);
// The stream message (streamJson form) restricted to what the subscription asks for.
nlohmann::json filtered(const nlohmann::json& message, const Subscription& s);

}  // namespace intent::server
