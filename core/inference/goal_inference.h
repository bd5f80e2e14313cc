#pragma once
// Counterfactual goal inference (Bordallo et al., IROS 2015, Algorithm 1): for every observed
// agent, a posterior over candidate goals, updated at each stamp from how well "the velocity it
// would have chosen if g were its goal" explains the velocity it did choose.
//
//   GoalInference inference(goals, params);
//   inference.update(stamp_s, agents);          // everyone observed at this stamp
//   const AgentBelief* b = inference.belief(id); // posterior, most likely goal, ...
//
// Per update and agent j seen at the previous stamp too:
//   v_jg   = the motion model's velocity for j with goal g, from the previous stamp's state,
//            everyone else as observed then (HRVO: one shared neighbourhood for all goals);
//   L_g    = N(v_j observed; v_jg, Sigma_j), Sigma_j fitted from j's track (floored);
//   prior  = (1 - eps) * last posterior + eps / G, eps = 1 - exp(-switch_rate * dt);
//   post   ∝ prior * L_g, in log space.
// New agents start from the configured prior (uniform by default); leaving a goal's radius
// after having entered it (reached it) starts the posterior over. With a route map (routes,
// or learnt as the site runs: learn_from_tracks) the belief is that posterior times the share
// of earlier people who walked here, this way, and went to each goal (route_map.h).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "common/parallel_for.h"
#include "inference/cone_horizon.h"
#include "inference/goal_set.h"
#include "inference/motion_fit.h"
#include "inference/route_map.h"
#include "motion/agent.h"
#include "motion/hrvo_decision.h"

namespace intent::inference {

enum class VelocityModel {
  kCounterfactualHrvo,  // the paper's method
  kConstantVelocity,    // straight toward each goal at the agent's current speed, nobody else
};

enum class CounterfactualMethod {
  kSharedNeighbourhood,  // build j's obstacles once, test every goal against them (default)
  kCopySimulation,       // the paper's literal algorithm: copy the crowd and step it per (j, g)
};

struct InferenceParams {
  VelocityModel model = VelocityModel::kCounterfactualHrvo;
  CounterfactualMethod method = CounterfactualMethod::kSharedNeighbourhood;
  // Hazard rate of a change of mind, per second. 0 reproduces the paper's plain recursion,
  // which can never return to a goal it has ruled out.
  double goal_switch_rate_per_s = 0.1;
  // false: every agent's likelihood uses fixed_velocity_sigma_mps per axis (the paper's 0.5).
  bool fit_velocity_noise = true;
  double fixed_velocity_sigma_mps = 0.5;
  // Robust likelihood: with this probability an observed velocity is one the model does not
  // explain at all (a stop, a glance at a shop window, a tracker jump), drawn from a broad
  // zero-mean-error Gaussian of outlier_sigma_mps per axis around the model's velocity.
  // 0 is the paper's plain Gaussian.
  double outlier_weight = 0.0;
  double outlier_sigma_mps = 1.5;
  // Evidence per second, not per update: each update's log-likelihood is weighted by
  // dt / evidence_time_s, so a 10 Hz feed does not count its (strongly correlated) velocity
  // errors four times as often as a 2.5 Hz one. 0 keeps the paper's weight of 1 per update.
  double evidence_time_s = 0.0;
  // The counterfactual walker's preferred speed: the speed just observed (what constant
  // velocity uses) instead of the track's fitted median.
  bool preferred_speed_from_observed = false;
  // Who the counterfactual walker avoids (0 turns each rule off, the paper's HRVO):
  // companions, neighbours within companion_distance_m whose velocity differs from the
  // walker's by under companion_speed_mps, walk with them, not around them; and a neighbour
  // farther away than both could close in obstacle_horizon_s (at the walker's top speed plus
  // the neighbour's speed) cannot be collided with that soon, so it is no obstacle yet.
  double companion_distance_m = 0.0;
  double companion_speed_mps = 0.4;
  double obstacle_horizon_s = 0.0;
  // A horizon per obstacle (cone_horizon.h): for goal g, a neighbour is an obstacle only when
  // the walker's straight walk toward g would touch it within this many seconds. 0: off.
  double cone_horizon_s = 0.0;
  // The site's walkable layout (route_map.h): where the earlier people who walked here, this
  // way, went. The belief served is the recursion's posterior times that share at the person's
  // current place and heading, raised to route_weight (0 or no map: off). It is not folded into
  // the recursion: the share of one place is one piece of evidence however long the person
  // stays, and counting it every update would weigh a slow walker's lane more than a fast one's.
  // The map's goal ids must be the goals'.
  std::shared_ptr<const RouteMap> routes;
  double route_weight = 0.0;
  // The site learns as it runs: every track, once forgotten (forget_after_s unseen), is counted
  // where it walked (into a route map: `routes`' counts if given, else an empty one over the
  // goals widened by learn_margin_m) and where it went from where it started (the goal
  // transitions, used as prior_from_goal unless that is given). Everything learnt applies to
  // the people seen after it, never to the track itself.
  bool learn_from_tracks = false;
  double learn_margin_m = 20.0;  // m; exits ring a site, so its floor lies within their box
  RouteMapParams learnt_routes;  // the map's grid and smoothing when none is given
  MotionFitParams fit;
  // Fields the track does not determine (radius, neighbour distance and count, uncertainty
  // offset); speed and acceleration limits come from each agent's fit. People react to the few
  // people within a few metres: 5 m and 6 neighbours score within 0.01 of 10 m and 10 on
  // ETH/UCY (docs/inference.md) at about half the cost, which grows with the square of the
  // neighbour count.
  motion::AgentParams agent = [] {
    motion::AgentParams p;
    p.radius_m = 0.25;
    p.neighbour_distance_m = 5.0;
    p.max_neighbours = 6;
    return p;
  }();
  // Where new agents (and agents that reached a goal) start: one weight per goal, in goal
  // order, normalised here; empty means uniform. Zero weights are allowed; all zero is not.
  std::vector<double> initial_prior;
  // Where people go from each goal, from a site's history (goal_prior.h goalTransitions): row h,
  // one weight per goal, normalised here like initial_prior. An agent first seen within
  // prior_from_goal_distance_m of goal h (the nearest), or leaving goal h after reaching it,
  // starts from row h; others from initial_prior. Empty: off (the paper's prior).
  std::vector<std::vector<double>> prior_from_goal;
  // The ids of the goals prior_from_goal's rows and columns are over, in that order, when it
  // was learnt for a named goal set (a site's params file): the goals given must be exactly
  // these, or the constructor refuses them rather than apply rows to the wrong goals. Empty: no
  // check beyond the row count.
  std::vector<int> prior_from_goal_ids;
  double prior_from_goal_distance_m = 6.0;
  // Start over from initial_prior when a person leaves a goal they reached (entered its radius
  // from outside): they are heading somewhere new. Not on entering: that wiped the belief just
  // as the person arrived where it said (the top-1 drop from 0.75 to 0.9 observed).
  bool reset_on_reaching_goal = true;
  // An agent missing from updates keeps its posterior and fit this long; back within it, it
  // resumes (its first update back only re-anchors its state), later it starts over.
  double forget_after_s = 2.0;
  // A goal's log posterior is held at most this many nats below the best goal's, so no
  // posterior is ever exactly 0 in double precision (e^-700 ≈ 1e-304).
  double max_log_posterior_gap = 700.0;
};

struct ObservedAgent {
  std::uint64_t id;
  Vec2 position;  // m
  Vec2 velocity;  // m/s
};

struct AgentBelief {
  std::uint64_t id = 0;
  std::vector<double> posterior;          // over goals(), sums to 1, every entry > 0
  std::size_t most_likely = 0;            // index into goals()
  double expected_time_to_goal_s = 0.0;   // to the most likely goal at the fitted speed
  std::size_t updates = 0;                // likelihood updates since the (re)start
  FittedMotion motion{};                  // fitted from the track so far
  std::vector<Vec2> expected_velocities;  // v_jg of the last update (empty on the first)
};

class GoalInference {
 public:
  // Throws std::invalid_argument for an empty or invalid goal set or bad parameters.
  GoalInference(std::vector<Goal> goals, InferenceParams params = {});

  // Everyone observed at stamp_s. Stamps must increase; ids must be unique and values finite
  // (std::invalid_argument otherwise, and the state is left as it was). Agents missing from
  // updates for longer than params.forget_after_s are forgotten.
  void update(double stamp_s, std::span<const ObservedAgent> agents);
  // The same, each agent's counterfactuals and posterior on the executor's workers (they only
  // read the previous update): the result is the same whatever the worker count.
  void update(double stamp_s, std::span<const ObservedAgent> agents, ParallelFor& executor);

  std::span<const Goal> goals() const { return goals_; }
  const InferenceParams& params() const { return params_; }
  // nullptr for an agent not in the last update.
  const AgentBelief* belief(std::uint64_t id) const;
  // In the order of the last update's agents.
  std::span<const AgentBelief> beliefs() const { return beliefs_; }
  // The last update's agents as the motion model sees them (fitted parameters, most likely
  // goals): the start state for predictions.
  std::span<const motion::AgentState> modelAgents() const { return snapshot_.agents; }
  double lastStamp() const { return last_stamp_; }

 private:
  struct Track {
    MotionFit fit;
    FittedMotion fitted{};  // fit.estimate() as of the last sample added
    std::vector<double> log_posterior;
    bool inside_goal = false;
    bool reached_goal = false;  // entered a goal's radius from outside and not left it since
    std::size_t updates = 0;
    double last_seen_s = 0.0;
    std::size_t reached_index = 0;  // which goal, when reached_goal
    // With learn_from_tracks: where it was first seen and the route map entries it walked through.
    Vec2 first_position{};
    Vec2 last_position{};
    std::vector<std::size_t> route_entries;
    std::size_t route_entries_distinct = 0;  // its size when last deduplicated
  };
  struct Snapshot {
    std::vector<std::uint64_t> ids;
    std::vector<motion::AgentState> agents;  // params from each agent's fit
    std::vector<Vec2> preferred;             // observed velocities
    std::unordered_map<std::uint64_t, std::size_t> index;
    motion::KdTree tree;  // over agents' positions
  };

  // One worker's buffers for the counterfactual decisions.
  struct WorkerScratch {
    motion::DecisionScratch decision;
    std::vector<motion::Decision> decisions;
    // The walker's relevant neighbours (companion and horizon rules), rebuilt per agent.
    std::vector<motion::NeighbourHit> hits;
    std::vector<motion::AgentState> local_agents;
    std::vector<Vec2> local_preferred, local_positions;
    HorizonScratch horizon;
    std::vector<double> route_share, log_belief;  // RouteMap::logShare's answer; the belief before normalising
  };
  // One observed agent of an update: its track (taken out of tracks_), then its new belief.
  struct AgentUpdate {
    Track track;
    bool in_last_update = false;
    std::size_t previous_index = 0;  // into snapshot_, when in_last_update
    AgentBelief belief;
    motion::AgentState state;
  };

  void validate(double stamp_s, std::span<const ObservedAgent> agents) const;
  void updateAgent(const ObservedAgent& a, AgentUpdate& u, double stamp_s, double dt_s, WorkerScratch& scratch) const;
  void expectedVelocities(const Snapshot& previous, std::size_t k, const ObservedAgent& now, double dt_s,
                          std::vector<Vec2>& out, WorkerScratch& scratch) const;
  // expectedVelocities' HRVO decisions among k's relevant neighbours only, into scratch.decisions.
  void decideAmongRelevant(const Snapshot& previous, std::size_t k, double dt_s, WorkerScratch& scratch) const;
  void updatePosterior(Track& track, std::span<const Vec2> expected, Vec2 observed, const FittedMotion& fit,
                       double dt_s) const;
  bool insideAnyGoal(Vec2 p) const;
  // The first goal whose radius holds p; goals_.size() for none.
  std::size_t insideGoal(Vec2 p) const;
  // The log prior a new agent first seen at first_position starts from.
  const std::vector<double>& startingPrior(Vec2 first_position) const;
  motion::AgentState modelState(Vec2 position, Vec2 velocity, const FittedMotion& fit) const;

  // learn_from_tracks: count a forgotten track into the learnt map and transitions.
  void learnTrack(Track& track);
  void rebuildTransitionPrior();
  const RouteMap* routes() const { return learnt_routes_ ? &*learnt_routes_ : params_.routes.get(); }

  std::vector<Goal> goals_;
  std::vector<Vec2> goal_positions_;
  std::optional<RouteMap> learnt_routes_;                // learn_from_tracks: the map being learnt (owned, so a
                                                         // copy of the inference learns on its own)
  std::vector<std::vector<double>> learnt_transitions_;  // learn_from_tracks, no prior given: counts
  std::vector<double> log_initial_;                      // log of the normalised initial prior, floored
  std::vector<std::vector<double>> log_from_goal_;       // the same of each prior_from_goal row
  InferenceParams params_;
  double last_stamp_ = 0.0;
  bool started_ = false;
  std::unordered_map<std::uint64_t, Track> tracks_;
  Snapshot snapshot_;
  std::vector<AgentBelief> beliefs_;
  std::unordered_map<std::uint64_t, std::size_t> belief_index_;
  std::vector<WorkerScratch> scratch_;  // one per worker
};

}  // namespace intent::inference
