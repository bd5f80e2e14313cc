// intent-youbot-sim: a simulated omnidirectional KUKA YouBot on DDS, as a ROS 2 robot on
// rmw_cyclonedds looks to intentd. Follows rt/NAME/cmd_vel (geometry_msgs/Twist) within its
// speed and acceleration limits, publishes rt/NAME/amcl_pose (PoseWithCovarianceStamped), and
// prints one JSON line every 0.1 s: {"t","name","x","y","vx","vy","cmd_age_s","watchdog"}, and
// one more the moment the watchdog trips.
//
// Watchdog: when no command has arrived for --watchdog seconds (default 0.5) the base brakes
// to zero at once, as a real base driver's timeout does; a robot must never keep driving on a
// stale command after its planner dies or the network drops. The next command releases it.
//
// Exit: 0 after SIGINT/SIGTERM or --duration, 1 when DDS cannot start, 2 on bad arguments.

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include "dds_common/stop_signals.h"
#include "intent/cli/cli.h"
#include "intent/dds/dds_entity.h"
#include "intent/dds/ros_names.h"
#include "intent/dds/wall_clock.h"
#include "planning/omni_base.h"
#include "ros2_geometry.h"

namespace {

using namespace intent;
using Clock = std::chrono::steady_clock;
using PoseWriter = dds::Writer<geometry_msgs_msg_dds__PoseWithCovarianceStamped_>;

struct Options {
  std::string name;
  double x = 0.0, y = 0.0;
  planning::OmniBaseLimits limits;
  double watchdog_s = 0.5;
  std::optional<double> duration_s;
  std::string enclave;  // DDS Security: SROS2 enclave directory; "" none
};

void addOptions(CLI::App& app, Options& o) {
  const auto finite = intent::cli::finite();
  const auto positive = intent::cli::positive();
  app.add_option("--name", o.name, "the robot's ROS 2 name")
      ->required()
      ->check(CLI::Validator(
          [](std::string& v) { return dds::isRosName(v) ? std::string() : std::string(dds::kRosNameRule); },
          "ROS NAME"));
  app.add_option("--x", o.x, "start position, m")->capture_default_str()->check(finite);
  app.add_option("--y", o.y, "start position, m")->capture_default_str()->check(finite);
  app.add_option("--max-speed", o.limits.max_speed_mps, "m/s")->capture_default_str()->check(positive);
  app.add_option("--max-accel", o.limits.max_acceleration_mps2, "m/s²")->capture_default_str()->check(positive);
  app.add_option("--watchdog", o.watchdog_s, "brake to zero when no command came for this long, s")
      ->capture_default_str()
      ->check(positive);
  app.add_option("--duration", o.duration_s, "stop after this long, s")->check(positive);
  app.add_option("--dds-enclave", o.enclave, "DDS Security: the SROS2 enclave directory")
      ->check(intent::cli::nonEmpty());
}

// The base's position on rt/NAME/amcl_pose, stamped with the wall clock as a ROS 2 pose is.
void publishPose(PoseWriter& poses, const planning::OmniBaseState& state) {
  char frame_id[] = "map";
  geometry_msgs_msg_dds__PoseWithCovarianceStamped_ pose{};
  const long long ns = dds::realtimeNs();
  pose.header.stamp.sec = static_cast<std::int32_t>(ns / 1000000000LL);
  pose.header.stamp.nanosec = static_cast<std::uint32_t>(ns % 1000000000LL);
  pose.header.frame_id = frame_id;
  pose.pose.pose.position.x = state.position.x;
  pose.pose.pose.position.y = state.position.y;
  pose.pose.pose.orientation.w = 1.0;
  pose.pose.covariance[0] = pose.pose.covariance[7] = 1e-4;  // x, y: about a centimetre
  poses.write(pose);
}

// One JSON line; cmd_age_s is -1 before the first command.
void printState(const Options& o, double t, const planning::OmniBaseState& state, double age, bool watchdog) {
  std::printf(
      "{\"t\":%.3f,\"name\":\"%s\",\"x\":%.4f,\"y\":%.4f,\"vx\":%.4f,\"vy\":%.4f,\"cmd_age_s\":%.3f,"
      "\"watchdog\":%s}\n",
      t, o.name.c_str(), state.position.x, state.position.y, state.velocity.x, state.velocity.y,
      std::isfinite(age) ? age : -1.0, watchdog ? "true" : "false");
  std::fflush(stdout);
}

// 50 Hz integration of the latest command within the limits, a JSON line and a pose every fifth
// step (0.1 s), until a signal or --duration.
void drive(const Options& o, dds::Reader<geometry_msgs_msg_dds__Twist_>& commands, PoseWriter& poses,
           clients::StopSignals& stop) {
  constexpr double kDt = 0.02;
  constexpr int kReportEvery = 5;
  planning::OmniBaseState state{{o.x, o.y}, {}};
  Vec2 command{};
  std::optional<Clock::time_point> last_command;
  bool was_watchdog = true;
  const auto start = Clock::now();
  auto next = start;
  for (long step = 0;; ++step) {
    if (stop.requested()) break;
    const auto now = Clock::now();
    const double t = std::chrono::duration<double>(now - start).count();
    if (o.duration_s && t >= *o.duration_s) break;

    commands.take([&](const geometry_msgs_msg_dds__Twist_& m, std::int64_t) {
      command = {m.linear.x, m.linear.y};
      last_command = now;
    });
    const double age = last_command ? std::chrono::duration<double>(now - *last_command).count() : INFINITY;
    const bool watchdog = age > o.watchdog_s;
    // The moment it trips is reported at once, not at the next 0.1 s line, so that the JSON
    // shows exactly how old the last command was when the robot stopped.
    const bool tripped = watchdog && !was_watchdog && last_command;
    was_watchdog = watchdog;
    if (watchdog) {
      command = {};
      state.velocity = {};  // the base's brake: no ramp on a timeout
    }
    state = planning::stepOmniBase(state, command, kDt, o.limits);

    if (step % kReportEvery == 0 || tripped) {
      publishPose(poses, state);
      printState(o, t, state, age, watchdog);
    }
    next += std::chrono::microseconds(static_cast<long>(kDt * 1e6));
    std::this_thread::sleep_until(next);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "intent-youbot-sim: a simulated KUKA YouBot on DDS. Subscribes rt/NAME/cmd_vel, publishes\n"
      "rt/NAME/amcl_pose; CYCLONEDDS_URI configures DDS.",
      "intent-youbot-sim"};
  addOptions(app, o);
  if (const auto exit_code = intent::cli::parse(app, argc, argv)) return *exit_code;

  clients::StopSignals stop;  // before DDS starts its threads, so they inherit the mask
  dds::Entity participant;
  dds::Reader<geometry_msgs_msg_dds__Twist_> commands;
  PoseWriter poses;
  try {
    participant = dds::createParticipant(o.enclave);
    commands = dds::Reader<geometry_msgs_msg_dds__Twist_>(participant, &geometry_msgs_msg_dds__Twist__desc,
                                                          "rt/" + o.name + "/cmd_vel", dds::QosKind::kCommands);
    poses = PoseWriter(participant, &geometry_msgs_msg_dds__PoseWithCovarianceStamped__desc,
                       "rt/" + o.name + "/amcl_pose", dds::QosKind::kPoses);
  } catch (const dds::DdsError& e) {
    std::cerr << "intent-youbot-sim: " << e.what() << "\n";
    return 1;
  }
  drive(o, commands, poses, stop);
  return 0;
}
