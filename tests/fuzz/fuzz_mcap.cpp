// MCAP: the reader on any bytes (INTENT_FUZZ_MCAP_REPAIR 0), or intent-mcap repair's rewrite
// followed by a read of what it wrote, which must then be a complete file (1).
#include "fuzz_input.h"
#include "intent/mcap/mcap_reader.h"
#include "intent/mcap/mcap_records.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  intent::fuzz::InputFile in("mcap-in", ".mcap");
  in.write(intent::fuzz::text(data, size));
  try {
#if INTENT_FUZZ_MCAP_REPAIR
    intent::fuzz::InputFile out("mcap-out", ".mcap");
    const auto report = intent::recording::repairMcap(in.path(), out.path());
    const auto repaired = intent::recording::readMcap(out.path());
    // What repair wrote must read back whole, with every message it says it kept.
    if (repaired.truncated || !repaired.has_summary || repaired.messages.size() != report.messages) __builtin_trap();
#else
    intent::recording::readMcap(in.path());
#endif
  } catch (const intent::recording::McapFormatError&) {}
  return 0;
}
