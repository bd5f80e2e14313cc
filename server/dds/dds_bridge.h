#pragma once
// intentd's side of DDS: the site's remote cameras and external robots.
//
//   beliefs   intent/beliefs from camera nodes whose id is a "dds" camera of the site, one reader
//             per camera on the camera's own partition (belief_partition.h): a belief naming
//             another camera than its partition's is refused. Then checked
//             (tracking/belief_check.h) and handed to the pipeline thread, which fuses them
//             like an in-process camera's. A belief that fails is dropped and counted
//             (intent_dds_beliefs_rejected_total{reason}), never fused.
//   poses     rt/<robot>/amcl_pose for each "dds" robot, handed to the pipeline thread, whose
//             robot fleet (robots/robot_fleet.h) takes them: the robot joins the agents.
//   commands  rt/<robot>/cmd_vel: what the fleet planned for the robot at each clock tick
//             (sendCommands(), from the pipeline thread), and a zero at once on a stop.
//   plans     with a hot standby (failover.h): the driving server shares its plans and goal set,
//             the others take them into their fleet.
//
// Transport only: the plans, freshness, limits and the planner are the fleet's. One thread waits
// on the readers (a DDS waitset) and beats the failover heartbeat; REST calls set plans and stop
// robots from HTTP threads. A command sent outside a tick (a stop) also goes to the command sink
// (the recorder's /intent/commands), which must not block; a tick's are recorded with the tick.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "belief.h"  // idlc-generated
#include "dds/failover.h"
#include "dds/robot_plans.h"
#include "dds/site_goals_share.h"
#include "intent/dds/dds_entity.h"
#include "intent/observability/log.h"
#include "intent/observability/metrics.h"
#include "planning/goal_plan.h"
#include "robots/robot_command.h"
#include "robots/robot_control.h"
#include "robots/robot_fleet.h"
#include "ros2_geometry.h"
#include "runner/pipeline_runner.h"
#include "tracking/belief_check.h"

namespace intent::server {

struct DdsBridgeParams {
  // Failover heartbeats, plan and goal-set sharing per second (the commands go out at the
  // site's tracking_hz, with the pipeline's clock ticks).
  double share_hz = 10.0;
  tracking::BeliefLimits belief_limits{};
  FailoverParams failover{};  // hot standby (failover.h): who of the site's servers drives
};

// Whether the site needs DDS at all (a "dds" camera or robot).
bool siteUsesDds(const SiteConfig& site);
// Whether it has a "dds" robot (what a hot standby is for).
bool hasDdsRobot(const SiteConfig& site);

class DdsBridge : public RobotControl {
 public:
  // Creates the participant, readers and writers; throws dds::DdsError when DDS cannot start.
  DdsBridge(PipelineRunner& runner, observability::Log& log, const DdsBridgeParams& params = {});
  ~DdsBridge() override;

  // Where a command sent outside a tick (a stop) is reported (the recorder); set before start().
  // Called with the robots' mutex held, from a REST call's thread: quick, never blocking.
  using CommandSink = std::function<void(const RobotCommand&)>;
  void setCommandSink(CommandSink sink) { sink_ = std::move(sink); }

  void start();
  void stop();  // idempotent; joins the thread; every robot gets a last zero command
  // The process's participant, for other DDS publishers of intentd (PeoplePublisher).
  const dds::Entity& participant() const { return participant_; }

  std::vector<RobotStatus> robots() const override;
  bool setPlan(const std::string& id, planning::GoalPlan plan) override;
  bool stop(const std::string& id) override;
  void writeMetrics(std::ostream& out) const override;
  std::string commandRefusal() const override;
  // A clock tick's commands (Pipeline::lastCommands(), on the pipeline thread): the "dds" ones are
  // written to rt/<robot>/cmd_vel while this server drives.
  void sendCommands(const std::vector<RobotCommand>& commands);
  std::optional<FailoverStatus> failover() const override;

 private:
  struct Robot {
    RobotConfig config;
    std::unique_ptr<dds::Writer<geometry_msgs_msg_dds__Twist_>> commands;
    std::unique_ptr<dds::Reader<geometry_msgs_msg_dds__PoseWithCovarianceStamped_>> poses;
    std::optional<planning::GoalPlan> shared;  // the plan last published on intent/robot_plans
  };

  struct CameraBeliefs {
    std::string camera;     // the "dds" camera whose partition the reader is on
    std::size_t index = 0;  // its site index
    std::unique_ptr<dds::Reader<intent_dds_Belief>> reader;
  };

  void run();
  void takeBeliefs();
  std::size_t takeBeliefBatch(const CameraBeliefs& from);
  void takePoses();
  // Every share period: the heartbeat, who drives, and the plans and goal set shared.
  void share();
  // Not driving: the driver's plans and commands, taken (mutex held).
  void followDriver();
  // Driving: every plan that changed since it was last published (mutex held).
  void sharePlans();
  // The site's goal set: the driver publishes it when it differs from the last one shared, the
  // others take the driver's and infer with it (mutex held).
  void shareGoals(const Snapshot* snapshot, bool driving);
  // mutex held; a zero command outside a tick, at site time stamp_s, reported to the sink
  void sendStop(Robot& r, double stamp_s);
  void write(Robot& r, Vec2 velocity);  // mutex held
  double latestStamp() const;           // the latest snapshot's site time, 0 before the first

  PipelineRunner& runner_;
  std::shared_ptr<RobotFleet> fleet_;  // the pipeline's: plans, poses, statuses
  observability::Log& log_;
  DdsBridgeParams params_;
  std::map<std::string, std::size_t> dds_cameras_;  // camera id -> site index
  dds::Entity participant_;
  std::vector<CameraBeliefs> beliefs_;
  mutable std::mutex mutex_;
  std::map<std::string, Robot> robots_;
  std::unique_ptr<Failover> failover_;  // with robots: the heartbeat and who drives
  std::unique_ptr<RobotPlans> plans_;
  std::unique_ptr<SiteGoalsShare> goals_share_;
  std::optional<std::vector<inference::Goal>> shared_goals_;  // the set last published or taken
  bool was_driving_ = false;                                  // at the last share period
  std::atomic<bool> driving_{false};                          // now: the tick's commands go out
  CommandSink sink_;
  std::atomic<bool> running_{false};
  std::thread thread_;

  // Counters (Prometheus).
  // unknown_camera: names no camera of the site; camera_mismatch: names another camera than its partition's.
  std::atomic<std::uint64_t> beliefs_received_{0}, beliefs_unknown_camera_{0}, beliefs_camera_mismatch_{0},
      beliefs_queue_full_{0}, poses_received_{0}, poses_queue_full_{0}, commands_sent_{0};
  // Counted on the pipeline thread when a queued belief is taken (fused, or refused beyond
  // Pipeline::kMaxArrivalsPerTick); shared so that a queued belief never outlives its counters.
  struct PipelineCounts {
    std::atomic<std::uint64_t> fused{0}, over_tick_limit{0};
  };
  std::shared_ptr<PipelineCounts> pipeline_counts_ = std::make_shared<PipelineCounts>();
  std::map<std::string, std::atomic<std::uint64_t>> rejected_;  // by fault name, fixed at construction
  observability::LatencyHistogram belief_latency_;              // camera's write -> taken here
};

}  // namespace intent::server
