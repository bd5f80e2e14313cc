#include "goals_report.h"

#include <cstdio>

namespace intent::eval_cli {

namespace {

using nlohmann::json;

std::string key(double fraction) {
  char k[16];
  std::snprintf(k, sizeof k, "%g", fraction);
  return k;
}

struct Metric {
  const char* name;
  double (*value)(const eval::FractionScores&);
};
const Metric kMetrics[] = {
    {"top1", [](const eval::FractionScores& f) { return f.mean(f.top1); }},
    {"p_true", [](const eval::FractionScores& f) { return f.mean(f.p_true); }},
    {"nll", [](const eval::FractionScores& f) { return f.mean(f.nll); }},
    {"brier", [](const eval::FractionScores& f) { return f.mean(f.brier); }},
    {"ece", [](const eval::FractionScores& f) { return f.ece(); }},
};

json scoresJson(const eval::Scores& s, const std::vector<double>& fractions) {
  json out = json::object();
  for (const Metric& m : kMetrics) {
    json by_fraction = json::object();
    for (std::size_t f = 0; f < fractions.size() && f < s.at.size(); ++f)
      by_fraction[key(fractions[f])] = m.value(s.at[f]);
    out[m.name] = by_fraction;
  }
  json reliability = json::object(), counted = json::object();
  for (std::size_t f = 0; f < fractions.size() && f < s.at.size(); ++f) {
    json bins = json::array();
    for (const auto& b : s.at[f].bins)
      bins.push_back({{"count", b.count},
                      {"confidence", b.count ? b.confidence / static_cast<double>(b.count) : 0.0},
                      {"accuracy", b.count ? b.correct / static_cast<double>(b.count) : 0.0}});
    reliability[key(fractions[f])] = bins;
    counted[key(fractions[f])] = s.at[f].count;
  }
  out["reliability"] = reliability;
  out["trajectories"] = s.at.empty() ? 0 : s.at.front().count;
  out["counted"] = counted;
  return out;
}

}  // namespace

json goalResultJson(const eval::SceneResult& r, const std::vector<double>& fractions) {
  json j;
  j["trajectories"] = r.trajectories;
  j["skipped_far_from_goal"] = r.skipped_far_from_goal;
  j["skipped_short"] = r.skipped_short;
  j["interacting_trajectories"] = r.interacting.empty() ? 0 : r.interacting.back();
  json inter = json::object();
  for (std::size_t f = 0; f < fractions.size() && f < r.interacting.size(); ++f)
    inter[key(fractions[f])] = r.interacting[f];
  j["interacting"]["trajectories"] = inter;
  for (const auto& [name, scores] : r.methods) j["methods"][name] = scoresJson(scores, fractions);
  for (const auto& [name, scores] : r.interacting_methods) j["interacting"][name] = scoresJson(scores, fractions);
  return j;
}

void printGoalTable(const std::string& title, const eval::SceneResult& r, const std::vector<double>& fractions,
                    bool all_metrics) {
  std::string inter;
  for (std::size_t f = 0; f < r.interacting.size(); ++f) inter += (f ? " / " : "") + std::to_string(r.interacting[f]);
  std::printf(
      "%s: %zu trajectories scored (interacting by each fraction: %s; skipped %zu ending > max distance "
      "from any goal, %zu short)\n",
      title.c_str(), r.trajectories, inter.c_str(), r.skipped_far_from_goal, r.skipped_short);
  for (const auto* which : {&r.methods, &r.interacting_methods}) {
    for (const Metric& m : kMetrics) {
      if (!all_metrics && std::string(m.name) != "top1" && std::string(m.name) != "nll") continue;
      std::printf("  %-6s %-12s", m.name, which == &r.methods ? "all" : "interacting");
      for (double f : fractions) std::printf("  at %4.2f", f);
      std::printf("\n");
      for (const auto& [name, s] : *which) {
        std::printf("    %-17s", name.c_str());
        for (std::size_t f = 0; f < fractions.size() && f < s.at.size(); ++f) std::printf("  %7.3f", m.value(s.at[f]));
        std::printf("\n");
      }
    }
  }
}

void writePosteriorsHeader(std::ostream& out) { out << "scene,method,id,fraction,true_goal,interacting,posterior\n"; }

void writePosteriors(std::ostream& out, const std::string& scene, const eval::SceneResult& r,
                     const std::vector<double>& fractions) {
  char number[32];
  for (const auto& [method, trajectories] : r.posteriors)
    for (const eval::TrajectoryPosteriors& t : trajectories)
      for (std::size_t f = 0; f < fractions.size(); ++f) {
        out << scene << ',' << method << ',' << t.id << ',' << fractions[f] << ',' << t.true_goal << ','
            << (t.interacting[f] ? 1 : 0) << ',';
        for (std::size_t g = 0; g < t.posterior[f].size(); ++g) {
          std::snprintf(number, sizeof number, "%.17g", t.posterior[f][g]);
          out << (g > 0 ? ";" : "") << number;
        }
        out << '\n';
      }
}

}  // namespace intent::eval_cli
