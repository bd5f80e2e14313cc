#pragma once
// A CLEAR MOT result as intent-eval reports it, the same for --gt/--hyp, --pets, --mcap and
// --wildtrack: the JSON keys the tests and scripts read, and the two summary lines.

#include <cstdio>

#include <nlohmann/json.hpp>

#include "metrics/clear_mot.h"

namespace intent::eval_cli {

// Percentages for mota, motp and idf1; threshold_m is the match gate the result was scored with.
inline nlohmann::json clearMotJson(const metrics::ClearMotResult& r, double threshold_m) {
  return {{"mota", 100.0 * r.mota},    {"motp", r.motp},         {"fp", r.false_positives}, {"fn", r.false_negatives},
          {"idsw", r.id_switches},     {"idf1", 100.0 * r.idf1}, {"mt", r.mostly_tracked},  {"ml", r.mostly_lost},
          {"pt", r.partially_tracked}, {"frames", r.frames},     {"gt", r.ground_truth},    {"matches", r.matches},
          {"threshold_m", threshold_m}};
}

inline void printClearMot(const metrics::ClearMotResult& r) {
  std::printf("  MOTA %.1f %%  MOTP %.1f %%  IDF1 %.1f %%\n", 100.0 * r.mota, r.motp, 100.0 * r.idf1);
  std::printf("  FP %zu  FN %zu  ID switches %zu  MT %zu  PT %zu  ML %zu\n", r.false_positives, r.false_negatives,
              r.id_switches, r.mostly_tracked, r.partially_tracked, r.mostly_lost);
}

}  // namespace intent::eval_cli
