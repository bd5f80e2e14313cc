// intent-golden-demo: the demo site's snapshots as intentd serves them, for tests/golden. The
// pipeline is ticked as intentd's runner ticks it (clock ticks, no arrivals), so the output is a
// pure function of the build and the demo site: every `--every`-th clock tick of `--ticks`, the
// WS /v1/stream message of the last snapshot published by then, one per line.

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "pipeline/pipeline.h"
#include "site/site_config.h"

namespace {

// Positive integer option value, or a usage error.
long positive(const char* option, const char* text) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v <= 0) {
    std::fprintf(stderr, "intent-golden-demo: %s needs a positive integer, got '%s'\n", option, text);
    std::exit(2);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  long ticks = 300, every = 30;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--ticks" || arg == "--every") && i + 1 < argc) {
      (arg == "--ticks" ? ticks : every) = positive(argv[i], argv[i + 1]);
      ++i;
    } else {
      std::fprintf(stderr, "usage: intent-golden-demo [--ticks N (300)] [--every K (30)]\n");
      return 2;
    }
  }
  intent::server::Pipeline pipeline(intent::server::parseSite(intent::server::demoSiteDocument()));
  intent::server::SnapshotPtr last;
  for (long t = 1; t <= ticks; ++t) {
    if (auto s = pipeline.tick()) last = s;
    if (t % every == 0 && last) std::cout << *last->stream_json << '\n';
  }
  return std::cout.good() ? 0 : 1;
}
