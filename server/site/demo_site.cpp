#include <string_view>

#include "site/site_config.h"

namespace intent::server {

namespace {

// The paper's lab: 8 x 6 m, three goals, two overhead cameras whose views overlap in the
// middle third, six people and one robot. Fusion's cluster scale is 0.8 m rather than core's
// 1.5 m: simulated views agree to within their 8 cm noise, and over 300 s of this site
// (after the first 10) q 1.5 / 1.0 / 0.8 / 0.6 m hold 3.8 / 4.6 / 4.9 / 5.2 of the 6 people
// with a cumulative goal accuracy of 0.68 / 0.71 / 0.71 / 0.69 (smaller q splits people into
// more short-lived tracks). Keep in step with server/sites/demo.json (a test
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
