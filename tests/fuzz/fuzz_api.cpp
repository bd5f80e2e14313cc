// Every route's request body (and target, method, headers) through the real Api over the demo
// site's pipeline, as HttpSession hands them over. Input: "METHOD TARGET\n" then the body; the
// first byte's low bit says whether the request carries the right token (so the fuzzer gets past
// the 401 and into every state-changing route's body parser). Any answer is fine, a 5xx other
// than 503 is a finding (it means an exception escaped a handler), and so is a crash or a
// sanitizer report.
//
// The demo site gets an external camera with a calibration (image boxes), and one "dds" robot
// more, so that POST /v1/robots/{id}/goal parses its body:
// the transport behind it is a stand-in that keeps the plan it is given (DDS is not what is
// fuzzed here; a plan the API accepted must be one a robot can drive to). Recordings go into a
// directory of this process's own; one a request started is stopped and removed after it, so
// every input meets the same server. A GET of /v1/stream is an upgrade in HttpSession, which
// reads the target's query first (http/stream_options.h): that query is parsed here as well.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <ostream>

#include <nlohmann/json.hpp>

#include "../core/vision/pets_view1_camera.h"
#include "fuzz_input.h"
#include "http/api.h"
#include "http/stream_options.h"
#include "intent/observability/log.h"
#include "intent/observability/metrics.h"
#include "pipeline/pipeline.h"
#include "recording/recording_control.h"
#include "runner/pipeline_runner.h"
#include "site/site_config.h"

namespace {

using namespace intent::server;

constexpr const char* kDdsRobot = "fuzz_dds";

// The demo site, with a DDS robot and an external camera whose model is PETS view 1's (what
// loadSiteData would give it from a Tsai file), so that image boxes are taken to the ground.
SiteConfig fuzzSite() {
  nlohmann::json doc = demoSiteDocument();
  doc["robots"].push_back({{"id", kDdsRobot}, {"source", "dds"}});
  doc["cameras"].push_back({{"id", "cam_ext"}, {"source", "external"}});
  SiteConfig site = parseSite(doc);
  site.cameras.back().model = std::make_shared<intent::vision::TsaiCamera>(intent::vision::testing::petsView1Camera());
  return site;
}

// What the API may hand the DDS transport: a plan whose every point is finite.
class PlanKeeper : public RobotControl {
 public:
  std::vector<RobotStatus> robots() const override {
    RobotStatus r;
    r.id = kDdsRobot;
    r.source = "dds";
    return {r};
  }
  bool setPlan(const std::string& id, intent::planning::GoalPlan plan) override {
    if (id != kDdsRobot) __builtin_trap();
    if (const auto goal = plan.current(); goal && !(std::isfinite(goal->x) && std::isfinite(goal->y))) __builtin_trap();
    return true;
  }
  bool stop(const std::string& id) override { return id == kDdsRobot; }
  void writeMetrics(std::ostream&) const override {}
};

std::string recordingsDirectory() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/intent-fuzz-api-" + std::to_string(::getpid());
}

// The fuzz fixture, built once per process: a pipeline that is never started (posted data only
// fills its bounded queues), and the Api over it.
struct Fixture {
  intent::observability::Log log{intent::observability::LogLevel::kError};
  intent::observability::ServerMetrics metrics;
  std::unique_ptr<PipelineRunner> runner =
      std::make_unique<PipelineRunner>(std::make_unique<Pipeline>(fuzzSite()), log);
  PlanKeeper robots;
  RecordingControl recordings{runner->site(), log, recordingsDirectory()};
  Api api{*runner, metrics, "fuzz-token"};

  Fixture() {
    api.setRobots(&robots);
    api.setRecordings(&recordings);
  }
  ~Fixture() { std::filesystem::remove_all(recordings.directory()); }

  // A recording the input started: stopped, and its file removed.
  void forgetRecordings() {
    if (!recordings.stop()) return;
    std::error_code ec;
    std::filesystem::remove_all(recordings.directory(), ec);
  }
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
  fixture.forgetRecordings();
  if (reply.status >= 500 && reply.status != 503) __builtin_trap();
  if (request.target.substr(0, request.target.find('?')) == "/v1/stream") {
    try {
      parseStreamQuery(request.target);
    } catch (const intent::json_check::JsonError& e) {
      if (fromJsonError(e).status != 400) __builtin_trap();  // what HttpSession answers
    }
  }
  return 0;
}
