#pragma once
// tracking::Belief <-> the wire's intent_dds_Belief (schemas/idl/belief.idl). Decoding checks
// everything (tracking/belief_check.h) before a belief exists: a message that fails is refused
// with the reason, never half-converted.

#include <cstdint>
#include <string>
#include <vector>

#include "belief.h"  // idlc-generated
#include "tracking/belief_check.h"
#include "tracking/messages.h"

namespace intent::dds {

// A wire message that points into `storage` (which must outlive it). camera is truncated to
// the IDL bound (64 characters).
intent_dds_Belief toWire(const tracking::Belief& belief, const std::string& camera, std::uint64_t seq,
                         std::int64_t sent_ns, std::vector<intent_dds_BeliefComponent>& storage);

// Fills `out` (camera left as -1: the receiver maps the name to its index) when the message
// passes every check; otherwise returns the fault and leaves `out` unspecified.
tracking::BeliefFault fromWire(const intent_dds_Belief& message, const tracking::BeliefLimits& limits,
                               tracking::Belief& out);

}  // namespace intent::dds
