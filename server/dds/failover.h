#pragma once
// Who drives a site's robots when more than one intentd runs it (intentd --standby).
//
// Every intentd with DDS robots writes a heartbeat on intent/servers (schemas/idl/standby.idl),
// keyed by site, with EXCLUSIVE ownership and its strength (primary 100, standby 50), and
// reads the same instance back. DDS hands a reader of an exclusive instance only the samples of
// its owner, the strongest writer whose liveliness (MANUAL_BY_TOPIC, lease
// dds::kServerLeaseS, asserted by every heartbeat) holds; the local writer is one of them. So
// the server named in the samples it reads is the one that drives, and every server agrees:
//
//   primary alive          it owns the instance: it drives, the standby reads its heartbeats and
//                          stays silent (writes no command)
//   primary killed         its lease runs out, the standby's own heartbeat takes the instance:
//                          it drives, within lease + one heartbeat (about 0.4 s)
//   primary back           strength 100 takes the instance again: the standby goes silent
//
// A server drives only after startup_beats heartbeats (discovery has found a stronger one by
// then) and while it keeps reading heartbeats (a broken DDS stack drives nothing); one that
// loses the site to a stronger server still starting drives until that one takes over.
// beat() runs on the bridge's thread; the getters are thread-safe.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

#include "intent/dds/dds_entity.h"
#include "intent/observability/log.h"
#include "robots/robot_control.h"
#include "standby.h"  // idlc-generated from schemas/idl/standby.idl

namespace intent::server {

struct FailoverParams {
  bool standby = false;  // intentd --standby
  std::int32_t primary_strength = 100;
  std::int32_t standby_strength = 50;
  // Heartbeats (one per command period, 10 Hz) before a server drives: discovery has found a
  // stronger server by then.
  std::uint64_t startup_beats = 10;
  double owner_timeout_s = 0.5;  // no heartbeat read for this long: not driving
};

class Failover {
 public:
  using Clock = std::chrono::steady_clock;

  // Throws dds::DdsError when the topic cannot be created.
  Failover(const dds::Entity& participant, const std::string& site, const FailoverParams& params,
           observability::Log& log);

  // Writes this server's heartbeat and reads the owner's; once per command period.
  void beat(Clock::time_point now);
  bool driving() const { return driving_.load(); }
  const std::string& self() const { return self_; }
  const char* role() const { return params_.standby ? "standby" : "primary"; }
  FailoverStatus status() const;

 private:
  FailoverParams params_;
  observability::Log& log_;
  std::string site_, self_;
  Clock::time_point owner_seen_{};
  dds::Writer<intent_dds_ServerHeartbeat> writer_;
  dds::Reader<intent_dds_ServerHeartbeat> reader_;
  std::uint64_t seq_ = 0;
  std::atomic<bool> driving_{false};
  std::atomic<std::uint64_t> takeovers_{0};
  mutable std::mutex mutex_;
  std::string owner_;            // the server named in the last heartbeat read
  std::uint64_t owner_seq_ = 0;  // and its seq: how many times it has beaten
};

}  // namespace intent::server
