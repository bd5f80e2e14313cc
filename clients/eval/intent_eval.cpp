// intent-eval: offline evaluations on recorded data.
//   intent-eval goals --data DIR [--json]                 ETH/UCY scenes under DIR (eth_ucy/)
//   intent-eval goals --trajectories F.csv (--goals G.csv | --discover-goals) [--json]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "data/data_file_error.h"
#include "data/mot_files.h"
#include "metrics/clear_mot.h"
#include "data/trajectories.h"
#include "eval/goal_evaluation.h"
#include "inference/goal_discovery.h"

namespace {

using intent::eval::SceneResult;
using nlohmann::json;

constexpr const char* kUsage =
    "usage: intent-eval tracking --gt GT.txt --hyp HYP.txt [--threshold M] [--json]\n"
    "       intent-eval goals --data DIR [--json] [--max-goal-distance M]\n"
    "       intent-eval goals --trajectories FILE.csv (--goals FILE.csv | --discover-goals) [--json]\n"
    "  --data DIR           the ETH/UCY folder (../shared/data/eth_ucy): scenes eth, hotel,\n"
    "                       zara01, zara02\n"
    "  --trajectories F     CSV t,id,x,y (seconds, metres)\n"
    "  --goals F            CSV id,x,y,radius (metres), or JSON {\"goals\": [{\"id\", \"x\", \"y\", \"radius\"}]}\n"
    "  --discover-goals     goals from track endpoints of the first half; score the second half\n"
    "  --max-goal-distance  skip trajectories ending farther than this from every goal (default 6 m)\n"
    "  --json               one JSON object instead of tables\n"
    "tracking: CLEAR MOT of two MOTChallenge 3D files (frame,id,bb_left,bb_top,bb_width,\n"
    "  bb_height,conf,x,y,z; x y in metres), ground-plane distance gate --threshold (default 1 m)\n";

[[noreturn]] void usageError(const std::string& problem) {
  std::fprintf(stderr, "intent-eval: %s\n%s", problem.c_str(), kUsage);
  std::exit(2);
}

struct Scene {
  std::string name;
  std::string goal_source;  // what the goals are and why
  std::vector<intent::eval::TrajectorySample> samples;
  std::vector<intent::inference::Goal> goals;
  std::vector<std::uint64_t> scored;
};

Scene withDiscoveredGoals(std::string name, std::vector<intent::eval::TrajectorySample> samples,
                          std::string why) {
  const auto split = intent::eval::splitForDiscovery(samples);
  Scene s{std::move(name), std::move(why), std::move(samples),
          intent::inference::discoverGoals(split.endpoints), split.evaluate};
  s.goal_source += " (" + std::to_string(s.goals.size()) + " goals from the endpoints of the first half; the second half is scored)";
  return s;
}

Scene withListedGoals(std::string name, std::vector<intent::eval::TrajectorySample> samples,
                      std::vector<intent::inference::Goal> goals, std::string why) {
  auto ids = intent::eval::allIds(samples);
  return {std::move(name), std::move(why), std::move(samples), std::move(goals), std::move(ids)};
}

std::vector<Scene> ethUcyScenes(const std::filesystem::path& dir) {
  namespace d = intent::data;
  const auto obsmat = [&](const char* sub, double s_per_frame) {
    return d::readObsmat((dir / sub / "obsmat.txt").string(), s_per_frame).samples;
  };
  const auto destinations = [&](const char* sub) {
    return d::readDestinations((dir / sub / "destinations.txt").string(), 1.0);
  };
  std::vector<Scene> scenes;
  // 2.5 annotated frames per second: 0.4 s per 6 frames in seq_eth, per 10 in the others.
  scenes.push_back(withListedGoals("eth", obsmat("ewap/seq_eth", 0.4 / 6.0), destinations("ewap/seq_eth"),
                                   "destinations.txt (4 points)"));
  scenes.push_back(withDiscoveredGoals(
      "hotel", obsmat("ewap/seq_hotel", 0.4 / 10.0),
      "discovered: destinations.txt lists two points 1e5 m away and a sampled line, not goals"));
  scenes.push_back(withDiscoveredGoals(
      "zara01", obsmat("ucy_zara01", 0.4 / 10.0),
      "discovered: destinations.txt is in zara02's frame (track ends cluster 15 m from it)"));
  scenes.push_back(withListedGoals("zara02", obsmat("ucy_zara02", 0.4 / 10.0), destinations("ucy_zara02"),
                                   "destinations.txt (4 points)"));
  return scenes;
}

json scoresJson(const intent::eval::Scores& s, const std::vector<double>& fractions) {
  json top1 = json::object(), p_true = json::object();
  for (std::size_t f = 0; f < fractions.size(); ++f) {
    char key[16];
    std::snprintf(key, sizeof key, "%g", fractions[f]);
    top1[key] = s.top1.empty() ? 0.0 : s.top1[f];
    p_true[key] = s.p_true.empty() ? 0.0 : s.p_true[f];
  }
  return {{"top1", top1}, {"p_true", p_true}, {"trajectories", s.trajectories}};
}

json resultJson(const SceneResult& r, const std::vector<double>& fractions) {
  json j;
  j["trajectories"] = r.trajectories;
  j["skipped_far_from_goal"] = r.skipped_far_from_goal;
  j["skipped_short"] = r.skipped_short;
  j["interacting_trajectories"] = r.interacting;
  for (const auto& [name, scores] : r.methods) j["methods"][name] = scoresJson(scores, fractions);
  for (const auto& [name, scores] : r.interacting_methods)
    j["interacting"][name] = scoresJson(scores, fractions);
  return j;
}

void printTable(const std::string& title, const SceneResult& r, const std::vector<double>& fractions) {
  std::printf("%s: %zu trajectories scored (%zu interacting; skipped %zu ending > max distance from any goal, %zu short)\n",
              title.c_str(), r.trajectories, r.interacting, r.skipped_far_from_goal, r.skipped_short);
  for (const auto* which : {&r.methods, &r.interacting_methods}) {
    std::printf("  %-28s", which == &r.methods ? "top-1 / p(true), all" : "top-1 / p(true), interacting");
    for (double f : fractions) std::printf("   at %4.2f     ", f);
    std::printf("\n");
    for (const auto& [name, s] : *which) {
      std::printf("    %-26s", name.c_str());
      for (std::size_t f = 0; f < fractions.size(); ++f)
        std::printf("   %5.3f / %5.3f", s.top1.empty() ? 0.0 : s.top1[f], s.p_true.empty() ? 0.0 : s.p_true[f]);
      std::printf("\n");
    }
  }
}

int runGoals(int argc, char** argv) {
  std::optional<std::string> data_dir, trajectories, goals_csv;
  bool discover = false, as_json = false;
  intent::eval::GoalEvalParams params;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usageError(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--data") data_dir = value();
    else if (arg == "--trajectories") trajectories = value();
    else if (arg == "--goals") goals_csv = value();
    else if (arg == "--discover-goals") discover = true;
    else if (arg == "--json") as_json = true;
    else if (arg == "--max-goal-distance") {
      const std::string v = value();
      char* end = nullptr;
      params.max_goal_distance_m = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(params.max_goal_distance_m > 0.0))
        usageError("--max-goal-distance needs a positive number of metres, got '" + v + "'");
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else usageError("unknown argument '" + arg + "'");
  }
  if (data_dir.has_value() == trajectories.has_value()) usageError("give exactly one of --data or --trajectories");
  if (trajectories && goals_csv.has_value() == discover) usageError("with --trajectories give exactly one of --goals or --discover-goals");
  if (data_dir && (goals_csv || discover)) usageError("--goals and --discover-goals go with --trajectories");

  std::vector<Scene> scenes;
  try {
    if (data_dir) {
      if (!std::filesystem::is_directory(*data_dir)) usageError("no such folder: " + *data_dir);
      scenes = ethUcyScenes(*data_dir);
    } else {
      auto samples = intent::data::readTrajectoriesCsv(*trajectories).samples;
      const std::string name = std::filesystem::path(*trajectories).stem().string();
      scenes.push_back(discover ? withDiscoveredGoals(name, std::move(samples), "discovered")
                                : withListedGoals(name, std::move(samples), intent::data::readGoals(*goals_csv),
                                                  "from " + *goals_csv));
    }
  } catch (const intent::data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  }

  const auto started = std::chrono::steady_clock::now();
  const auto methods = intent::eval::standardMethods();
  std::vector<SceneResult> results;
  json out;
  for (const Scene& scene : scenes) {
    if (scene.goals.empty()) {
      std::fprintf(stderr, "intent-eval: %s: no goals\n", scene.name.c_str());
      return 1;
    }
    results.push_back(intent::eval::evaluateGoals(scene.samples, scene.goals, scene.scored, methods, params));
    out["scenes"][scene.name] = resultJson(results.back(), params.observed_fractions);
    out["scenes"][scene.name]["goals"] = scene.goal_source;
  }
  const SceneResult total = intent::eval::pool(results);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const json overall = resultJson(total, params.observed_fractions);
  for (const auto& [k, v] : overall.items()) out[k] = v;
  out["seconds"] = seconds;

  if (as_json) {
    std::cout << out.dump() << "\n";
    return 0;
  }
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    printTable(scenes[s].name, results[s], params.observed_fractions);
    std::printf("  goals: %s\n\n", scenes[s].goal_source.c_str());
  }
  printTable("all scenes", total, params.observed_fractions);
  std::printf("(%.1f s)\n", seconds);
  return 0;
}

int runTracking(int argc, char** argv) {
  std::optional<std::string> gt, hyp;
  bool as_json = false;
  intent::metrics::ClearMotParams params;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usageError(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--gt") gt = value();
    else if (arg == "--hyp") hyp = value();
    else if (arg == "--json") as_json = true;
    else if (arg == "--threshold") {
      const std::string v = value();
      char* end = nullptr;
      params.threshold_m = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(params.threshold_m > 0.0))
        usageError("--threshold needs a positive number of metres, got '" + v + "'");
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else usageError("unknown argument '" + arg + "'");
  }
  if (!gt || !hyp) usageError("tracking needs --gt and --hyp");
  intent::metrics::ClearMotResult r;
  try {
    const auto truth = intent::data::readMot3d(*gt);
    const auto hypotheses = intent::data::readMot3d(*hyp);
    r = intent::metrics::evaluateClearMot(intent::data::alignFrames(truth, *gt, hypotheses, *hyp), params);
  } catch (const intent::data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  }
  if (as_json) {
    const json j{{"mota", 100.0 * r.mota}, {"motp", r.motp}, {"fp", r.false_positives}, {"fn", r.false_negatives},
                 {"idsw", r.id_switches}, {"idf1", 100.0 * r.idf1}, {"mt", r.mostly_tracked},
                 {"ml", r.mostly_lost}, {"pt", r.partially_tracked}, {"frames", r.frames},
                 {"gt", r.ground_truth}, {"matches", r.matches}, {"threshold_m", params.threshold_m}};
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::printf("%zu frames, %zu ground-truth objects, %zu trajectories, gate %.2f m\n", r.frames, r.ground_truth,
              r.truth_trajectories, params.threshold_m);
  std::printf("  MOTA %.1f %%  MOTP %.1f %%  IDF1 %.1f %%\n", 100.0 * r.mota, r.motp, 100.0 * r.idf1);
  std::printf("  FP %zu  FN %zu  ID switches %zu  MT %zu  PT %zu  ML %zu\n", r.false_positives, r.false_negatives,
              r.id_switches, r.mostly_tracked, r.partially_tracked, r.mostly_lost);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) usageError("which evaluation? (tracking or goals)");
  const std::string what = argv[1];
  if (what == "goals") return runGoals(argc, argv);
  if (what == "tracking") return runTracking(argc, argv);
  if (what == "--help" || what == "-h") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  usageError("unknown evaluation '" + what + "'");
}
