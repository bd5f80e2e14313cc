#pragma once
// A goal evaluation's results as JSON and as tables.

#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/goal_evaluation.h"

namespace intent::eval_cli {

// {trajectories, skipped_*, interacting_trajectories, methods: {m: {top1, p_true, nll, brier,
// ece: {fraction: v}, trajectories, reliability: {fraction: [{count, confidence, accuracy}]}}},
// interacting: {trajectories: {fraction: n}, m: {...}}}
nlohmann::json goalResultJson(const eval::SceneResult& r, const std::vector<double>& fractions);
// Every kept posterior (GoalEvalParams::keep_posteriors) as CSV rows
// scene,method,id,fraction,true_goal,interacting,posterior with the posterior's probabilities in
// goal order separated by ';' (17 significant digits: the table is exact). header() first.
void writePosteriorsHeader(std::ostream& out);
void writePosteriors(std::ostream& out, const std::string& scene, const eval::SceneResult& r,
                     const std::vector<double>& fractions);
void printGoalTable(const std::string& title, const eval::SceneResult& r, const std::vector<double>& fractions,
                    bool all_metrics);

}  // namespace intent::eval_cli
