#pragma once
// Pedestrian trajectory data sets, read into one shape: positions of ids at stamps.

#include <cstdint>
#include <string>
#include <vector>

#include "eval/trajectory.h"
#include "inference/goal_set.h"

namespace intent::data {

using eval::TrajectorySample;

// Samples sorted by (t_s, id); no id twice at one stamp.
struct TrajectorySet {
  std::string source;  // path it came from
  std::vector<TrajectorySample> samples;
  std::size_t duplicates_dropped = 0;  // repeated (id, t) rows left out (readTrajectoriesCsv dedupe)
};

// ETH/UCY obsmat.txt: whitespace columns [frame id x z y vx vz vy], metres. Frames are turned
// into seconds with seconds_per_frame (ETH seq_eth: 0.4 s per 6 frames; the others: per 10).
TrajectorySet readObsmat(const std::string& path, double seconds_per_frame);

// Social-GAN / Trajectron++ benchmark text (sgan_all_data): whitespace "frame id x y", metres;
// frames are turned into seconds with seconds_per_frame (all five scenes: 0.4 s per 10 frames).
TrajectorySet readSganText(const std::string& path, double seconds_per_frame);

// CSV "t,id,x,y" (seconds, integer id, metres); an optional header line is skipped. An id
// repeated at one stamp is refused naming the repeating line, or with dedupe the first row is
// kept and the others counted in duplicates_dropped.
TrajectorySet readTrajectoriesCsv(const std::string& path, bool dedupe = false);

// ETH/UCY destinations.txt: one "x y" per line, metres. Goals get ids 0.. and radius_m.
std::vector<inference::Goal> readDestinations(const std::string& path, double radius_m);

// CSV "id,x,y,radius" (metres); optional header.
std::vector<inference::Goal> readGoalsCsv(const std::string& path);

// A goals file in the API's form (goals_json.h). Errors name the file and the JSON path of the
// bad value, e.g. "goals.json: /goals/2/radius: must be in [0.05, 10], got 0".
std::vector<inference::Goal> readGoalsJson(const std::string& path);

// By extension: .json or .csv.
std::vector<inference::Goal> readGoals(const std::string& path);

}  // namespace intent::data
