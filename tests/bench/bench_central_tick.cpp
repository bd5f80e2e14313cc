// BM_CentralTick/C/P: what intentd does centrally for one tick of a site whose C cameras run
// their local tracking on camera nodes (DDS), with P people: fuse the C beliefs, infer every
// person's goal over the site's 20 goals, predict everyone's path, build the snapshot and write
// its JSON (GET /v1/agents, /v1/tracks, the stream message). The site is
// tests/bench/sites/concourse1000.json with its cameras and robots made remote: the camera
// nodes (the demo world, each camera's simulated frame and its local filter) run here untimed
// between two timed ticks and hand their beliefs and the robots' poses to the pipeline as DDS
// would. BM_CentralTick uses a pool of one worker per core (wall time); BM_CentralTickSerial is
// the same on one thread, the same-run baseline.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "intent/data/json_file.h"
#include "intent/runtime/thread_pool.h"
#include "pipeline/pipeline.h"
#include "sim/demo_world.h"
#include "sim/simulated_camera.h"
#include "site/site_config.h"
#include "tracking/local_tracker.h"

namespace {

using intent::server::Pipeline;

// The concourse with its first `cameras` cameras as DDS nodes (each with the floor it sees) and
// its robots on DDS; no simulation in intentd.
nlohmann::json remoteSite(std::size_t cameras, std::size_t people, nlohmann::json& simulated_cameras) {
  nlohmann::json doc =
      intent::data::readJsonFile(std::string(INTENT_SOURCE_DIR) + "/tests/bench/sites/concourse1000.json");
  simulated_cameras = nlohmann::json::array();
  nlohmann::json remote = nlohmann::json::array();
  for (std::size_t c = 0; c < cameras && c < doc["cameras"].size(); ++c) {
    const auto& cam = doc["cameras"][c];
    simulated_cameras.push_back(cam);
    remote.push_back({{"id", cam["id"]}, {"source", "dds"}, {"field_of_view", cam["simulated"]["field_of_view"]}});
  }
  doc["cameras"] = remote;
  for (auto& r : doc["robots"]) r["source"] = "dds";
  doc["simulation"]["people"] = people;
  return doc;
}

// The camera nodes' side: the world they watch, and each one's camera and local filter.
class CameraNodes {
 public:
  CameraNodes(const intent::server::SiteConfig& site, const nlohmann::json& cameras, std::size_t people) {
    intent::sim::DemoWorldParams wp;
    wp.people = people;
    wp.robots = site.robots.size();
    wp.time_step_s = 1.0 / site.rates.tracking_hz;
    wp.seed = 18;
    world_ = std::make_unique<intent::sim::DemoWorld>(site.floor, site.goals, site.walls, wp);
    // The simulated cameras as intentd would read them from the original site.
    nlohmann::json sim_site =
        intent::data::readJsonFile(std::string(INTENT_SOURCE_DIR) + "/tests/bench/sites/concourse1000.json");
    sim_site["cameras"] = cameras;
    const auto parsed = intent::server::parseSite(sim_site);
    for (std::size_t c = 0; c < parsed.cameras.size(); ++c) {
      auto params = parsed.cameras[c].as<intent::server::SimulatedCameraConfig>()->params;
      params.seed = 1000 + c;
      cameras_.emplace_back(params);
      intent::tracking::LocalTrackerParams lp;
      lp.seed = 2000 + c;
      trackers_.emplace_back(lp);
    }
  }

  // One frame: the world steps, every camera tracks locally, beliefs and poses go to the pipeline.
  void step(Pipeline& p, intent::ParallelFor& executor) {
    world_->step();
    std::vector<intent::Vec2> people;
    for (const auto& b : world_->bodies())
      if (!b.robot) people.push_back(b.position);
    const double stamp = p.nextClockStamp();
    executor.run(cameras_.size(), [&](std::size_t, std::size_t begin, std::size_t end) {
      for (std::size_t c = begin; c < end; ++c) trackers_[c].update(stamp, cameras_[c].observe(people));
    });
    for (std::size_t c = 0; c < trackers_.size(); ++c) {
      const auto components = trackers_[c].belief();
      p.receiveBelief(
          c, intent::tracking::Belief{
                 intent::tracking::kBeliefVersion, static_cast<int>(c), stamp, {components.begin(), components.end()}});
    }
    std::size_t robot = 0;
    for (const auto& b : world_->bodies())
      if (b.robot) p.setRobotPose(p.site().robots[robot++].id, b.position);
  }

 private:
  std::unique_ptr<intent::sim::DemoWorld> world_;
  std::vector<intent::sim::SimulatedCamera> cameras_;
  std::vector<intent::tracking::LocalTracker> trackers_;
};

void centralTick(benchmark::State& state, std::size_t workers) {
  const auto cameras = static_cast<std::size_t>(state.range(0));
  const auto people = static_cast<std::size_t>(state.range(1));
  nlohmann::json simulated;
  const auto site = intent::server::parseSite(remoteSite(cameras, people, simulated));
  Pipeline p(site);
  p.setExecutor(std::make_unique<intent::runtime::ThreadPool>(workers));
  intent::runtime::ThreadPool nodes_pool(0);
  CameraNodes nodes(site, simulated, people);
  for (int i = 0; i < 30; ++i) {  // 3 s: tracks confirmed, inference under way
    nodes.step(p, nodes_pool);
    p.tick();
  }
  std::size_t agents = 0, bytes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    nodes.step(p, nodes_pool);
    state.ResumeTiming();
    const auto s = p.tick();
    benchmark::DoNotOptimize(s);
    agents = s ? s->agents.size() : 0;
    bytes = s ? s->stream_json->size() : 0;
  }
  state.counters["agents"] = static_cast<double>(agents);
  state.counters["stream_kB"] = static_cast<double>(bytes) / 1e3;
  // Where the time goes: the pipeline's own stage means (last 100 ticks, ms; the snapshot's
  // own stage is the tick before's, it is measured after the snapshot is built).
  if (const auto s = p.tick())
    for (const auto& l : s->latencies)
      if (l.stage == "fusion" || l.stage == "inference" || l.stage == "prediction" || l.stage == "snapshot")
        state.counters[l.stage + "_ms"] = l.mean_ms;
}

void BM_CentralTick(benchmark::State& state) { centralTick(state, 0); }
void BM_CentralTickSerial(benchmark::State& state) { centralTick(state, 1); }

}  // namespace

BENCHMARK(BM_CentralTick)->Args({32, 1000})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CentralTickSerial)->Args({32, 1000})->Unit(benchmark::kMillisecond)->UseRealTime();
