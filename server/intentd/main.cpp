// intentd: the service. Prints "intentd: listening on URL" on stdout once bound (one line, so
// scripts and tests can read the port of --port 0), logs to stderr, exits 0 after a clean
// shutdown, 1 when the site or the address is refused, 2 on bad arguments.

#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <string>

#include "app/service.h"
#include "intent/cli/cli.h"
#include "intent/data/data_file_error.h"
#include "intent/json/json_check.h"

namespace {

using intent::server::ServiceOptions;

// What the command line says beyond ServiceOptions' own fields.
struct CommandLine {
  std::optional<std::string> replay, site_file;
  bool reprocess = false, demo = false;
  double speed = 1.0, duration_s = 0.0;
  std::string level_name = "info";
  CLI::Option* duration = nullptr;  // whether --duration was given
  CLI::Option* record = nullptr;    // whether --record was given
};

void addOptions(CLI::App& app, ServiceOptions& options, CommandLine& cl) {
  const auto path = intent::cli::nonEmpty();
  auto* demo_flag = app.add_flag("--demo", cl.demo, "the built-in demo site (default)");
  app.add_option("--site", cl.site_file, "a site file (schemas/site.schema.json)")->excludes(demo_flag)->check(path);
  app.add_option("--port", options.port, "TCP port, 0 for an ephemeral one")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  app.add_option("--bind", options.bind, "address to listen on; any other than loopback without TLS is warned about")
      ->capture_default_str();
  app.add_option("--tls-cert", options.tls_cert, "PEM certificate (chain); with --tls-key: serve HTTPS and WSS only")
      ->check(path);
  app.add_option("--tls-key", options.tls_key, "the certificate's PEM private key")->check(path);
  app.add_option("--dds-enclave", options.dds_enclave,
                 "DDS Security: join the domain with this SROS2 enclave (scripts/site-pki.sh); overrides the site "
                 "file's dds.security.enclave")
      ->check(path);
  app.add_option("--data", options.data_dir, "data root that site files' data paths are relative to")
      ->capture_default_str();
  cl.duration =
      app.add_option("--duration", cl.duration_s, "stop cleanly after S seconds")->check(intent::cli::nonNegative());
  app.add_option("--threads", options.http_threads, "HTTP I/O threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app.add_option("--pipeline-threads", options.pipeline_threads,
                 "workers for the tick's independent work (per camera, per agent); 0: one per core; results are "
                 "the same for any N")
      ->capture_default_str()
      ->check(CLI::Range(0, 64));
  app.add_option("--log-level", cl.level_name, "debug, info, warn or error")
      ->capture_default_str()
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));
  app.add_option("--robot", options.dds_robots,
                 "add an external DDS robot NAME (rt/NAME/cmd_vel, rt/NAME/amcl_pose); repeatable")
      ->check(path);
  app.add_flag("--standby", options.standby,
               "hot standby for the site's DDS robots: follows the driving intentd's plans, drives them when it "
               "dies (docs/dds.md, Hot standby); GET /v1/health says the role");
  app.add_option("--inference-params", options.inference_params_file,
                 "fitted goal-inference parameters (intent-eval fit --out); the site file's \"inference_params\" "
                 "does the same")
      ->check(path);
  app.add_option("--web", options.web_dir, "the dashboard's files, served at / ('' for none)")->capture_default_str();
  cl.record = app.add_option("--record", options.record_file,
                             "record every tick to an MCAP file (Foxglove/Rerun channels and replayable inputs)")
                  ->check(path);
  app.add_option("--recordings-dir", options.recordings_dir, "where POST /v1/recordings writes")->capture_default_str();
  auto* replay_opt = app.add_option("--replay", cl.replay, "serve a recorded session instead of the site")->check(path);
  app.add_flag("--reprocess", cl.reprocess, "run the recording's inputs through the pipeline again")->needs(replay_opt);
  app.add_option("--speed", cl.speed, "site seconds per second of a replay (0: as fast as possible)")
      ->capture_default_str()
      ->needs(replay_opt)
      ->check(intent::cli::finite() & CLI::Range(0.0, 1e9));
  app.add_flag("--exit-at-end", options.exit_at_end, "stop after a replay's last tick")->needs(replay_opt);
}

// The command line's rules CLI11 cannot state, and what it says put into the options. An exit
// code when refused.
std::optional<int> applyCommandLine(const CommandLine& cl, ServiceOptions& options) {
  options.site_file = cl.site_file;
  if (cl.duration->count() > 0) options.duration_s = cl.duration_s;
  // Re-recording a replay would record no inputs; re-recording a reprocess is how one compares.
  if (cl.replay && cl.record->count() > 0 && !cl.reprocess)
    return intent::cli::refuse("intentd", "--record with --replay needs --reprocess");
  if (const char* token = std::getenv("INTENT_TOKEN")) options.token = token;
  if (cl.replay)
    options.playback = intent::server::PlaybackOptions{*cl.replay, cl.reprocess, cl.speed, options.data_dir};
  return std::nullopt;
}

intent::observability::LogLevel logLevel(const std::string& name) {
  const std::map<std::string, intent::observability::LogLevel> levels = {
      {"debug", intent::observability::LogLevel::kDebug},
      {"info", intent::observability::LogLevel::kInfo},
      {"warn", intent::observability::LogLevel::kWarn},
      {"error", intent::observability::LogLevel::kError}};
  return levels.at(name);
}

// Runs the service until it stops; the exit code.
int serve(const ServiceOptions& options, intent::observability::LogLevel level) {
  intent::observability::Log log(level);
  try {
    intent::server::Service service(options, log);
    std::cout << "intentd: listening on " << service.url() << std::endl;
    log.info("listening on " + service.url());
    service.run();
  } catch (const intent::json_check::JsonError& e) {
    log.error("site refused: " + std::string(e.what()));
    std::cerr << "intentd: site " << (options.site_file ? *options.site_file : "demo") << " refused at "
              << (e.path().empty() ? "/" : e.path()) << ": " << e.reason() << "\n";
    return 1;
  } catch (const std::exception& e) {
    log.error(std::string("cannot start: ") + e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ServiceOptions options;
#ifdef INTENT_WEB_DIR
  options.web_dir = INTENT_WEB_DIR;
#endif
  CommandLine cl;
  CLI::App app{
      "intentd: the service. Tracks people across the site's cameras, infers where each is heading,\n"
      "steers the robots around them and serves all of it over REST and WebSocket.\n"
      "INTENT_TOKEN: bearer token that state changes (PUT /v1/goals, POST /v1/detections, robot goals) require.",
      "intentd"};
  addOptions(app, options, cl);
  if (const auto exit_code = intent::cli::parse(app, argc, argv)) return *exit_code;
  if (const auto refused = applyCommandLine(cl, options)) return *refused;
  return serve(options, logLevel(cl.level_name));
}
