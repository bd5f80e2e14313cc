#pragma once
// intentd as an object: loads the site, runs the pipeline thread and the HTTP threads, serves
// until stop() (a signal, --duration, or a test). No exit() anywhere: errors are exceptions.

#include <utility>  // before Asio (Boost 1.74 + g++ 12, C++20)

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/ssl/context.hpp>
#include <boost/asio/steady_timer.hpp>

#include "app/playback.h"
#include "dds/dds_bridge.h"
#include "dds/people_publisher.h"
#include "http/api.h"
#include "http/foxglove_hub.h"
#include "http/http_session.h"
#include "http/listener.h"
#include "http/stream_hub.h"
#include "intent/observability/log.h"
#include "intent/observability/metrics.h"
#include "recording/recording_control.h"
#include "runner/pipeline_runner.h"

namespace intent::server {

struct ServiceOptions {
  std::optional<std::string> site_file;  // nullopt: the built-in demo site
  std::string data_dir = "../shared/data";
  std::string bind = "127.0.0.1";    // loopback unless asked otherwise
  unsigned short port = 8080;        // 0: an ephemeral port
  std::optional<double> duration_s;  // run this long, then stop cleanly
  std::string token;                 // bearer token for state changes; empty: none allowed
  unsigned http_threads = 2;
  unsigned pipeline_threads = 0;  // the tick's workers (the pipeline thread is one); 0: one per core
  std::size_t max_stream_clients = 256;
  bool handle_signals = true;  // SIGINT/SIGTERM stop the service
  // External DDS robots added to the site (intentd --robot NAME), commanded on rt/NAME/cmd_vel.
  std::vector<std::string> dds_robots;
  // intentd --standby: a hot standby for the site's DDS robots (server/dds/failover.h): it runs
  // the site, follows the driving server's plans and drives only when that server is gone.
  bool standby = false;
  // --inference-params FILE: fitted goal-inference parameters (intent-eval fit), in place of
  // the site's; inlined into the site document, so recordings keep them.
  std::optional<std::string> inference_params_file;
  std::optional<std::string> record_file;     // --record: MCAP of every tick (server/recording/)
  std::string recordings_dir = "recordings";  // where POST /v1/recordings writes (created when needed)
  std::optional<PlaybackOptions> playback;    // --replay: a recorded session instead of the live site
  bool exit_at_end = false;                   // stop when the replay has played its last tick
  std::string web_dir;                        // static files served at / (the dashboard); "" none
  // --tls-cert/--tls-key: PEM certificate chain and private key; both set, the listener speaks
  // only HTTPS and WSS.
  std::optional<std::string> tls_cert;
  std::optional<std::string> tls_key;
  std::optional<std::string> dds_enclave;  // --dds-enclave: overrides the site file's dds.security
};

// Loads and checks a site file; throws JsonError (with the JSON path) or DataFileError.
SiteConfig loadSite(const ServiceOptions& options);

class Service {
 public:
  Service(ServiceOptions options, observability::Log& log);  // loads the site, binds; throws on failure
  ~Service();

  std::string url() const;  // http://ADDR:PORT or https://ADDR:PORT as bound
  // Serves until stop(), a signal or the duration; returns then, everything joined.
  void run();
  void stop();  // thread-safe

 private:
  // The constructor's steps, in order.
  SiteConfig openSite(RunnerOptions& run);  // the site file, the demo or a replay's (and its runner options)
  void addTickHooks(RunnerOptions& run, double tracking_hz, bool recordable);  // recorder, Foxglove, DDS, metrics
  void startPipeline(SiteConfig site, RunnerOptions run, bool recordable);     // the runner and the recorder
  void startDds();                                                             // the bridge, with DDS on a live site
  void listen();                                                               // binds; signals installed

  ServiceOptions options_;
  observability::Log& log_;
  observability::ServerMetrics metrics_;
  std::unique_ptr<Playback> playback_;
  std::unique_ptr<RecordingControl> recordings_;  // stopped after the runner: no tick after close
  std::unique_ptr<PipelineRunner> runner_;
  StreamHub hub_;
  std::unique_ptr<Api> api_;
  std::unique_ptr<DdsBridge> dds_;                  // when the site has DDS cameras or robots
  std::unique_ptr<boost::asio::ssl::context> tls_;  // with --tls-cert/--tls-key
  std::unique_ptr<PeoplePublisher> people_;         // with dds_: rt/intent/people, intents, people_poses
  std::unique_ptr<HttpContext> context_;
  boost::asio::io_context io_;
  std::unique_ptr<FoxgloveHub> foxglove_;                     // WS /v1/foxglove; after io_, whose strand it holds
  std::unique_ptr<observability::HeapTrimmer> heap_trimmer_;  // a timer on io_: after it
  std::shared_ptr<Listener> listener_;
  boost::asio::signal_set signals_;
  boost::asio::steady_timer duration_timer_;
  std::vector<std::thread> threads_;
};

}  // namespace intent::server
