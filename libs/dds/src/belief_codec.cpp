#include "intent/dds/belief_codec.h"

#include <algorithm>
#include <cstring>

#include "intent/dds/bounded_string.h"

namespace intent::dds {

intent_dds_Belief toWire(const tracking::Belief& belief, const std::string& camera, std::uint64_t seq,
                         std::int64_t sent_ns, std::vector<intent_dds_BeliefComponent>& storage) {
  intent_dds_Belief m{};
  copyBounded(m.camera, camera);
  m.version = belief.version;
  m.seq = seq;
  m.stamp_s = belief.stamp_s;
  m.sent_ns = sent_ns;
  storage.clear();
  for (std::size_t i = 0; i < belief.components.size(); ++i) {
    const auto& c = belief.components[i];
    intent_dds_BeliefComponent w{};
    w.local_id = static_cast<std::uint32_t>(i);
    w.weight = c.gaussian.weight;
    w.mean[0] = c.gaussian.mean.x;
    w.mean[1] = c.gaussian.mean.y;
    w.covariance[0] = c.gaussian.covariance.xx;
    w.covariance[1] = c.gaussian.covariance.xy;
    w.covariance[2] = c.gaussian.covariance.yy;
    w.velocity[0] = c.velocity_mps.x;
    w.velocity[1] = c.velocity_mps.y;
    storage.push_back(w);
  }
  m.components._length = static_cast<std::uint32_t>(storage.size());
  m.components._maximum = m.components._length;
  m.components._buffer = storage.empty() ? nullptr : storage.data();
  m.components._release = false;
  return m;
}

tracking::BeliefFault fromWire(const intent_dds_Belief& message, const tracking::BeliefLimits& limits,
                               tracking::Belief& out) {
  if (message.version != tracking::kBeliefVersion) return tracking::BeliefFault::kVersion;
  if (const auto f = tracking::checkComponentCount(message.components._length, limits);
      f != tracking::BeliefFault::kNone)
    return f;
  out.version = message.version;
  out.camera = -1;
  out.stamp_s = message.stamp_s;
  out.components.clear();
  out.components.reserve(message.components._length);
  for (std::uint32_t i = 0; i < message.components._length; ++i) {
    const auto& w = message.components._buffer[i];
    tracking::BeliefComponent c;
    c.gaussian.weight = w.weight;
    c.gaussian.mean = {w.mean[0], w.mean[1]};
    c.gaussian.covariance = {w.covariance[0], w.covariance[1], w.covariance[2]};
    c.velocity_mps = {w.velocity[0], w.velocity[1]};
    out.components.push_back(c);
  }
  return tracking::checkBelief(out, limits);
}

}  // namespace intent::dds
