#include "app/service.h"

#include <boost/asio/ip/address.hpp>
#include <boost/asio/post.hpp>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "app/tls_setup.h"
#include "intent/data/inference_params_json.h"
#include "intent/data/json_file.h"
#include "intent/json/json_check.h"
#include "intent/runtime/thread_pool.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

SiteConfig loadSite(const ServiceOptions& options) {
  nlohmann::json doc = options.site_file ? data::readJsonFile(*options.site_file) : demoSiteDocument();
  // --robot NAME: an external DDS robot joins the site, checked like one in the file.
  for (const auto& name : options.dds_robots) {
    if (!doc.contains("robots")) doc["robots"] = nlohmann::json::array();
    if (doc["robots"].is_array()) doc["robots"].push_back({{"id", name}, {"source", "dds"}});
  }
  if (options.inference_params_file) {
    nlohmann::json inlined = data::readInferenceParams(*options.inference_params_file).document;
    inlined["file"] = *options.inference_params_file;
    doc["inference_params"] = inlined;
  }
  SiteConfig site = parseSite(doc);
  if (options.site_file) loadSiteData(site, options.data_dir);
  // A site's enclave is where the site file says, relative to the file; --dds-enclave overrides.
  if (options.dds_enclave) site.dds_enclave = *options.dds_enclave;
  else if (options.site_file && !site.dds_enclave.empty())
    site.dds_enclave = (std::filesystem::path(*options.site_file).parent_path() / site.dds_enclave).string();
  return site;
}

Service::Service(ServiceOptions options, observability::Log& log)
    : options_(std::move(options)), log_(log), hub_(options_.max_stream_clients), signals_(io_), duration_timer_(io_) {
  RunnerOptions run;
  SiteConfig site = openSite(run);
  // A plain replay has no inputs of its own to record; a live site or a reprocess does.
  const bool recordable = !options_.playback || options_.playback->reprocess;
  addTickHooks(run, site.rates.tracking_hz, recordable);
  startPipeline(std::move(site), std::move(run), recordable);
  foxglove_ = std::make_unique<FoxgloveHub>(runner_->site(), io_, options_.max_stream_clients, log_);
  if (options_.token.empty()) log_.warn("no INTENT_TOKEN: PUT /v1/goals and POST /v1/detections answer 401");
  api_ = std::make_unique<Api>(*runner_, metrics_, options_.token);
  startDds();
  if (!options_.web_dir.empty()) api_->setWebRoot(options_.web_dir);
  api_->setRecordings(recordings_.get());
  heap_trimmer_ = std::make_unique<observability::HeapTrimmer>(io_);
  api_->setHeapTrimmer(heap_trimmer_.get());
  tls_ = serverTlsContext(options_);
  context_ = std::make_unique<HttpContext>(
      HttpContext{*api_, hub_, metrics_, log_, *runner_, runner_->site().http, tls_.get()});
  context_->foxglove = foxglove_.get();
  listen();
}

SiteConfig Service::openSite(RunnerOptions& run) {
  if (!options_.playback) return loadSite(options_);
  playback_ = std::make_unique<Playback>(*options_.playback, log_);
  run = playback_->runnerOptions([this] {
    if (options_.exit_at_end) stop();
  });
  return playback_->site();
}

void Service::addTickHooks(RunnerOptions& run, double tracking_hz, bool recordable) {
  run.after_tick = [this, recordable](const Pipeline& p, const SnapshotPtr& s) {
    if (recordable && recordings_) recordings_->onTick(p.lastInputs(), s, p.lastImages(), p.lastCommands());
    if (foxglove_) foxglove_->onTick(recordable ? &p.lastInputs() : nullptr, s, p.lastImages(), p.lastCommands());
    if (dds_) dds_->sendCommands(p.lastCommands());  // the fleet's commands for the DDS robots
  };
  const auto period = std::chrono::nanoseconds(std::llround(1e9 / tracking_hz));
  run.tick_timed = [this, period](std::chrono::nanoseconds took, std::chrono::nanoseconds late, std::uint64_t dropped) {
    metrics_.tick_duration.add(std::chrono::duration<double, std::milli>(took).count());
    if (late > period) metrics_.ticks_late.fetch_add(1, std::memory_order_relaxed);
    metrics_.tick_periods_dropped.store(dropped, std::memory_order_relaxed);
  };
}

void Service::startPipeline(SiteConfig site, RunnerOptions run, bool recordable) {
  log_.info("site '" + site.name + "': " + std::to_string(site.cameras.size()) + " cameras, " +
            std::to_string(site.goals.size()) + " goals, " + std::to_string(site.robots.size()) + " robots" +
            (site.simulation.enabled ? ", " + std::to_string(site.simulation.people) + " simulated people" : ""));
  auto pipeline = std::make_unique<Pipeline>(std::move(site));
  pipeline->setExecutor(std::make_unique<runtime::ThreadPool>(options_.pipeline_threads));
  runner_ = std::make_unique<PipelineRunner>(std::move(pipeline), log_, std::move(run));
  if (recordable) {
    recordings_ = std::make_unique<RecordingControl>(runner_->site(), log_, options_.recordings_dir);
    if (options_.record_file) recordings_->start(*options_.record_file);
  }
  runner_->setListener([this](const SnapshotPtr& s) {
    hub_.broadcast(s);
    if (people_) people_->offer(s);
  });
}

void Service::startDds() {
  // A replay's inputs are the file's: no live belief may mix into a reprocess, and no robot is
  // commanded from a recorded session.
  if (options_.standby && (options_.playback || !hasDdsRobot(runner_->site())))
    throw std::runtime_error("--standby needs a live site with DDS robots (--robot NAME, or \"source\": \"dds\")");
  if (siteUsesDds(runner_->site()) && !options_.playback) {
    DdsBridgeParams dds_params;
    dds_params.failover.standby = options_.standby;
    dds_ = std::make_unique<DdsBridge>(*runner_, log_, dds_params);  // throws when DDS cannot start
    api_->setRobots(dds_.get());
    dds_->setCommandSink([this](const RobotCommand& c) {
      if (recordings_) recordings_->onCommand(c);
      foxglove_->onCommand(c);
    });
    log_.info("DDS: camera beliefs on intent/beliefs, robots on rt/<robot>/cmd_vel and rt/<robot>/amcl_pose");
    people_ = std::make_unique<PeoplePublisher>(dds_->participant(), log_);
    log_.info(std::string("DDS: people and intents on ") + kPeopleTopic + ", " + kIntentsTopic + ", " +
              kPeoplePosesTopic);
  } else if (siteUsesDds(runner_->site())) {
    log_.info("DDS not started for a replay: its beliefs and robot poses come from the recording");
  }
}

void Service::listen() {
  try {
    const auto address = boost::asio::ip::make_address(options_.bind);
    listener_ = std::make_shared<Listener>(io_, boost::asio::ip::tcp::endpoint(address, options_.port), *context_);
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error("cannot listen on " + options_.bind + ":" + std::to_string(options_.port) + ": " +
                             e.code().message());
  }
  warnIfExposed(listener_->endpoint().address(), tls_ != nullptr, log_);
  // Installed before anyone can learn the URL: a signal sent right after it is printed is
  // queued for run(), not the default (killing) action.
  if (options_.handle_signals) {
    signals_.add(SIGINT);
    signals_.add(SIGTERM);
  }
}

Service::~Service() {
  stop();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
  if (dds_) dds_->stop();
  if (runner_) runner_->stop();
  if (people_) people_->stop();
  if (recordings_) recordings_->stop();
}

std::string Service::url() const {
  const auto ep = listener_->endpoint();
  const std::string host = ep.address().is_v6() ? "[" + ep.address().to_string() + "]" : ep.address().to_string();
  return (tls_ ? "https://" : "http://") + host + ":" + std::to_string(ep.port());
}

void Service::run() {
  runner_->start();
  if (dds_) dds_->start();
  if (people_) people_->start();
  listener_->start();
  heap_trimmer_->start();
  if (options_.handle_signals) {
    signals_.async_wait([this](const boost::system::error_code& ec, int signal) {
      if (ec) return;
      log_.info("signal " + std::to_string(signal) + ": shutting down");
      stop();
    });
  }
  if (options_.duration_s) {
    duration_timer_.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(*options_.duration_s)));
    duration_timer_.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      log_.info("duration reached: shutting down");
      stop();
    });
  }
  const unsigned n = std::max(1u, options_.http_threads);
  for (unsigned i = 1; i < n; ++i) threads_.emplace_back([this] { io_.run(); });
  io_.run();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
  threads_.clear();
  runner_->stop();
  if (recordings_) recordings_->stop();
  if (const auto fox = foxglove_->summary(); !fox.empty()) log_.info(fox);
  log_.info("stopped");
}

void Service::stop() {
  // Order: stop taking connections and snapshots, say goodbye to stream clients, then stop the
  // I/O threads (pending writes to dead peers must not hold shutdown up).
  boost::asio::post(io_, [this] {
    listener_->stop();
    boost::system::error_code ignored;
    signals_.cancel(ignored);
    duration_timer_.cancel();
    heap_trimmer_->stop();
    if (dds_) dds_->stop();  // last zero commands to the robots, before the pipeline goes
    runner_->stop();         // joins the pipeline thread: no snapshot is broadcast after this
    if (people_) people_->stop();
    hub_.closeAll();
    foxglove_->closeAll();
    // Give close frames a moment, then stop whatever is left.
    auto grace = std::make_shared<boost::asio::steady_timer>(io_, std::chrono::milliseconds(200));
    grace->async_wait([this, grace](const boost::system::error_code&) { io_.stop(); });
  });
}

}  // namespace intent::server
