// A WebSocket client's message on /v1/stream: JSON, then parseSubscription, then the filter
// applied to a small stream message (what WsSession does with an accepted subscription).
#include "fuzz_input.h"
#include "http/subscription.h"
#include "intent/json/json_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto doc = nlohmann::json::parse(intent::fuzz::text(data, size), nullptr, false);
  if (doc.is_discarded()) return 0;
  try {
    const auto subscription = intent::server::parseSubscription(doc);
    const nlohmann::json message = {
        {"type", "tick"},
        {"tick", 1},
        {"agents", {{{"id", "p1"}, {"position", {1.0, 2.0}}, {"goals", nlohmann::json::array()}}}},
        {"tracks", nlohmann::json::array()}};
    intent::server::filtered(message, subscription);
  } catch (const intent::json_check::JsonError&) {}
  return 0;
}
