// Every route's request body (and target, method, headers) through the real Api over the demo
// site's pipeline, as HttpSession hands them over. Input: "METHOD TARGET\n" then the body; the
// first byte's low bit says whether the request carries the right token (so the fuzzer gets past
// the 401 and into every state-changing route's body parser). Any answer is fine, a 5xx is a
// finding (it means an exception escaped a handler), and so is a crash or a sanitizer report.
#include <memory>

#include "fuzz_input.h"
#include "http/api.h"
#include "intent/observability/log.h"
#include "intent/observability/metrics.h"
#include "pipeline/pipeline.h"
#include "pipeline/pipeline_runner.h"
#include "site/site_config.h"

namespace {

using namespace intent::server;

// The fuzz fixture, built once per process: a pipeline that is never started (posted data only
// fills its bounded queues), and the Api over it.
struct Fixture {
  observability::Log log{observability::LogLevel::kError};
  observability::ServerMetrics metrics;
  std::unique_ptr<PipelineRunner> runner =
      std::make_unique<PipelineRunner>(std::make_unique<Pipeline>(parseSite(demoSiteDocument())), log);
  Api api{*runner, metrics, "fuzz-token"};
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Fixture fixture;  // libFuzzer's one fixture per process; nothing else is static
  if (size < 1) return 0;
  const bool authorised = data[0] & 1u;
  const std::string_view input = intent::fuzz::text(data + 1, size - 1);
  const std::size_t line_end = input.find('\n');
  const std::string_view line = input.substr(0, line_end);
  const std::string_view body = line_end == std::string_view::npos ? std::string_view{} : input.substr(line_end + 1);
  const std::size_t space = line.find(' ');
  if (space == std::string_view::npos) return 0;
  ApiRequest request{line.substr(0, space), line.substr(space + 1), authorised ? "Bearer fuzz-token" : "",
                     "application/json", body};
  const Reply reply = fixture.api.handle(request);
  if (reply.status >= 500 && reply.status != 503) __builtin_trap();
  return 0;
}
