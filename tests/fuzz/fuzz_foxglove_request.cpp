// A Foxglove WebSocket client's text message on /v1/foxglove: JSON, then parseFoxgloveRequest,
// then what FoxgloveSession answers with (a status message naming the refusal, serialised). A
// JSON syntax error or a JsonError is the expected refusal; the answer must serialise.
#include "fuzz_input.h"
#include "http/foxglove_protocol.h"
#include "intent/json/json_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto doc = nlohmann::json::parse(intent::fuzz::text(data, size), nullptr, false);
  if (doc.is_discarded()) return 0;
  using intent::server::FoxgloveStatus;
  try {
    const auto request = intent::server::parseFoxgloveRequest(doc);
    for (const auto& [subscription, channel] : request.subscriptions)
      intent::server::statusMessage(FoxgloveStatus::kError, "channel " + std::to_string(channel) + " is not advertised")
          .dump();
  } catch (const intent::json_check::JsonError& e) {
    intent::server::statusMessage(FoxgloveStatus::kError, e.what()).dump();
  }
  return 0;
}
