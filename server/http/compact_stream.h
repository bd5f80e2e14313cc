#pragma once
// The compact form of WS /v1/stream (?encoding=compact): one CBOR map per message that carries,
// for each agent the client watches, only what changed since the last message this client
// received, as integers at fixed resolutions (docs/api.md, "Compact stream"):
//
//   {"type": "key" | "delta", "tick", "stamp", "inference_stamp",
//    "scale": {...}, "goals": [ids]        on a key message (the first, and after a subscription)
//    "agents": [{"id", "kind"?, "p"?, "v"?, "c"?, "g"?, "m"?, "t"?, "path"?, "cmd"?}],
//    "gone": [ids]}                         agents the client held that are no longer kept
//
// Every integer member is the change of its quantised value since the client's last one (from 0
// for an agent new to the client), so a person walking at 1.3 m/s moves 13 cm a tick: one byte.
// A member whose changes are all 0 is left out. One encoder per client connection: it holds
// what that client holds, so a client that skipped snapshots (slow reader, rate_hz) still adds
// up to the right values.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "http/subscription.h"
#include "snapshot/snapshot.h"

namespace intent::server {

class CborWriter;

struct CompactResolution {
  double position_m = 0.01;     // "p" and the command "cmd" (m/s at velocity_mps)
  double velocity_mps = 0.01;   // "v", "cmd"
  double covariance_m2 = 1e-4;  // "c": xx, xy, yy
  double probability = 0.01;    // "g": one per goal, in the order of "goals"
  double time_s = 0.1;          // "t": expected time to the most likely goal
  double path_m = 0.1;          // "path": x0, y0, x1, y1, ... every prediction step
};

class CompactStream {
 public:
  explicit CompactStream(CompactResolution resolution = {}) : resolution_(resolution) {}

  // The message for this snapshot restricted to the subscription; from now on the client is
  // taken to hold what it says.
  std::string next(const Snapshot& s, const Subscription& subscription);
  void restart() { held_.clear(), key_ = true; }  // the next message is a key message

 private:
  struct Held {
    std::vector<std::int64_t> p, v, c, g, m, t, path, cmd;
  };
  // The agent's map into `agents` with the members that changed; false, and nothing written,
  // when nothing about an agent the client already holds changed.
  bool writeAgent(CborWriter& agents, const AgentView& a, const Subscription& subscription);
  // Forgets the agents the client holds that are not in `seen`: their ids, for "gone".
  std::vector<std::string> forgetAllBut(const std::unordered_set<std::string>& seen);
  // The message up to its agents: type, tick, stamps (goals and scale on a key message), and the
  // head of the "agents" array of `agents` entries.
  std::string head(const Snapshot& s, std::size_t agents) const;

  CompactResolution resolution_;
  std::unordered_map<std::string, Held> held_;
  std::vector<int> goal_ids_;
  bool key_ = true;
};

}  // namespace intent::server
