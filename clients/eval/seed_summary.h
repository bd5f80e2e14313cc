#pragma once
// `intent-eval tracking --pets … --seeds 1,2,3` (or --wildtrack): the same run at several
// particle-filter seeds, each seed's CLEAR MOT and their mean, least and greatest. One seed is
// one draw of the filters: on PETS multi and WILDTRACK the figures move by tenths of a point
// (and IDF1 by points) from seed to seed, which a single figure hides.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "metrics/clear_mot.h"

namespace intent::eval_cli {

struct SeedRun {
  std::uint64_t seed = 1;
  metrics::ClearMotResult result;
};

// "1,2,3": the seeds, in the order given (distinct, at least one); nullopt when the text is not
// a comma-separated list of non-negative integers or names one twice.
std::optional<std::vector<std::uint64_t>> parseSeeds(const std::string& text);

// One JSON object: "runs" (each seed's clearMotJson plus "seed"), and "mean", "min", "max" of
// mota, motp, idf1 (percent), fp, fn, idsw over the seeds.
nlohmann::json seedSummaryJson(const std::vector<SeedRun>& runs, double threshold_m);

// A line per seed, then the mean [least..greatest] line.
void printSeedSummary(const std::vector<SeedRun>& runs);

}  // namespace intent::eval_cli
