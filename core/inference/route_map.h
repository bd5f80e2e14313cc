#pragma once
// Where people walk on their way to each goal, from a site's own history: its walkable layout.
//
// The goals a site learns from its tracks' endpoints often lie a metre or two apart along one
// edge of the floor (the discovered exits of hotel, univ and zara01). From across the scene the
// directions toward two neighbouring exits differ by a few degrees, which no velocity model can
// tell apart; but the people who went to each walked along their own lane. For every cell of a
// grid over the floor and each of 8 headings, the map counts how many earlier tracks passed
// through the cell walking that way (within one heading bin, ±67.5°) and where each of them
// ended. A person here now, walking this way, goes where those people went, as often as they
// did: the share of the tracks, smoothed toward uniform with prior_tracks tracks, is evidence
// GoalInference weighs its belief with (InferenceParams::route_weight).
//
// Counts are of tracks, not of samples, so a map learnt at 2.5 fps means the same at 9 fps.

#include <cstddef>
#include <span>
#include <vector>

#include "inference/goal_set.h"

namespace intent::inference {

struct RouteMapParams {
  double cell_m = 2.0;               // grid spacing, m
  double smoothing_m = 2.0;          // a track counts in every cell within this distance of its steps (a box), m
  double prior_tracks = 2.0;         // weight of the uniform share, in tracks (Laplace smoothing)
  double max_goal_distance_m = 6.0;  // a track counts for the goal nearest its end, within this, m
  double min_step_m = 0.05;          // shorter steps (standing still) say no heading, m
};

// One earlier track: its positions in time order, m.
using RouteTrack = std::vector<Vec2>;

class RouteMap {
 public:
  static constexpr std::size_t kHeadings = 8;

  // One non-zero count: cell (x, y) of the grid, heading bin (0 = +x, counter-clockwise in 45°
  // steps), goal index, and how many tracks.
  struct Count {
    std::size_t x = 0, y = 0, heading = 0, goal = 0;
    double tracks = 0.0;
  };
  struct Grid {
    Vec2 origin{};  // centre of cell (0, 0), m
    std::size_t nx = 0, ny = 0;
  };

  // Learnt from earlier tracks; goal_ids names the goals (in order) for checks where the map is
  // used. A track ending farther than max_goal_distance_m from every goal counts nowhere. Throws
  // std::invalid_argument for no goals, bad parameters or goal_ids of another size.
  RouteMap(std::span<const Goal> goals, std::span<const RouteTrack> tracks, const RouteMapParams& params = {});
  // Stored counts (a params file): throws std::invalid_argument naming what is wrong (a count
  // outside the grid or the goals, negative or non-finite, a grid too large).
  RouteMap(std::vector<int> goal_ids, Grid grid, const RouteMapParams& params, std::span<const Count> counts);

  // An empty map over the goals' bounding box widened by margin_m on every side, for a site that
  // learns as it runs (addTrack).
  static RouteMap overGoals(std::span<const Goal> goals, double margin_m, const RouteMapParams& params = {});

  // The entries (cell and heading, one per goal) a step at p walking in direction `step` adds
  // to, appended to out: every cell within smoothing_m, the step's heading bin and its two
  // neighbours. Nothing outside the grid.
  void entriesOf(Vec2 p, Vec2 step, std::vector<std::size_t>& out) const;
  // One more track that touched `entries` (entriesOf's, repeats allowed; sorted and deduplicated
  // here) and ended at goal index `goal`: each entry counts it once.
  void addTrack(std::vector<std::size_t>& entries, std::size_t goal);

  std::span<const int> goalIds() const { return goal_ids_; }
  const Grid& grid() const { return grid_; }
  const RouteMapParams& params() const { return params_; }
  std::size_t tracksCounted() const { return tracks_counted_; }
  std::vector<Count> counts() const;  // the non-zero ones, in storage order

  // log share of each goal (out, one per goal) for a person at p walking at velocity: uniform
  // when standing (under 0.2 m/s), outside the grid, or where nobody walked that way.
  void logShare(Vec2 p, Vec2 velocity, std::vector<double>& out) const;

 private:
  std::size_t index(std::size_t x, std::size_t y, std::size_t heading) const {
    return ((y * grid_.nx + x) * kHeadings + heading) * goal_ids_.size();
  }

  std::vector<int> goal_ids_;
  Grid grid_;
  RouteMapParams params_;
  std::size_t tracks_counted_ = 0;
  std::vector<double> tracks_;  // per cell, heading and goal
};

}  // namespace intent::inference
