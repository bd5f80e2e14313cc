#pragma once
// A site as intentd runs it: the floor, walls, goals, cameras and robots, the pipeline's rates
// and the algorithms' parameters. Read from a JSON file (schemas/site.schema.json) or the
// built-in demo; every refusal names the JSON path and the reason (JsonError).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "inference/goal_set.h"
#include "motion/agent.h"
#include "site/camera_config.h"
#include "site/http_limits.h"
#include "site/site_inference_params.h"

namespace intent::server {

struct RobotConfig {
  std::string id;
  // "simulated": a body of the demo world; "dds": an external robot (ROS 2 naming:
  // rt/<id>/cmd_vel, rt/<id>/amcl_pose), planned for and commanded by intentd.
  std::string source = "simulated";
  double radius_m = 0.3;
  double speed_mps = 0.6;
};

struct SimulationConfig {
  bool enabled = false;  // true when any camera is simulated: the site has simulated people
  std::size_t people = 6;
  std::uint64_t seed = 1;
};

struct RatesConfig {
  double tracking_hz = 30.0;   // clock ticks: the simulated world, cameras read on site time, fusion
  double inference_hz = 10.0;  // goal inference, predictions and one snapshot
  // Data that arrives from outside (a posted frame, a DDS belief) is tracked, fused and
  // published at once, in a tick of its own between clock ticks; no two ticks run closer than
  // this (wall time, ms), so a flood of posts cannot spin the pipeline. At most the tracking
  // period (1000 / tracking_hz).
  double min_tick_interval_ms = 5.0;
};

struct AlgorithmConfig {
  double goal_switch_rate_per_s = 0.1;
  double prediction_horizon_s = 4.0;
  double prediction_step_s = 0.2;
  double camera_stale_after_s = 1.0;  // a camera with no data for this long is "stale"
  std::size_t history_length = 50;    // posterior history kept per agent (inference ticks)
  // Global fusion's gate, in standard deviations of the Mahalanobis distance between a camera's
  // belief and a track (core's default 3): each view's uncertainty comes with its beliefs.
  double fusion_gate_sigma = 3.0;
};

struct SiteConfig {
  std::string name;
  inference::Region floor;
  std::vector<motion::WallSegment> walls;  // the floor's boundary is always a wall too
  std::vector<inference::Goal> goals;
  std::vector<CameraConfig> cameras;
  std::vector<RobotConfig> robots;
  SimulationConfig simulation;
  RatesConfig rates;
  AlgorithmConfig params;
  HttpLimits http;  // the listener's connection limits (site file "http")
  // DDS Security: the SROS2 enclave directory intentd's participant uses (site file
  // "dds": {"security": {"enclave"}}, relative to the site file's directory); "" none.
  std::string dds_enclave;
  SiteInferenceParams inference;  // fitted goal-inference parameters, if the site names them
  nlohmann::json document;        // the file as given, for GET /v1/site
};

// How many of the site's robots are bodies of the simulated world.
std::size_t simulatedRobots(const SiteConfig& site);

// Throws JsonError (path and reason) for anything the schema refuses or that makes no sense
// (a goal off the floor, duplicate ids, inference faster than tracking, ...).
SiteConfig parseSite(const nlohmann::json& document);
// Reads every camera's calibration, every replay camera's detections and lists every frames
// camera's folder (paths relative to data_dir). Throws data::DataFileError naming the file (and line) on a bad or
// missing file.
void loadSiteData(SiteConfig& site, const std::string& data_dir);

// The site file's "http" object (path: its JSON path); throws JsonError.
HttpLimits parseHttpLimits(const nlohmann::json& j, const std::string& path);
// The site file's "dds" object: its security enclave as written ("" without one); throws JsonError.
std::string parseDdsEnclave(const nlohmann::json& j, const std::string& path);

// Goals in their API form (intent/data/goals_json.h, whose goalsJson writes it), each inside the
// floor; throws JsonError.
std::vector<inference::Goal> parseGoals(const nlohmann::json& goals, const std::string& path,
                                        const inference::Region& floor);

// The built-in demo site (also shipped as server/sites/demo.json).
nlohmann::json demoSiteDocument();
std::string_view demoSiteText();

}  // namespace intent::server
