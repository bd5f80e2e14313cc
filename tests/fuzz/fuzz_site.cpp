// The site file: any bytes, parsed as JSON, then checked by parseSite. A JSON syntax error or a
// JsonError (path and reason) is the expected refusal.
#include "fuzz_input.h"
#include "intent/json/json_check.h"
#include "site/site_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto doc = nlohmann::json::parse(intent::fuzz::text(data, size), nullptr, false);
  if (doc.is_discarded()) return 0;
  try {
    intent::server::parseSite(doc);
  } catch (const intent::json_check::JsonError&) {}
  return 0;
}
