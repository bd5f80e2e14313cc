#pragma once
// What the REST API may ask of the site's robots (GET /v1/robots, POST .../goal, .../stop),
// without knowing the transport that reaches them (DDS today). Implementations are
// thread-safe: HTTP threads call them concurrently.

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "geometry/vec2.h"
#include "planning/goal_plan.h"

namespace intent::server {

struct RobotStatus {
  std::string id;
  std::string source;            // "simulated" | "dds"
  bool connected = false;        // a pose arrived within the site's staleness limit
  std::optional<Vec2> position;  // m, the last pose
  Vec2 velocity;                 // m/s, as last commanded
  std::string plan = "stop";     // "stop" | "single" | "cycle"
  std::optional<Vec2> goal;      // m, where it heads now
  Vec2 command;                  // m/s, the last command sent
  std::optional<double> pose_age_s;
  // Where it stands on the floor (planning/floor_guard.h): "free" | "in_clearance" | "outside" |
  // "stopped", "unknown" before the first pose; and why, when not free.
  std::string floor_place = "unknown";
  std::string floor_reason;
};

// A server of a hot-standby pair (server/dds/failover.h), for GET /v1/health.
struct FailoverStatus {
  std::string role;             // "primary" | "standby", as started
  bool driving = false;         // this server commands the robots now
  std::string driver;           // the server that does ("host/pid"), as DDS ownership says; "" unknown
  std::string self;             // this server
  std::uint64_t takeovers = 0;  // times this server started driving after another had
};

class RobotControl {
 public:
  virtual ~RobotControl() = default;
  // The robots this transport commands (the site's "dds" robots); the demo world's own are the
  // API's to describe, from the snapshot.
  virtual std::vector<RobotStatus> robots() const = 0;
  // false when the robot does not exist or cannot be commanded (a simulated one).
  virtual bool setPlan(const std::string& id, planning::GoalPlan plan) = 0;
  // Sends a zero command at once and holds the robot there.
  virtual bool stop(const std::string& id) = 0;
  // Prometheus lines of the transport's counters.
  virtual void writeMetrics(std::ostream& out) const = 0;
  // Why goals and stops are refused here now ("" when they are taken): a standby that does not
  // drive refuses them (the server that drives takes them and shares its plans).
  virtual std::string commandRefusal() const { return {}; }
  virtual std::optional<FailoverStatus> failover() const { return std::nullopt; }
};

}  // namespace intent::server
