#include "dds/failover.h"

#include <unistd.h>

#include <algorithm>
#include <cstring>

#include "intent/dds/bounded_string.h"

namespace intent::server {

namespace {

std::string hostAndPid() {
  char host[64] = {};
  if (gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "host");
  return std::string(host) + "/" + std::to_string(getpid());
}

}  // namespace

Failover::Failover(const dds::Entity& participant, const std::string& site, const FailoverParams& params,
                   observability::Log& log)
    : params_(params),
      log_(log),
      site_(site.substr(0, 64)),
      self_(hostAndPid().substr(0, 64)),
      writer_(participant, &intent_dds_ServerHeartbeat_desc, "intent/servers", dds::QosKind::kServers,
              params.standby ? params.standby_strength : params.primary_strength),
      reader_(participant, &intent_dds_ServerHeartbeat_desc, "intent/servers", dds::QosKind::kServers) {}

void Failover::beat(Clock::time_point now) {
  intent_dds_ServerHeartbeat hb{};
  dds::copyBounded(hb.site, site_);
  dds::copyBounded(hb.server, self_);
  dds::copyBounded(hb.role, role());
  hb.strength = params_.standby ? params_.standby_strength : params_.primary_strength;
  hb.seq = ++seq_;
  writer_.write(hb);  // also asserts this writer's liveliness (MANUAL_BY_TOPIC)

  std::string owner;
  std::uint64_t owner_seq = 0;
  // Exclusive ownership: only the owner's samples of an instance reach the reader. Another
  // site's servers (a different key) on the same domain are someone else's business.
  while (reader_.take([&](const intent_dds_ServerHeartbeat& m, std::int64_t) {
    if (dds::fromBounded(m.site) != site_) return;
    owner = dds::fromBounded(m.server);
    owner_seq = m.seq;
  }) > 0) {}
  std::string previous;
  {
    std::lock_guard lock(mutex_);
    previous = owner_;
    if (!owner.empty()) {
      owner_seen_ = now;
      owner_ = owner;
      owner_seq_ = owner_seq;
    }
  }
  const std::string& current = owner.empty() ? previous : owner;
  if (current != previous)
    log_.info("failover: " + (current == self_ ? std::string("this ") + role() + " owns the site"
                                               : "server " + current + " owns the site"));
  const bool owner_fresh = std::chrono::duration<double>(now - owner_seen_).count() <= params_.owner_timeout_s;
  // The owner drives once it has beaten startup_beats times (discovery has found any stronger
  // server by then). A server that was driving and lost the site to a stronger one that is
  // still starting keeps driving until that one's next beat is its first drive, so that a
  // handback leaves the robots neither with two drivers nor with none for a second.
  const bool owner_starting = owner_seq_ + 1 < params_.startup_beats;
  const bool drive =
      owner_fresh && (current == self_ ? seq_ > params_.startup_beats : driving_.load() && owner_starting);
  const bool was = driving_.exchange(drive);
  if (drive && !was) {
    const bool took_over = !previous.empty() && previous != self_;
    if (took_over) takeovers_.fetch_add(1);
    log_.info(std::string("failover: ") + role() + " " + self_ + " drives the robots" +
              (took_over ? " (took over from " + previous + ")" : ""));
  } else if (!drive && was) {
    log_.warn(std::string("failover: ") + role() + " " + self_ + " stopped driving" +
              (current != self_ ? " (" + current + " owns the site)" : " (no heartbeat read)"));
  }
}

FailoverStatus Failover::status() const {
  std::lock_guard lock(mutex_);
  return {role(), driving_.load(), owner_, self_, takeovers_.load()};
}

}  // namespace intent::server
