// intentd: the service. Prints "intentd: listening on URL" on stdout once bound (one line, so
// scripts and tests can read the port of --port 0), logs to stderr, exits 0 after a clean
// shutdown, 1 when the site or the address is refused, 2 on bad arguments.

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include "app/service.h"
#include "common/finite_number.h"
#include "intent/data/data_file_error.h"
#include "intent/json/json_check.h"

namespace {

constexpr const char* kUsage =
    "usage: intentd [--demo | --site FILE] [--port P] [--bind ADDR] [--data DIR] [--duration S]\n"
    "               [--threads N] [--pipeline-threads N] [--log-level debug|info|warn|error] [--robot NAME]... [--web DIR]\n"
    "               [--standby] [--record FILE.mcap] [--replay FILE.mcap [--reprocess] [--speed X] [--exit-at-end]]\n"
    "               [--tls-cert CERT.pem --tls-key KEY.pem] [--dds-enclave DIR]\n"
    "               [--inference-params P.json]\n"
    "  --demo        the built-in demo site (default)\n"
    "  --site FILE   a site file (schemas/site.schema.json)\n"
    "  --port P      TCP port, 0 for an ephemeral one (default 8080)\n"
    "  --bind ADDR   address to listen on (default 127.0.0.1; any other without TLS is warned about)\n"
    "  --tls-cert F  PEM certificate (chain) and --tls-key F its private key: serve HTTPS and WSS only\n"
    "  --dds-enclave DIR  DDS Security: join the domain with this SROS2 enclave (scripts/site-pki.sh);\n"
    "                overrides the site file's dds.security.enclave\n"
    "  --data DIR    data root that site files' data paths are relative to (default ../shared/data)\n"
    "  --duration S  stop cleanly after S seconds\n"
    "  --threads N   HTTP I/O threads (default 2)\n"
    "  --pipeline-threads N  workers for the tick's independent work (per camera, per agent);\n"
    "                0: one per core (default); results are the same for any N\n"
    "  --robot NAME  add an external DDS robot NAME (rt/NAME/cmd_vel, rt/NAME/amcl_pose); repeatable\n"
    "  --standby     hot standby for the site's DDS robots: follows the driving intentd's plans, drives\n"
    "                them when it dies (docs/dds.md, Hot standby); GET /v1/health says the role\n"
    "  --inference-params P.json  fitted goal-inference parameters (intent-eval fit --out); the\n"
    "                site file's \"inference_params\" does the same\n"
    "  --web DIR     the dashboard's files, served at / (default: the source tree's web/; '' none)\n"
    "  --record FILE record every tick to an MCAP file (Foxglove/Rerun channels and replayable inputs)\n"
    "  --recordings-dir DIR  where POST /v1/recordings writes (default ./recordings)\n"
    "  --replay FILE serve a recorded session instead of the site; --reprocess runs its inputs\n"
    "                through the pipeline again; --speed X site seconds per second (0: as fast as\n"
    "                possible, default 1); --exit-at-end stops after the last tick\n"
    "  INTENT_TOKEN  bearer token that PUT /v1/goals and POST /v1/detections require\n";

int usage(const std::string& problem) {
  std::cerr << "intentd: " << problem << "\n" << kUsage;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  intent::server::ServiceOptions options;
#ifdef INTENT_WEB_DIR
  options.web_dir = INTENT_WEB_DIR;
#endif
  std::optional<std::string> replay;
  bool reprocess = false;
  double speed = 1.0;
  intent::observability::LogLevel level = intent::observability::LogLevel::kInfo;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (arg == "--demo") {
      options.site_file.reset();
    } else if (arg == "--site") {
      const char* v = value();
      if (!v) return usage("--site needs a file");
      options.site_file = v;
    } else if (arg == "--inference-params") {
      const char* v = value();
      if (!v || !*v) return usage("--inference-params needs a file (intent-eval fit --out)");
      options.inference_params_file = v;
    } else if (arg == "--robot") {
      const char* v = value();
      if (!v || !*v) return usage("--robot needs a name");
      options.dds_robots.emplace_back(v);
    } else if (arg == "--standby") {
      options.standby = true;
    } else if (arg == "--data") {
      const char* v = value();
      if (!v) return usage("--data needs a directory");
      options.data_dir = v;
    } else if (arg == "--bind") {
      const char* v = value();
      if (!v) return usage("--bind needs an address");
      options.bind = v;
    } else if (arg == "--port" || arg == "--duration" || arg == "--threads" || arg == "--pipeline-threads") {
      const char* v = value();
      if (!v) return usage(arg + " needs a number");
      const auto parsed = intent::toFiniteNumber(v);
      if (!parsed || !(*parsed >= 0.0)) return usage(arg + " needs a non-negative number, got '" + v + "'");
      const double n = *parsed;
      if (arg == "--port") {
        if (n > 65535 || n != static_cast<double>(static_cast<int>(n)))
          return usage("--port must be an integer 0..65535");
        options.port = static_cast<unsigned short>(n);
      } else if (arg == "--threads") {
        if (n < 1 || n > 64) return usage("--threads must be 1..64");
        options.http_threads = static_cast<unsigned>(n);
      } else if (arg == "--pipeline-threads") {
        if (n < 0 || n > 64 || n != static_cast<double>(static_cast<int>(n)))
          return usage("--pipeline-threads must be an integer 0..64");
        options.pipeline_threads = static_cast<unsigned>(n);
      } else {
        options.duration_s = n;
      }
    } else if (arg == "--tls-cert" || arg == "--tls-key" || arg == "--dds-enclave") {
      const char* v = value();
      if (!v || !*v) return usage(arg + (arg == "--dds-enclave" ? " needs a directory" : " needs a PEM file"));
      (arg == "--tls-cert" ? options.tls_cert : arg == "--tls-key" ? options.tls_key : options.dds_enclave) = v;
    } else if (arg == "--web" || arg == "--record" || arg == "--replay" || arg == "--recordings-dir") {
      const char* v = value();
      if (!v) return usage(arg + " needs a " + (arg == "--record" || arg == "--replay" ? "file" : "directory"));
      if (arg == "--web") options.web_dir = v;
      else if (arg == "--recordings-dir") options.recordings_dir = v;
      else if (arg == "--record") options.record_file = v;
      else replay = v;
    } else if (arg == "--reprocess") {
      reprocess = true;
    } else if (arg == "--exit-at-end") {
      options.exit_at_end = true;
    } else if (arg == "--speed") {
      const char* v = value();
      const auto n = v ? intent::toFiniteNumber(v) : std::nullopt;
      if (!n || !(*n >= 0.0) || *n > 1e9) return usage("--speed needs a number >= 0");
      speed = *n;
    } else if (arg == "--log-level") {
      const char* v = value();
      const std::string l = v ? v : "";
      if (l == "debug")
        level = intent::observability::LogLevel::kDebug;
      else if (l == "info")
        level = intent::observability::LogLevel::kInfo;
      else if (l == "warn")
        level = intent::observability::LogLevel::kWarn;
      else if (l == "error")
        level = intent::observability::LogLevel::kError;
      else
        return usage("--log-level must be debug, info, warn or error");
    } else {
      return usage("unknown argument '" + arg + "'");
    }
  }
  if (const char* token = std::getenv("INTENT_TOKEN")) options.token = token;
  if (replay) {
    options.playback = intent::server::PlaybackOptions{*replay, reprocess, speed, options.data_dir};
    // Re-recording a replay would record no inputs; re-recording a reprocess is how one compares.
    if (options.record_file && !reprocess) return usage("--record with --replay needs --reprocess");
  } else if (reprocess || speed != 1.0 || options.exit_at_end) {
    return usage("--reprocess, --speed and --exit-at-end need --replay");
  }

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
