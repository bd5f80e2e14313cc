// DDS belief validation: the bytes fill an intent_dds_Belief field by field (every bit pattern
// of every double reaches the checks, NaNs and infinities included), then fromWire decides.
// A refused belief is the expected outcome; an accepted one must satisfy what fusion assumes.
#include <cmath>
#include <cstring>
#include <vector>

#include "fuzz_input.h"
#include "intent/dds/belief_codec.h"

namespace {

template <class T>
T take(const std::uint8_t*& data, std::size_t& size) {
  T value{};
  const std::size_t n = size < sizeof(T) ? size : sizeof(T);
  std::memcpy(&value, data, n);
  data += n;
  size -= n;
  return value;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  intent_dds_Belief message{};
  std::strncpy(message.camera, "view-001", sizeof(message.camera) - 1);  // a fixed-size key field
  // The version is taken as sent half the time, so the fuzzer also gets past the version check.
  const auto version = take<std::uint32_t>(data, size);
  message.version = (version & 1u) ? intent::tracking::kBeliefVersion : version;
  message.seq = take<std::uint64_t>(data, size);
  message.stamp_s = take<double>(data, size);
  message.sent_ns = take<std::int64_t>(data, size);
  const auto count = take<std::uint16_t>(data, size);
  std::vector<intent_dds_BeliefComponent> components(count % 300);
  for (auto& c : components) {
    c.local_id = take<std::uint32_t>(data, size);
    c.weight = take<double>(data, size);
    for (double& v : c.mean) v = take<double>(data, size);
    for (double& v : c.covariance) v = take<double>(data, size);
    for (double& v : c.velocity) v = take<double>(data, size);
  }
  message.components._buffer = components.data();
  message.components._length = static_cast<std::uint32_t>(components.size());
  message.components._maximum = message.components._length;
  intent::tracking::Belief belief;
  if (intent::dds::fromWire(message, {}, belief) != intent::tracking::BeliefFault::kNone) return 0;
  for (const auto& c : belief.components) {
    const auto& g = c.gaussian;
    // Accepted: finite, a positive weight and a positive-definite covariance.
    if (!std::isfinite(g.mean.x) || !std::isfinite(g.mean.y) || !(g.weight > 0.0)) __builtin_trap();
    if (!(g.covariance.xx > 0.0) || !(g.covariance.xx * g.covariance.yy - g.covariance.xy * g.covariance.xy > 0.0))
      __builtin_trap();
  }
  return 0;
}
