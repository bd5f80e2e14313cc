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
    if (c.is<DdsCameraConfig>()) return true;
  return hasDdsRobot(site);
}

bool hasDdsRobot(const SiteConfig& site) {
  for (const auto& r : site.robots)
    if (r.source == "dds") return true;
  return false;
}

DdsBridge::DdsBridge(PipelineRunner& runner, observability::Log& log, const DdsBridgeParams& params)
    : runner_(runner), fleet_(runner.fleet()), log_(log), params_(params) {
  for (const auto fault :
       {tracking::BeliefFault::kVersion, tracking::BeliefFault::kTooManyComponents, tracking::BeliefFault::kNonFinite,
        tracking::BeliefFault::kWeight, tracking::BeliefFault::kCovariance, tracking::BeliefFault::kOutOfRange})
    rejected_[tracking::faultName(fault)];
  const SiteConfig& site = runner_.site();
  for (std::size_t i = 0; i < site.cameras.size(); ++i)
    if (site.cameras[i].is<DdsCameraConfig>()) dds_cameras_[site.cameras[i].id] = i;

  participant_ = dds::createParticipant(site.dds_enclave);
  for (const auto& [camera, index] : dds_cameras_)
    beliefs_.push_back(
        {camera, index,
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
    robots_.emplace(r.id, std::move(robot));
  }
  if (!robots_.empty()) {
    failover_ = std::make_unique<Failover>(participant_, site.name, params_.failover, log_);
    plans_ = std::make_unique<RobotPlans>(participant_, failover_->self());
    goals_share_ = std::make_unique<SiteGoalsShare>(participant_, site.name, failover_->self(), site.floor);
  }
  // With a standby, nobody's commands go out before the heartbeats say who drives.
  driving_.store(failover_ == nullptr);
  fleet_->setExternalDriven(failover_ == nullptr);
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
  // From now on no tick's command goes out.
  const bool was_driving = driving_.exchange(false);
  fleet_->setExternalDriven(false);
  // A standby that does not drive says nothing: the robots are the driver's.
  if (!was_driving || (failover_ && !failover_->driving())) return;
  for (auto& [id, r] : robots_) {
    fleet_->setPlan(id, planning::GoalPlan::stop());
    sendStop(r, stamp);  // a clean shutdown stops the robots at once (a crash leaves it to their watchdogs)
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
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / params_.share_hz));
  // Bounds how long stop() waits for this thread.
  const auto max_wait = std::chrono::milliseconds(50);
  auto next_share = Clock::now();
  while (running_.load()) {
    try {
      takeBeliefs();
      takePoses();
      if (Clock::now() >= next_share) {
        next_share += period;
        if (Clock::now() - next_share > std::chrono::seconds(1)) next_share = Clock::now();
        share();
      }
    } catch (const std::exception& e) {
      log_.error(std::string("dds bridge: ") + e.what());
    }
    const auto wait = std::min<Clock::duration>(max_wait, std::max<Clock::duration>(next_share - Clock::now(), {}));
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
  for (auto& [robot, r] : robots_) {
    const std::string& id = robot;  // a lambda may not capture a structured binding before C++20 (clang 14)
    r.poses->take([&](const geometry_msgs_msg_dds__PoseWithCovarianceStamped_& m, std::int64_t) {
      const Vec2 p{m.pose.pose.position.x, m.pose.pose.position.y};
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > 1e4 || std::abs(p.y) > 1e4) return;
      poses_received_.fetch_add(1, std::memory_order_relaxed);
      // The pose's own stamp (the robot's clock) measures its velocity; none (zero) is allowed.
      std::optional<double> stamp;
      if (m.header.stamp.sec != 0 || m.header.stamp.nanosec != 0)
        stamp = static_cast<double>(m.header.stamp.sec) + 1e-9 * static_cast<double>(m.header.stamp.nanosec);
      if (!runner_.postWork([name = id, p, stamp](Pipeline& pipeline) { pipeline.setRobotPose(name, p, stamp); }))
        poses_queue_full_.fetch_add(1, std::memory_order_relaxed);
    });
  }
}

void DdsBridge::write(Robot& r, Vec2 velocity) {
  geometry_msgs_msg_dds__Twist_ t{};
  t.linear.x = velocity.x;
  t.linear.y = velocity.y;
  if (r.commands->write(t)) commands_sent_.fetch_add(1, std::memory_order_relaxed);
}

void DdsBridge::sendStop(Robot& r, double stamp_s) {
  write(r, {});
  fleet_->noteStopped(r.config.id);
  if (sink_) sink_({r.config.id, "dds", stamp_s, fleet_->position(r.config.id), {}, "stop", std::nullopt});
}

void DdsBridge::sendCommands(const std::vector<RobotCommand>& commands) {
  if (!driving_.load()) return;
  std::lock_guard lock(mutex_);
  for (const auto& c : commands) {
    if (c.source != "dds") continue;
    const auto r = robots_.find(c.robot);
    if (r != robots_.end()) write(r->second, c.velocity);
  }
}

void DdsBridge::share() {
  const SnapshotPtr snapshot = runner_.latest();
  std::lock_guard lock(mutex_);
  if (failover_) failover_->beat(Clock::now());
  const bool driving = !failover_ || failover_->driving();
  if (driving && !was_driving_) {
    // Taking over (or starting): everything shared is published again from this server's writer,
    // whose transient-local history is what a server started later (a primary coming back)
    // takes before it drives.
    for (auto& [id, r] : robots_) r.shared.reset();
    shared_goals_.reset();
  }
  was_driving_ = driving;
  // The fleet plans for the robots (and moves their cycles on) only while this server drives;
  // the next clock tick's commands go out.
  fleet_->setExternalDriven(driving);
  driving_.store(driving);
  if (driving) sharePlans();
  else followDriver();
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
    fleet_->setPlan(robot, plan);
    r->second.shared = std::move(plan);  // the driver has it: nothing to publish when taking over
  });
}

void DdsBridge::sharePlans() {
  for (auto& [id, r] : robots_) {
    const auto plan = fleet_->planOf(id);
    if (!plan || (r.shared && *r.shared == *plan)) continue;
    if (plans_->publish(id, *plan)) r.shared = *plan;
  }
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

std::vector<RobotStatus> DdsBridge::robots() const { return fleet_->statuses("dds"); }

bool DdsBridge::setPlan(const std::string& id, planning::GoalPlan plan) { return fleet_->setPlan(id, std::move(plan)); }

bool DdsBridge::stop(const std::string& id) {
  const double stamp = latestStamp();
  std::lock_guard lock(mutex_);
  const auto r = robots_.find(id);
  if (r == robots_.end()) return false;
  fleet_->setPlan(id, planning::GoalPlan::stop());
  sendStop(r->second, stamp);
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
      << "# HELP intent_dds_robot_poses_dropped_total Robot poses dropped: the pipeline's queue full, or older than "
         "the robot's newest.\n# TYPE intent_dds_robot_poses_dropped_total counter\n"
      << "intent_dds_robot_poses_dropped_total{reason=\"queue_full\"} " << poses_queue_full_.load() << "\n"
      << "intent_dds_robot_poses_dropped_total{reason=\"out_of_order\"} " << fleet_->posesOutOfOrder() << "\n"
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
