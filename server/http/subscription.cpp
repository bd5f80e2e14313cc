#include "http/subscription.h"

#include "intent/json/json_check.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

namespace {

using nlohmann::json;

constexpr const char* kAgentFields[] = {"kind",          "position", "velocity",         "command",
                                        "covariance",    "goals",    "most_likely_goal", "expected_time_to_goal_s",
                                        "predicted_path"};

}  // namespace

Subscription parseSubscription(const nlohmann::json& m) {
  onlyMembers(m, {"agents", "fields", "rate_hz", "region"}, "");
  Subscription s;
  if (m.contains("agents")) {
    const auto& a = requireArray(m["agents"], "/agents", 0, 1000);
    for (std::size_t i = 0; i < a.size(); ++i) s.agents.insert(string(a[i], childPath("/agents", i), 64));
  }
  if (m.contains("fields")) {
    const auto& f = requireArray(m["fields"], "/fields", 0, 16);
    for (std::size_t i = 0; i < f.size(); ++i) {
      const std::string name = string(f[i], childPath("/fields", i), 64);
      bool known = name == "id";
      for (const char* k : kAgentFields) known = known || name == k;
      if (!known) throw JsonError(childPath("/fields", i), "unknown agent field '" + name + "'");
      s.fields.insert(name);
    }
  }
  s.rate_hz = numberOr(m, "rate_hz", "", 0.0, 0.0, 1000.0);
  if (m.contains("region")) {
    const json& r = requireObject(m["region"], "/region");
    onlyMembers(r, {"min", "max"}, "/region");
    const Point2 lo = point(member(r, "min", "/region"), "/region/min");
    const Point2 hi = point(member(r, "max", "/region"), "/region/max");
    if (!(hi.x >= lo.x && hi.y >= lo.y)) throw JsonError("/region", "max must not be below min on either axis");
    s.region = inference::Region{{lo.x, lo.y}, {hi.x, hi.y}};
  }
  return s;
}

nlohmann::json Subscription::toJson() const {
  nlohmann::json out = {{"agents", agents}, {"fields", fields}, {"rate_hz", rate_hz}, {"region", nullptr}};
  if (region) out["region"] = {{"min", {region->min.x, region->min.y}}, {"max", {region->max.x, region->max.y}}};
  return out;
}

nlohmann::json filtered(const nlohmann::json& message, const Subscription& s) {
  nlohmann::json out = message;
  nlohmann::json agents = nlohmann::json::array();
  for (const auto& a : message["agents"]) {
    const auto& p = a["position"];
    if (!s.keeps(a["id"].get<std::string>(), {p[0].get<double>(), p[1].get<double>()})) continue;
    if (s.fields.empty()) {
      agents.push_back(a);
      continue;
    }
    nlohmann::json kept = {{"id", a["id"]}};
    for (const auto& f : s.fields)
      if (a.contains(f)) kept[f] = a[f];
    agents.push_back(std::move(kept));
  }
  out["agents"] = std::move(agents);
  // Tracks are not agents: a client that named agents or fields asked for agents only.
  out.erase("tracks");
  return out;
}

}  // namespace intent::server
