#pragma once
// The site's goal set shared between the servers of a site (intent/site_goals,
// schemas/idl/standby.idl): the driving server publishes the set whenever it changes (PUT
// /v1/goals), the others take it and infer with it, so that a standby that takes over has the
// primary's last goal set. Reliable and transient-local (dds_entity.h, kPlans): a standby started
// later gets the latest set at once.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "inference/goal_set.h"
#include "intent/dds/dds_entity.h"
#include "standby.h"  // idlc-generated

namespace intent::server {

// Same ids, names, positions and radii in the same order.
bool sameGoals(const std::vector<inference::Goal>& a, const std::vector<inference::Goal>& b);

class SiteGoalsShare {
 public:
  // site: the site's name (the instance's key); self: this server's name (Failover::self()), its
  // own sets are not taken back; floor: where a received goal must lie (as for PUT /v1/goals).
  SiteGoalsShare(const dds::Entity& participant, std::string site, std::string self, inference::Region floor);

  // false when Cyclone refuses it or the set's document exceeds kMaxDocumentBytes.
  bool publish(const std::vector<inference::Goal>& goals);
  // The sets other servers published for this site since the last call, oldest first; a sample
  // that is not a valid goal set (another site's is skipped silently) is counted in rejected().
  void take(const std::function<void(std::vector<inference::Goal>)>& apply);
  std::uint64_t rejected() const { return rejected_.load(); }  // thread-safe

  static constexpr std::size_t kMaxDocumentBytes = std::size_t{256} << 10;

 private:
  std::string site_, self_;
  inference::Region floor_;
  dds::Writer<intent_dds_SiteGoals> writer_;
  dds::Reader<intent_dds_SiteGoals> reader_;
  std::uint64_t seq_ = 0;
  std::atomic<std::uint64_t> rejected_{0};
};

}  // namespace intent::server
