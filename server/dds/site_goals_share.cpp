#include "dds/site_goals_share.h"

#include <algorithm>
#include <cstring>

#include <nlohmann/json.hpp>

#include "intent/data/goals_json.h"
#include "intent/dds/bounded_string.h"
#include "intent/json/json_check.h"
#include "site/site_config.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

bool sameGoals(const std::vector<inference::Goal>& a, const std::vector<inference::Goal>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const inference::Goal& x, const inference::Goal& y) {
    return x.id == y.id && x.name == y.name && x.position.x == y.position.x && x.position.y == y.position.y &&
           x.radius_m == y.radius_m;
  });
}

SiteGoalsShare::SiteGoalsShare(const dds::Entity& participant, std::string site, std::string self,
                               inference::Region floor)
    : site_(std::move(site)),
      self_(std::move(self)),
      floor_(floor),
      writer_(participant, &intent_dds_SiteGoals_desc, "intent/site_goals", dds::QosKind::kPlans),
      reader_(participant, &intent_dds_SiteGoals_desc, "intent/site_goals", dds::QosKind::kPlans) {}

bool SiteGoalsShare::publish(const std::vector<inference::Goal>& goals) {
  std::string document = data::goalsJson(goals).dump();
  if (document.size() > kMaxDocumentBytes) return false;
  intent_dds_SiteGoals m{};
  dds::copyBounded(m.site, site_);
  dds::copyBounded(m.server, self_);
  m.goals_json = document.data();  // ours: Cyclone only reads it during the write
  m.seq = ++seq_;
  return writer_.write(m);
}

void SiteGoalsShare::take(const std::function<void(std::vector<inference::Goal>)>& apply) {
  while (reader_.take([&](const intent_dds_SiteGoals& m, std::int64_t) {
    if (dds::fromBounded(m.server) == self_ || dds::fromBounded(m.site) != site_) return;  // its own, or another site's
    const std::size_t size = m.goals_json ? strnlen(m.goals_json, kMaxDocumentBytes + 1) : 0;
    if (size == 0 || size > kMaxDocumentBytes) {
      ++rejected_;
      return;
    }
    std::vector<inference::Goal> goals;
    try {
      const auto doc = nlohmann::json::parse(std::string(m.goals_json, size));
      if (!doc.is_object() || !doc.contains("goals")) throw JsonError("", "no goals");
      goals = parseGoals(doc["goals"], "/goals", floor_);  // checked as a PUT /v1/goals is
    } catch (const nlohmann::json::exception&) {
      ++rejected_;  // not JSON: counted (intent_dds_goals_rejected_total), never applied
      return;
    } catch (const JsonError&) {
      ++rejected_;  // not a goal set on this floor: counted, never applied
      return;
    }
    apply(std::move(goals));
  }) > 0) {}
}

}  // namespace intent::server
