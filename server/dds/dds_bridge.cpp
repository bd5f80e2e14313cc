#include "dds/dds_bridge.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ctime>

#include "intent/dds/belief_codec.h"
#include "intent/dds/belief_partition.h"
#include "intent/dds/bounded_string.h"
#include "intent/dds/wall_clock.h"

namespace intent::server {

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

bool siteUsesDds(const SiteConfig& site) {
  for (const auto& c : site.cameras)
    if (c.source == "dds") return true;
  return hasDdsRobot(site);
}

bool hasDdsRobot(const SiteConfig& site) {
  for (const auto& r : site.robots)
    if (r.source == "dds") return true;
  return false;
}

DdsBridge::DdsBridge(PipelineRunner& runner, observability::Log& log, const DdsBridgeParams& params)
    : runner_(runner), log_(log), params_(params) {
  for (const auto fault : {tracking::BeliefFault::kVersion, tracking::BeliefFault::kTooManyComponents,
                           tracking::BeliefFault::kNonFinite, tracking::BeliefFault::kWeight,
                           tracking::BeliefFault::kCovariance, tracking::BeliefFault::kOutOfRange})
    rejected_[tracking::faultName(fault)];
  const SiteConfig& site = runner_.site();
  for (std::size_t i = 0; i < site.cameras.size(); ++i)
    if (site.cameras[i].source == "dds") dds_cameras_[site.cameras[i].id] = i;

  participant_ = dds::createParticipant(site.dds_enclave);
  for (const auto& [camera, index] : dds_cameras_)
    beliefs_.push_back({camera, index,
                        std::make_unique<dds::Reader<intent_dds_Belief>>(participant_, &intent_dds_Belief_desc, "intent/beliefs",
                                                                         dds::QosKind::kBeliefs, dds::beliefPartition(camera))});
  for (const auto& r : site.robots) {
    if (r.source != "dds") continue;  // the demo world's: the API reads them from the snapshot
    Robot robot;
    robot.config = r;
    robot.commands = std::make_unique<dds::Writer<geometry_msgs_msg_dds__Twist_>>(
        participant_, &geometry_msgs_msg_dds__Twist__desc, "rt/" + r.id + "/cmd_vel", dds::QosKind::kCommands);
    robot.poses = std::make_unique<dds::Reader<geometry_msgs_msg_dds__PoseWithCovarianceStamped_>>(
        participant_, &geometry_msgs_msg_dds__PoseWithCovarianceStamped__desc, "rt/" + r.id + "/amcl_pose",
        dds::QosKind::kPoses);
    robot.observed = std::make_unique<dds::Reader<geometry_msgs_msg_dds__Twist_>>(
        participant_, &geometry_msgs_msg_dds__Twist__desc, "rt/" + r.id + "/cmd_vel", dds::QosKind::kCommands);
    robots_.emplace(r.id, std::move(robot));
  }
  if (!robots_.empty()) {
    failover_ = std::make_unique<Failover>(participant_, site.name, params_.failover, log_);
    plans_ = std::make_unique<RobotPlans>(participant_, failover_->self());
    goals_share_ = std::make_unique<SiteGoalsShare>(participant_, site.name, failover_->self(), site.floor);
  }
}

DdsBridge::~DdsBridge() { stop(); }

void DdsBridge::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
}

void DdsBridge::stop() {
  if (running_.exchange(false) && thread_.joinable()) thread_.join();
  const double stamp = latestStamp();
  std::lock_guard lock(mutex_);
  // A standby that does not drive says nothing: the robots are the driver's.
  if (failover_ && !failover_->driving()) return;
  for (auto& [id, r] : robots_) {
    r.plan = planning::GoalPlan::stop();
    send(r, {}, stamp);  // a clean shutdown stops the robots at once (a crash leaves it to their watchdogs)
  }
}

double DdsBridge::latestStamp() const {
  const auto s = runner_.latest();
  return s ? s->stamp_s : 0.0;
}

void DdsBridge::run() {
  // Woken by data on any reader (a waitset on DATA_AVAILABLE), not by polling, so a belief
  // reaches the pipeline's queue as soon as Cyclone has it; the timeout is the next command.
  dds::Entity waitset(dds_create_waitset(participant_.get()));
  const auto attach = [&](dds_entity_t reader) {
    dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS);
    dds_waitset_attach(waitset.get(), reader, reader);
  };
  for (const auto& b : beliefs_) attach(b.reader->handle());
  for (auto& [id, r] : robots_) attach(r.poses->handle());
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / params_.command_hz));
  // Bounds how long stop() waits for this thread.
  const auto max_wait = std::chrono::milliseconds(50);
  auto next_command = Clock::now();
  while (running_.load()) {
    try {
      takeBeliefs();
      takePoses();
      if (Clock::now() >= next_command) {
        next_command += period;
        if (Clock::now() - next_command > std::chrono::seconds(1)) next_command = Clock::now();
        publishCommands();
      }
    } catch (const std::exception& e) {
      log_.error(std::string("dds bridge: ") + e.what());
    }
    const auto wait = std::min<Clock::duration>(max_wait, std::max<Clock::duration>(next_command - Clock::now(), {}));
    dds_waitset_wait(waitset.get(), nullptr, 0, std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count());
    // A flood must not starve the commands: at most one batch per reader per wake-up, and
    // the waitset returns at once while data is pending, so the loop stays bounded per pass.
  }
}

void DdsBridge::takeBeliefs() {
  // Bounded per wake-up (kMaxBeliefBatches of kMaxBatch per camera), and the pipeline's queue is
  // bounded: a flood costs dropped beliefs, never memory or the commands' schedule.
  constexpr int kMaxBeliefBatches = 16;
  for (const auto& from : beliefs_)
    for (int batch = 0; batch < kMaxBeliefBatches; ++batch)
      if (takeBeliefBatch(from) < dds::Reader<intent_dds_Belief>::kMaxBatch) break;
}

std::size_t DdsBridge::takeBeliefBatch(const CameraBeliefs& from) {
  return from.reader->take([&](const intent_dds_Belief& m, std::int64_t) {
    beliefs_received_.fetch_add(1, std::memory_order_relaxed);
    const std::string named = dds::fromBounded(m.camera);  // a hostile peer's need not be terminated
    if (named != from.camera) {
      // Whoever may write in this camera's partition (with DDS Security: only its identity)
      // speaks for this camera only.
      (dds_cameras_.count(named) != 0 ? beliefs_camera_mismatch_ : beliefs_unknown_camera_)
          .fetch_add(1, std::memory_order_relaxed);
      return;
    }
    tracking::Belief belief;
    const auto fault = dds::fromWire(m, params_.belief_limits, belief);
    if (fault != tracking::BeliefFault::kNone) {
      rejected_.at(tracking::faultName(fault)).fetch_add(1, std::memory_order_relaxed);
      return;
    }
    if (m.sent_ns > 0) {
      const double ms = static_cast<double>(dds::realtimeNs() - m.sent_ns) / 1e6;
      if (ms >= 0.0) belief_latency_.add(ms);
    }
    const std::size_t index = from.index;
    const auto counts = pipeline_counts_;
    // An arrival: the pipeline ticks for it at once, so its tracks are published without waiting for the clock.
    const bool queued = runner_.postArrival([index, counts, b = std::move(belief)](Pipeline& p) {
      (p.receiveBelief(index, b) ? counts->fused : counts->over_tick_limit).fetch_add(1, std::memory_order_relaxed);
    });
    if (!queued) beliefs_queue_full_.fetch_add(1, std::memory_order_relaxed);
  });
}

void DdsBridge::takePoses() {
  std::lock_guard lock(mutex_);
  for (auto& [id, r] : robots_) {
    r.poses->take([&](const geometry_msgs_msg_dds__PoseWithCovarianceStamped_& m, std::int64_t) {
      const Vec2 p{m.pose.pose.position.x, m.pose.pose.position.y};
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > 1e4 || std::abs(p.y) > 1e4) return;
      poses_received_.fetch_add(1, std::memory_order_relaxed);
      r.position = p;
      r.pose_at = Clock::now();
      runner_.postWork([name = id, p, v = r.command](Pipeline& pipeline) { pipeline.setRobotPose(name, p, v); });
    });
  }
}

void DdsBridge::send(Robot& r, Vec2 velocity, double planned_at_s) {
  geometry_msgs_msg_dds__Twist_ t{};
  t.linear.x = velocity.x;
  t.linear.y = velocity.y;
  r.command = velocity;
  if (r.commands->write(t)) commands_sent_.fetch_add(1, std::memory_order_relaxed);
  if (sink_) sink_({r.config.id, "dds", planned_at_s, r.position, velocity, r.plan.kindName(), r.plan.current()});
}

void DdsBridge::publishCommands() {
  const SnapshotPtr snapshot = runner_.latest();
  const double planned_at = snapshot ? snapshot->stamp_s : 0.0;
  const SiteConfig& site = runner_.site();
  const auto& walls = site.walls;  // the floor's boundary included (parseSite adds it)
  planning::PlannerParams pp;
  pp.dt_s = 1.0 / params_.command_hz;
  pp.prediction_step_s = site.params.prediction_step_s;
  std::lock_guard lock(mutex_);
  const auto now = Clock::now();
  if (failover_) failover_->beat(now);
  const bool driving = !failover_ || failover_->driving();
  if (driving && !was_driving_) {
    // Taking over (or starting): everything shared is published again from this server's writer,
    // whose transient-local history is what a server started later (a primary coming back)
    // takes before it drives.
    for (auto& [id, r] : robots_) r.shared.reset();
    shared_goals_.reset();
  }
  was_driving_ = driving;
  if (!driving) followDriver();
  for (auto& [id, r] : robots_) {
    const bool fresh =
        r.position && std::chrono::duration<double>(now - r.pose_at).count() <= site.params.camera_stale_after_s;
    planning::RobotLimits limits;
    limits.radius_m = r.config.radius_m;
    limits.max_speed_mps = r.config.speed_mps;
    limits.preferred_speed_mps = r.config.speed_mps;
    limits.max_acceleration_mps2 = params_.robot_acceleration_mps2;
    if (fresh) r.floor = planning::checkFloor(*r.position, limits.radius_m, site.floor, walls);
    if (!driving) continue;  // the driver moves its cycles on and shares them
    if (fresh) r.plan.advance(*r.position, limits.goal_radius_m + 0.05);
    const auto goal = r.plan.current();
    if (!fresh || !goal) {
      send(r, {}, planned_at);
      continue;
    }
    std::vector<planning::PlannedAgent> others;
    if (snapshot)
      for (const auto& a : snapshot->agents) {
        if (a.id == id) continue;
        others.push_back({a.position, a.velocity, a.predicted_path, a.robot ? 0.3 : pp.person_radius_m});
      }
    // On or beyond the floor's edge, or inside a wall's clearance: steered back, never further out.
    const auto cmd = planning::planOnFloor({*r.position, r.command}, *goal, others, site.floor, walls, limits, pp);
    r.floor = cmd.check;
    send(r, cmd.command.velocity, planned_at);
  }
  if (driving) sharePlans();
  if (goals_share_) shareGoals(snapshot.get(), driving);
}

void DdsBridge::shareGoals(const Snapshot* snapshot, bool driving) {
  if (!driving) {
    goals_share_->take([&](std::vector<inference::Goal> goals) {
      shared_goals_ = goals;
      runner_.setGoals(std::move(goals));
      log_.info("goal set taken from the driving server");
    });
    return;
  }
  const auto& goals = snapshot ? snapshot->goals : runner_.site().goals;
  if (shared_goals_ && sameGoals(*shared_goals_, goals)) return;
  if (goals_share_->publish(goals)) shared_goals_ = goals;
}

void DdsBridge::followDriver() {
  plans_->take([&](const std::string& robot, planning::GoalPlan plan) {
    const auto r = robots_.find(robot);
    if (r == robots_.end()) return;
    r->second.plan = plan;
    r->second.shared = std::move(plan);  // the driver has it: nothing to publish when taking over
  });
  for (auto& [id, r] : robots_)
    r.observed->take([&](const geometry_msgs_msg_dds__Twist_& m, std::int64_t) {
      if (std::isfinite(m.linear.x) && std::isfinite(m.linear.y)) r.command = {m.linear.x, m.linear.y};
    });
}

void DdsBridge::sharePlans() {
  for (auto& [id, r] : robots_) {
    r.observed->take([](const geometry_msgs_msg_dds__Twist_&, std::int64_t) {});  // its own: drained
    if (r.shared && *r.shared == r.plan) continue;
    if (plans_->publish(id, r.plan)) r.shared = r.plan;
  }
}

RobotStatus DdsBridge::status(const Robot& r) const {
  RobotStatus s;
  s.id = r.config.id;
  s.source = "dds";
  s.position = r.position;
  s.velocity = r.command;
  s.command = r.command;
  s.plan = r.plan.kindName();
  s.goal = r.plan.current();
  if (r.position) {
    s.pose_age_s = std::chrono::duration<double>(Clock::now() - r.pose_at).count();
    s.connected = *s.pose_age_s <= runner_.site().params.camera_stale_after_s;
    s.floor_place = planning::floorPlaceName(r.floor.place);
    s.floor_reason = r.floor.reason;
  }
  return s;
}

std::string DdsBridge::commandRefusal() const {
  if (!failover_) return {};
  const auto f = failover_->status();
  // Refused only where another server drives: this one, still starting, drives them soon.
  if (f.driving || f.driver.empty() || f.driver == f.self) return {};
  return "this intentd is the " + f.role + " and does not drive the robots now" +
         (f.driver.empty() ? std::string() : " (" + f.driver + " does)") +
         ": send goals to the server that drives (GET /v1/health, failover)";
}

std::optional<FailoverStatus> DdsBridge::failover() const {
  if (!failover_) return std::nullopt;
  return failover_->status();
}

std::vector<RobotStatus> DdsBridge::robots() const {
  std::vector<RobotStatus> out;
  std::lock_guard lock(mutex_);
  for (const auto& [id, r] : robots_) out.push_back(status(r));
  return out;
}

bool DdsBridge::setPlan(const std::string& id, planning::GoalPlan plan) {
  std::lock_guard lock(mutex_);
  const auto r = robots_.find(id);
  if (r == robots_.end()) return false;
  r->second.plan = std::move(plan);
  return true;
}

bool DdsBridge::stop(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto r = robots_.find(id);
  if (r == robots_.end()) return false;
  r->second.plan = planning::GoalPlan::stop();
  send(r->second, {}, latestStamp());
  return true;
}

void DdsBridge::writeMetrics(std::ostream& out) const {
  out << "# HELP intent_dds_beliefs_received_total Beliefs taken from DDS topic intent/beliefs.\n"
         "# TYPE intent_dds_beliefs_received_total counter\n"
      << "intent_dds_beliefs_received_total " << beliefs_received_.load() << "\n"
      << "# HELP intent_dds_beliefs_fused_total Beliefs that passed the checks and went to fusion.\n"
         "# TYPE intent_dds_beliefs_fused_total counter\n"
      << "intent_dds_beliefs_fused_total " << pipeline_counts_->fused.load() << "\n"
      << "# HELP intent_dds_beliefs_rejected_total Beliefs dropped by validation, by reason.\n"
         "# TYPE intent_dds_beliefs_rejected_total counter\n";
  for (const auto& [reason, n] : rejected_)
    out << "intent_dds_beliefs_rejected_total{reason=\"" << reason << "\"} " << n.load() << "\n";
  out << "intent_dds_beliefs_rejected_total{reason=\"unknown_camera\"} " << beliefs_unknown_camera_.load() << "\n"
      << "intent_dds_beliefs_rejected_total{reason=\"camera_mismatch\"} " << beliefs_camera_mismatch_.load() << "\n"
      << "intent_dds_beliefs_rejected_total{reason=\"queue_full\"} " << beliefs_queue_full_.load() << "\n"
      << "intent_dds_beliefs_rejected_total{reason=\"tick_limit\"} " << pipeline_counts_->over_tick_limit.load() << "\n"
      << "# HELP intent_dds_robot_poses_received_total Robot poses taken from rt/<robot>/amcl_pose.\n"
         "# TYPE intent_dds_robot_poses_received_total counter\n"
      << "intent_dds_robot_poses_received_total " << poses_received_.load() << "\n"
      << "# HELP intent_dds_commands_sent_total Twist commands written to rt/<robot>/cmd_vel.\n"
         "# TYPE intent_dds_commands_sent_total counter\n"
      << "intent_dds_commands_sent_total " << commands_sent_.load() << "\n";
  if (failover_) {
    const auto f = failover_->status();
    out << "# HELP intent_failover_driving 1 while this server drives the robots (hot standby).\n"
           "# TYPE intent_failover_driving gauge\n"
        << "intent_failover_driving " << (f.driving ? 1 : 0) << "\n"
        << "# HELP intent_failover_takeovers_total Times this server started driving after another had.\n"
           "# TYPE intent_failover_takeovers_total counter\n"
        << "intent_failover_takeovers_total " << f.takeovers << "\n"
        << "# HELP intent_dds_plans_rejected_total Samples on intent/robot_plans that were not a plan.\n"
           "# TYPE intent_dds_plans_rejected_total counter\n"
        << "intent_dds_plans_rejected_total " << plans_->rejected() << "\n"
        << "# HELP intent_dds_goals_rejected_total Samples on intent/site_goals that were not a goal set of this "
           "site's floor.\n# TYPE intent_dds_goals_rejected_total counter\n"
        << "intent_dds_goals_rejected_total " << goals_share_->rejected() << "\n";
  }
  out << "# HELP intent_dds_belief_latency_ms Camera node's write to intentd's take (CLOCK_REALTIME).\n"
         "# TYPE intent_dds_belief_latency_ms histogram\n";
  belief_latency_.write(out, "intent_dds_belief_latency_ms");
}

}  // namespace intent::server
