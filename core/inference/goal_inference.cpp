#include "inference/goal_inference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include "motion/hrvo_simulator.h"
#include "motion/world_view.h"

namespace intent::inference {

namespace {

// log N(x; mean, cov) for a 2-d Gaussian.
double logGaussian(Vec2 x, Vec2 mean, const Covariance2& cov) {
  const double det_cov = cov.xx * cov.yy - cov.xy * cov.xy;
  const Vec2 d = x - mean;
  // d^T cov^-1 d with the 2x2 inverse written out.
  const double mahalanobis = (cov.yy * d.x * d.x - 2.0 * cov.xy * d.x * d.y + cov.xx * d.y * d.y) / det_cov;
  return -std::log(2.0 * std::numbers::pi) - 0.5 * std::log(det_cov) - 0.5 * mahalanobis;
}

// learn_from_tracks: slower than this a person says no heading (RouteMap::logShare's threshold).
constexpr double kMinLearntSpeedMps = 0.2;
// A track's route entries are deduplicated when they pass this many (a person walking to and fro).
constexpr std::size_t kMaxRouteEntries = 4096;

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// The log of weights (one per goal) normalised, a zero weight held at the floor `gap` nats below
// the best, never at exactly 0; empty weights: uniform. `what` names the weights in an error.
std::vector<double> logPrior(const std::vector<double>& weights, std::size_t n, double gap, const std::string& what) {
  if (weights.empty()) return std::vector<double>(n, -std::log(static_cast<double>(n)));
  if (weights.size() != n)
    throw std::invalid_argument(what + " has " + std::to_string(weights.size()) + " weights for " + std::to_string(n) +
                                " goals");
  double sum = 0.0;
  for (double w : weights) {
    if (!(w >= 0.0) || !std::isfinite(w)) throw std::invalid_argument(what + " weights must be finite and >= 0");
    sum += w;
  }
  if (!(sum > 0.0)) throw std::invalid_argument(what + " weights are all zero");
  std::vector<double> log_prior;
  for (double w : weights) log_prior.push_back(w > 0.0 ? std::log(w / sum) : -gap);
  const double best = *std::max_element(log_prior.begin(), log_prior.end());
  for (double& v : log_prior) v = std::max(v, best - gap);
  return log_prior;
}

std::string idList(const std::vector<int>& ids) {
  std::string out = "[";
  for (std::size_t i = 0; i < ids.size(); ++i) out += (i ? ", " : "") + std::to_string(ids[i]);
  return out + "]";
}

// A transition prior learnt for named goals applies to exactly those goals, in that order.
void checkPriorGoals(const std::vector<Goal>& goals, const std::vector<int>& prior_ids) {
  if (prior_ids.empty()) return;
  std::vector<int> ids;
  for (const Goal& g : goals) ids.push_back(g.id);
  if (ids != prior_ids)
    throw std::invalid_argument("InferenceParams.prior_from_goal is over goals " + idList(prior_ids) +
                                " but the goals are " + idList(ids));
}

// A route map counts tracks per goal index; it applies to the goals it was learnt for only.
void checkRouteGoals(const std::vector<Goal>& goals, const RouteMap& routes) {
  std::vector<int> ids;
  for (const Goal& g : goals) ids.push_back(g.id);
  const std::vector<int> route_ids(routes.goalIds().begin(), routes.goalIds().end());
  if (ids != route_ids)
    throw std::invalid_argument("InferenceParams.routes is over goals " + idList(route_ids) + " but the goals are " +
                                idList(ids));
}

}  // namespace

GoalInference::GoalInference(std::vector<Goal> goals, InferenceParams params)
    : goals_(std::move(goals)), params_(std::move(params)) {
  if (goals_.empty()) throw std::invalid_argument("GoalInference needs at least one goal");
  validateGoals(goals_);
  if (!(params_.goal_switch_rate_per_s >= 0.0))
    throw std::invalid_argument("InferenceParams.goal_switch_rate_per_s must be >= 0");
  if (!(params_.fixed_velocity_sigma_mps > 0.0))
    throw std::invalid_argument("InferenceParams.fixed_velocity_sigma_mps must be > 0");
  if (!(params_.max_log_posterior_gap > 0.0) || params_.max_log_posterior_gap > 700.0)
    throw std::invalid_argument("InferenceParams.max_log_posterior_gap must be in (0, 700]");
  if (!(params_.forget_after_s >= 0.0)) throw std::invalid_argument("InferenceParams.forget_after_s must be >= 0");
  if (!(params_.outlier_weight >= 0.0 && params_.outlier_weight < 1.0))
    throw std::invalid_argument("InferenceParams.outlier_weight must be in [0, 1)");
  if (!(params_.outlier_sigma_mps > 0.0)) throw std::invalid_argument("InferenceParams.outlier_sigma_mps must be > 0");
  if (!(params_.companion_distance_m >= 0.0) || !(params_.companion_speed_mps >= 0.0) ||
      !(params_.obstacle_horizon_s >= 0.0) || !(params_.cone_horizon_s >= 0.0))
    throw std::invalid_argument("InferenceParams: companion and horizon settings must be >= 0");
  if (!(params_.evidence_time_s >= 0.0) || !std::isfinite(params_.evidence_time_s))
    throw std::invalid_argument("InferenceParams.evidence_time_s must be >= 0");
  if (!(params_.fit.velocity_sigma_floor_mps > 0.0))
    throw std::invalid_argument("InferenceParams.fit.velocity_sigma_floor_mps must be > 0");
  for (const Goal& g : goals_) goal_positions_.push_back(g.position);
  const std::size_t n = goals_.size();
  const double gap = params_.max_log_posterior_gap;
  log_initial_ = logPrior(params_.initial_prior, n, gap, "InferenceParams.initial_prior");
  checkPriorGoals(goals_, params_.prior_from_goal_ids);
  if (!(params_.route_weight >= 0.0) || !std::isfinite(params_.route_weight))
    throw std::invalid_argument("InferenceParams.route_weight must be >= 0");
  if (params_.routes) checkRouteGoals(goals_, *params_.routes);
  if (!params_.prior_from_goal.empty() && params_.prior_from_goal.size() != n)
    throw std::invalid_argument("InferenceParams.prior_from_goal needs one row per goal");
  if (!(params_.prior_from_goal_distance_m >= 0.0))
    throw std::invalid_argument("InferenceParams.prior_from_goal_distance_m must be >= 0");
  for (std::size_t h = 0; h < params_.prior_from_goal.size(); ++h)
    log_from_goal_.push_back(
        logPrior(params_.prior_from_goal[h], n, gap, "InferenceParams.prior_from_goal[" + std::to_string(h) + "]"));
  if (params_.learn_from_tracks) {
    learnt_routes_.emplace(params_.routes ? *params_.routes
                                          : RouteMap::overGoals(goals_, params_.learn_margin_m, params_.learnt_routes));
    // Laplace's rule, as goalTransitions: a goal nobody went to yet keeps some weight.
    if (params_.prior_from_goal.empty()) learnt_transitions_.assign(n, std::vector<double>(n, 1.0));
  }
}

void GoalInference::rebuildTransitionPrior() {
  log_from_goal_.clear();
  for (const auto& row : learnt_transitions_)
    log_from_goal_.push_back(logPrior(row, goals_.size(), params_.max_log_posterior_gap, "learnt transitions"));
}

void GoalInference::learnTrack(Track& track) {
  const std::size_t n = goals_.size();
  const std::size_t to = nearestGoal(goals_, track.last_position, learnt_routes_->params().max_goal_distance_m);
  if (to == n) return;
  learnt_routes_->addTrack(track.route_entries, to);
  if (learnt_transitions_.empty()) return;
  const double reach = params_.prior_from_goal_distance_m;
  const std::size_t from = nearestGoal(goals_, track.first_position, reach);
  if (from == n || nearestGoal(goals_, track.last_position, reach) == n) return;
  learnt_transitions_[from][to] += 1.0;
  rebuildTransitionPrior();
}

const AgentBelief* GoalInference::belief(std::uint64_t id) const {
  const auto it = belief_index_.find(id);
  return it == belief_index_.end() ? nullptr : &beliefs_[it->second];
}

void GoalInference::validate(double stamp_s, std::span<const ObservedAgent> agents) const {
  if (!std::isfinite(stamp_s)) throw std::invalid_argument("update: stamp is not finite");
  if (started_ && !(stamp_s > last_stamp_))
    throw std::invalid_argument("update: stamp " + std::to_string(stamp_s) + " s does not follow the last one, " +
                                std::to_string(last_stamp_) + " s");
  std::unordered_set<std::uint64_t> seen;
  for (const ObservedAgent& a : agents) {
    if (!seen.insert(a.id).second)
      throw std::invalid_argument("update: agent id " + std::to_string(a.id) + " appears twice");
    if (!finite(a.position) || !finite(a.velocity))
      throw std::invalid_argument("update: agent " + std::to_string(a.id) + " has a non-finite position or velocity");
  }
}

motion::AgentState GoalInference::modelState(Vec2 position, Vec2 velocity, const FittedMotion& fit) const {
  motion::AgentParams p = params_.agent;
  p.preferred_speed_mps = fit.preferred_speed_mps;
  p.max_speed_mps = fit.max_speed_mps;
  p.max_acceleration_mps2 = fit.max_acceleration_mps2;
  return {position, velocity, position, p};
}

bool GoalInference::insideAnyGoal(Vec2 p) const { return insideGoal(p) < goals_.size(); }

std::size_t GoalInference::insideGoal(Vec2 p) const {
  for (std::size_t g = 0; g < goals_.size(); ++g)
    if (normSq(p - goals_[g].position) <= goals_[g].radius_m * goals_[g].radius_m) return g;
  return goals_.size();
}

const std::vector<double>& GoalInference::startingPrior(Vec2 first_position) const {
  if (log_from_goal_.empty()) return log_initial_;
  const std::size_t h = nearestGoal(goals_, first_position, params_.prior_from_goal_distance_m);
  return h < goals_.size() ? log_from_goal_[h] : log_initial_;
}

void GoalInference::expectedVelocities(const Snapshot& previous, std::size_t k, const ObservedAgent& now, double dt,
                                       std::vector<Vec2>& out, WorkerScratch& scratch) const {
  out.resize(goals_.size());
  const motion::AgentState& self = previous.agents[k];
  if (params_.model == VelocityModel::kConstantVelocity) {
    // The current speed, as a user writing this baseline would.
    const double speed = norm(now.velocity);
    for (std::size_t g = 0; g < goals_.size(); ++g) out[g] = normalized(goal_positions_[g] - self.position) * speed;
    return;
  }
  if (params_.method == CounterfactualMethod::kSharedNeighbourhood) {
    scratch.decisions.resize(goals_.size());
    if (params_.companion_distance_m > 0.0 || params_.obstacle_horizon_s > 0.0 || params_.cone_horizon_s > 0.0) {
      decideAmongRelevant(previous, k, dt, scratch);
    } else {
      const motion::WorldView world{previous.agents, previous.preferred, {}, &previous.tree, dt};
      motion::decideForGoals(world, k, goal_positions_, scratch.decisions, scratch.decision);
    }
    for (std::size_t g = 0; g < goals_.size(); ++g) out[g] = scratch.decisions[g].velocity;
    return;
  }
  // The paper's literal algorithm: a copy of the whole crowd per goal, stepped once. Everyone
  // else heads where they were going (a goal far along their velocity, at their speed), so
  // their preferred velocity is their observed one, as in the shared path.
  for (std::size_t g = 0; g < goals_.size(); ++g) {
    motion::HrvoSimulator copy({dt});
    for (std::size_t i = 0; i < previous.agents.size(); ++i) {
      motion::AgentState a = previous.agents[i];
      if (i == k) {
        a.goal = goal_positions_[g];
      } else {
        a.goal = a.position + previous.preferred[i] * 1e3;
        a.params.preferred_speed_mps = norm(previous.preferred[i]);
      }
      copy.addAgent(a);
    }
    copy.step();
    out[g] = copy.agent(k).velocity;
  }
}

void GoalInference::decideAmongRelevant(const Snapshot& previous, std::size_t k, double dt,
                                        WorkerScratch& scratch) const {
  const motion::AgentState& self = previous.agents[k];
  const Vec2 v_self = previous.preferred[k];
  previous.tree.nearest(self.position, k, self.params.neighbour_distance_m, previous.agents.size(), scratch.hits);
  scratch.local_agents.assign(1, self);
  scratch.local_preferred.assign(1, v_self);
  for (const motion::NeighbourHit& hit : scratch.hits) {
    if (scratch.local_agents.size() > self.params.max_neighbours) break;
    const motion::AgentState& other = previous.agents[hit.index];
    const Vec2 v_other = previous.preferred[hit.index];
    const double distance = std::sqrt(hit.distance_sq);
    if (distance < params_.companion_distance_m && norm(v_other - v_self) < params_.companion_speed_mps) continue;
    const double gap = distance - self.params.radius_m - other.params.radius_m;
    if (params_.obstacle_horizon_s > 0.0 &&
        gap > params_.obstacle_horizon_s * (self.params.max_speed_mps + norm(v_other)))
      continue;
    scratch.local_agents.push_back(other);
    scratch.local_preferred.push_back(v_other);
  }
  if (params_.cone_horizon_s > 0.0) {
    decideWithinHorizon(scratch.local_agents, scratch.local_preferred, goal_positions_, dt, params_.cone_horizon_s,
                        scratch.decisions, scratch.decision, scratch.horizon);
    return;
  }
  motion::positionsOf(scratch.local_agents, scratch.local_positions);
  const motion::KdTree tree(scratch.local_positions);
  const motion::WorldView world{scratch.local_agents, scratch.local_preferred, {}, &tree, dt};
  motion::decideForGoals(world, 0, goal_positions_, scratch.decisions, scratch.decision);
}

void GoalInference::updatePosterior(Track& track, std::span<const Vec2> expected, Vec2 observed,
                                    const FittedMotion& fit, double dt_s) const {
  const std::size_t n = goals_.size();
  const double log_uniform = -std::log(static_cast<double>(n));
  std::vector<double>& lp = track.log_posterior;
  // Goal switching: mix the last posterior with the uniform distribution.
  const double eps = 1.0 - std::exp(-params_.goal_switch_rate_per_s * dt_s);
  if (eps > 0.0) {
    for (std::size_t g = 0; g < n; ++g) lp[g] = std::log((1.0 - eps) * std::exp(lp[g]) + eps * std::exp(log_uniform));
  }
  const double sigma = params_.fixed_velocity_sigma_mps;
  const Covariance2 cov =
      params_.fit_velocity_noise ? fit.velocity_noise : Covariance2{sigma * sigma, 0.0, sigma * sigma};
  const double weight = params_.evidence_time_s > 0.0 ? dt_s / params_.evidence_time_s : 1.0;
  const double w_out = params_.outlier_weight;
  const double s_out = params_.outlier_sigma_mps;
  const Covariance2 wide{cov.xx + s_out * s_out, cov.xy, cov.yy + s_out * s_out};
  for (std::size_t g = 0; g < n; ++g) {
    double ll = logGaussian(observed, expected[g], cov);
    if (w_out > 0.0) {
      // log((1 - w) e^a + w e^b) without underflow.
      const double a = std::log1p(-w_out) + ll, b = std::log(w_out) + logGaussian(observed, expected[g], wide);
      ll = std::max(a, b) + std::log1p(std::exp(-std::abs(a - b)));
    }
    lp[g] += weight * ll;
  }
  // Normalise (log-sum-exp), then hold every goal within the gap of the best.
  const double best = *std::max_element(lp.begin(), lp.end());
  double sum = 0.0;
  for (double v : lp) sum += std::exp(v - best);
  const double log_norm = best + std::log(sum);
  const double floor = best - log_norm - params_.max_log_posterior_gap;
  for (double& v : lp) v = std::max(v - log_norm, floor);
}

void GoalInference::updateAgent(const ObservedAgent& a, AgentUpdate& u, double stamp_s, double dt,
                                WorkerScratch& scratch) const {
  const std::size_t n = goals_.size();
  Track& track = u.track;
  const bool seen_before = !track.log_posterior.empty();
  const FittedMotion fit = track.fitted;  // as of the previous stamp
  AgentBelief& b = u.belief;
  b.id = a.id;
  if (!seen_before) {
    track.log_posterior = startingPrior(a.position);
    track.inside_goal = insideAnyGoal(a.position);
  } else if (u.in_last_update) {
    expectedVelocities(snapshot_, u.previous_index, a, dt, b.expected_velocities, scratch);
    updatePosterior(track, b.expected_velocities, a.velocity, fit, dt);
    ++track.updates;
    // Reaching a goal (entering its radius from outside) says where this person was going;
    // only leaving it again says they are heading somewhere new. Starting over on entry
    // (as before) wiped the belief just as the person arrived at the goal it named.
    const std::size_t inside_index = insideGoal(a.position);
    const bool inside = inside_index < n;
    if (inside && !track.inside_goal) {
      track.reached_goal = true;
      track.reached_index = inside_index;
    }
    if (!inside && track.reached_goal) {
      track.reached_goal = false;
      if (params_.reset_on_reaching_goal) {
        // Leaving goal h: where people who leave h go, when the site knows (prior_from_goal).
        track.log_posterior = log_from_goal_.empty() ? log_initial_ : log_from_goal_[track.reached_index];
        track.updates = 0;
      }
    }
    track.inside_goal = inside;
  }
  if (params_.learn_from_tracks) {
    if (!seen_before) track.first_position = a.position;
    track.last_position = a.position;
    // Where it walks, by its observed heading (not its step, which shrinks with the frame rate).
    if (norm(a.velocity) >= kMinLearntSpeedMps) learnt_routes_->entriesOf(a.position, a.velocity, track.route_entries);
    // Deduplicated when it doubles past the bound, so a long walk costs amortised O(log n) a step.
    if (track.route_entries.size() > std::max(kMaxRouteEntries, 2 * track.route_entries_distinct)) {
      std::sort(track.route_entries.begin(), track.route_entries.end());
      track.route_entries.erase(std::unique(track.route_entries.begin(), track.route_entries.end()),
                                track.route_entries.end());
      track.route_entries_distinct = track.route_entries.size();
    }
  }
  track.fit.add(stamp_s, a.velocity);
  track.last_seen_s = stamp_s;
  track.fitted = track.fit.estimate();
  b.motion = track.fitted;
  b.updates = track.updates;

  // The belief: the recursion's posterior times the route share where the person is now.
  std::vector<double>& log_belief = scratch.log_belief;
  log_belief = track.log_posterior;
  if (routes() && params_.route_weight > 0.0) {
    routes()->logShare(a.position, a.velocity, scratch.route_share);
    for (std::size_t g = 0; g < n; ++g) log_belief[g] += params_.route_weight * scratch.route_share[g];
  }
  const double best = *std::max_element(log_belief.begin(), log_belief.end());
  double sum = 0.0;
  b.posterior.resize(n);
  for (std::size_t g = 0; g < n; ++g) sum += (b.posterior[g] = std::exp(log_belief[g] - best));
  for (double& p : b.posterior) p /= sum;
  b.most_likely =
      static_cast<std::size_t>(std::max_element(b.posterior.begin(), b.posterior.end()) - b.posterior.begin());
  b.expected_time_to_goal_s =
      norm(goal_positions_[b.most_likely] - a.position) / std::max(b.motion.preferred_speed_mps, 1e-3);

  u.state = modelState(a.position, a.velocity, b.motion);
  if (params_.preferred_speed_from_observed) {
    u.state.params.preferred_speed_mps = norm(a.velocity);
    u.state.params.max_speed_mps = std::max(u.state.params.max_speed_mps, u.state.params.preferred_speed_mps);
  }
  u.state.goal = goal_positions_[b.most_likely];
}

void GoalInference::update(double stamp_s, std::span<const ObservedAgent> agents) {
  SerialFor serial;
  update(stamp_s, agents, serial);
}

void GoalInference::update(double stamp_s, std::span<const ObservedAgent> agents, ParallelFor& executor) {
  validate(stamp_s, agents);
  const double dt = started_ ? stamp_s - last_stamp_ : 0.0;

  // Take each agent's track out (ids are unique: validated), then update every agent on its own:
  // each reads only its track and the previous update's snapshot, so the split over workers
  // changes nothing. Past validate() nothing throws but an allocation.
  std::vector<AgentUpdate> work(agents.size());
  std::unordered_map<std::uint64_t, Track> old_tracks = std::move(tracks_);
  tracks_.clear();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const ObservedAgent& a = agents[i];
    auto old = old_tracks.find(a.id);
    AgentUpdate& u = work[i];
    if (old != old_tracks.end()) {
      u.track = std::move(old->second);
      old_tracks.erase(old);
    } else {
      u.track = Track{MotionFit(params_.fit), {}, {}, false, false, 0, 0.0, 0, {}, {}, {}, 0};
      u.track.fitted = u.track.fit.estimate();
    }
    const auto k = snapshot_.index.find(a.id);
    // The counterfactual needs this agent's state at the previous stamp.
    u.in_last_update = !u.track.log_posterior.empty() && k != snapshot_.index.end();
    if (u.in_last_update) u.previous_index = k->second;
  }
  if (scratch_.size() < executor.workerCount()) scratch_.resize(executor.workerCount());
  executor.run(agents.size(), [&](std::size_t worker, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) updateAgent(agents[i], work[i], stamp_s, dt, scratch_[worker]);
  });

  std::unordered_map<std::uint64_t, Track> tracks;
  std::vector<AgentBelief> beliefs;
  beliefs.reserve(agents.size());
  Snapshot next;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const ObservedAgent& a = agents[i];
    next.index.emplace(a.id, next.ids.size());
    next.ids.push_back(a.id);
    next.agents.push_back(work[i].state);
    next.preferred.push_back(a.velocity);
    tracks.emplace(a.id, std::move(work[i].track));
    beliefs.push_back(std::move(work[i].belief));
  }
  // Absent agents are kept for a while; old_tracks now holds only those not seen in this update.
  // Counts are whole numbers of tracks, so the map is the same whatever order they are forgotten in.
  for (auto& [id, track] : old_tracks) {
    if (stamp_s - track.last_seen_s <= params_.forget_after_s) tracks.emplace(id, std::move(track));
    else if (learnt_routes_) learnTrack(track);
  }
  std::vector<Vec2> positions;
  motion::positionsOf(next.agents, positions);
  next.tree = motion::KdTree(positions);

  tracks_ = std::move(tracks);
  snapshot_ = std::move(next);
  beliefs_ = std::move(beliefs);
  belief_index_.clear();
  for (std::size_t i = 0; i < beliefs_.size(); ++i) belief_index_.emplace(beliefs_[i].id, i);
  last_stamp_ = stamp_s;
  started_ = true;
}

}  // namespace intent::inference
