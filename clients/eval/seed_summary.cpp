#include "seed_summary.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "clear_mot_report.h"

namespace intent::eval_cli {

namespace {

struct Figure {
  const char* key;
  double (*value)(const metrics::ClearMotResult&);
};

constexpr Figure kFigures[] = {
    {"mota", [](const metrics::ClearMotResult& r) { return 100.0 * r.mota; }},
    {"motp", [](const metrics::ClearMotResult& r) { return r.motp; }},
    {"idf1", [](const metrics::ClearMotResult& r) { return 100.0 * r.idf1; }},
    {"fp", [](const metrics::ClearMotResult& r) { return static_cast<double>(r.false_positives); }},
    {"fn", [](const metrics::ClearMotResult& r) { return static_cast<double>(r.false_negatives); }},
    {"idsw", [](const metrics::ClearMotResult& r) { return static_cast<double>(r.id_switches); }},
};

struct Spread {
  double mean = 0.0, least = 0.0, greatest = 0.0;
};

Spread spread(const std::vector<SeedRun>& runs, const Figure& f) {
  Spread s{0.0, f.value(runs.front().result), f.value(runs.front().result)};
  for (const SeedRun& r : runs) {
    const double v = f.value(r.result);
    s.mean += v / static_cast<double>(runs.size());
    s.least = std::min(s.least, v), s.greatest = std::max(s.greatest, v);
  }
  return s;
}

}  // namespace

std::optional<std::vector<std::uint64_t>> parseSeeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    if (item.empty() || item.find_first_not_of("0123456789") != std::string::npos || item.size() > 19)
      return std::nullopt;
    const std::uint64_t seed = std::strtoull(item.c_str(), nullptr, 10);
    if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end()) return std::nullopt;
    seeds.push_back(seed);
    begin = comma + 1;
  }
  return seeds;
}

nlohmann::json seedSummaryJson(const std::vector<SeedRun>& runs, double threshold_m) {
  nlohmann::json out;
  out["runs"] = nlohmann::json::array();
  for (const SeedRun& r : runs) {
    nlohmann::json one = clearMotJson(r.result, threshold_m);
    one["seed"] = r.seed;
    out["runs"].push_back(std::move(one));
  }
  for (const Figure& f : kFigures) {
    const Spread s = spread(runs, f);
    out["mean"][f.key] = s.mean;
    out["min"][f.key] = s.least;
    out["max"][f.key] = s.greatest;
  }
  return out;
}

void printSeedSummary(const std::vector<SeedRun>& runs) {
  for (const SeedRun& r : runs)
    std::printf("  seed %-4llu MOTA %6.2f %%  MOTP %5.1f %%  IDF1 %6.2f %%  FP %5zu  FN %5zu  IDSW %4zu\n",
                static_cast<unsigned long long>(r.seed), 100.0 * r.result.mota, r.result.motp, 100.0 * r.result.idf1,
                r.result.false_positives, r.result.false_negatives, r.result.id_switches);
  std::printf("  mean over %zu seeds [least..greatest]:", runs.size());
  for (const Figure& f : kFigures) {
    const Spread s = spread(runs, f);
    std::printf("  %s %.2f [%.2f..%.2f]", f.key, s.mean, s.least, s.greatest);
  }
  std::printf("\n");
}

}  // namespace intent::eval_cli
