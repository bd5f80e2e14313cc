// intentd's pipeline in-process, one core. BM_ArrivalTick/S: the server's own work between a
// posted frame reaching the pipeline thread and its snapshot being ready to send (an arrival
// tick: the external camera's local filter, fusion, the snapshot built and serialised), on
// site S: 0 tests/server/sites/crowd.json (20 people), 1 tests/bench/sites/hall100.json (100
// people, 8 cameras) with an external camera added. Between two timed arrival ticks a clock
// tick runs untimed, so the site moves and inference runs at its cadence as it does live.
// BM_ClockTick/S: the clock's ticks alone (world step, simulated cameras, fusion, inference
// every third), for comparison.

#include <benchmark/benchmark.h>

#include <string>

#include "intent/data/json_file.h"
#include "pipeline/pipeline.h"
#include "site/site_config.h"

namespace {

using intent::server::Pipeline;

intent::server::SiteConfig benchSite(int which) {
  const std::string root = INTENT_SOURCE_DIR;
  nlohmann::json doc = intent::data::readJsonFile(which == 0 ? root + "/tests/server/sites/crowd.json"
                                                             : root + "/tests/bench/sites/hall100.json");
  bool has_door = false;
  for (const auto& c : doc["cameras"]) has_door = has_door || c["id"] == "door";
  if (!has_door) doc["cameras"].push_back({{"id", "door"}, {"source", "external"}});
  return intent::server::parseSite(doc);
}

std::size_t doorOf(const Pipeline& p) {
  for (std::size_t c = 0; c < p.site().cameras.size(); ++c)
    if (p.site().cameras[c].id == "door") return c;
  return 0;
}

void BM_ArrivalTick(benchmark::State& state) {
  Pipeline p(benchSite(static_cast<int>(state.range(0))));
  const std::size_t door = doorOf(p);
  for (int i = 0; i < 90; ++i) p.tick();  // 3 s: people tracked, inference under way
  std::size_t agents = 0;
  for (auto _ : state) {
    state.PauseTiming();
    p.tick();
    intent::server::PostedDetections d;
    d.camera = door;
    d.points_m = {{6.0, 4.0}};
    p.post(d);
    const double stamp = 0.5 * (p.time() + p.nextClockStamp());
    state.ResumeTiming();
    const auto s = p.tickOnArrival(stamp);
    benchmark::DoNotOptimize(s);
    agents = s->agents.size();
  }
  state.counters["agents"] = static_cast<double>(agents);
}

void BM_ClockTick(benchmark::State& state) {
  Pipeline p(benchSite(static_cast<int>(state.range(0))));
  for (int i = 0; i < 90; ++i) p.tick();
  for (auto _ : state) benchmark::DoNotOptimize(p.tick());
}

}  // namespace

BENCHMARK(BM_ArrivalTick)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClockTick)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
