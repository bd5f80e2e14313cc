#include <string_view>

#include "site/site_config.h"

namespace intent::server {

namespace {

// The paper's lab: 8 x 6 m, three goals, two overhead cameras whose views overlap in the
// middle third, six people and one robot. Keep in step with server/sites/demo.json (a test
// checks that they are the same site).
constexpr std::string_view kDemoSite = R"json({
  "name": "demo-lab",
  "floor": {"min": [0, 0], "max": [8, 6]},
  "walls": [],
  "goals": [
    {"id": 1, "name": "door", "position": [1.0, 1.0], "radius": 0.6},
    {"id": 2, "name": "desk", "position": [7.0, 1.2], "radius": 0.6},
    {"id": 3, "name": "coffee", "position": [4.0, 5.0], "radius": 0.6}
  ],
  "cameras": [
    {"id": "cam-west", "source": "simulated", "rate_hz": 30,
     "simulated": {"foot": [2.5, 3.0], "height_m": 3.5, "field_of_view": {"min": [0, 0], "max": [5.2, 6]},
                   "noise_std_m": 0.08, "miss_probability": 0.05, "false_positives_per_frame": 0.05}},
    {"id": "cam-east", "source": "simulated", "rate_hz": 30,
     "simulated": {"foot": [5.5, 3.0], "height_m": 3.5, "field_of_view": {"min": [2.8, 0], "max": [8, 6]},
                   "noise_std_m": 0.08, "miss_probability": 0.05, "false_positives_per_frame": 0.05}}
  ],
  "robots": [{"id": "youbot-1", "radius_m": 0.3, "speed_mps": 0.6}],
  "simulation": {"people": 6, "seed": 7},
  "rates": {"tracking_hz": 30, "inference_hz": 10},
  "params": {"goal_switch_rate_per_s": 0.1, "prediction_horizon_s": 4.0, "prediction_step_s": 0.2,
             "camera_stale_after_s": 1.0, "history_length": 50}
})json";

}  // namespace

nlohmann::json demoSiteDocument() { return nlohmann::json::parse(kDemoSite); }

std::string_view demoSiteText() { return kDemoSite; }

}  // namespace intent::server
