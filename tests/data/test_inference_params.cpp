#include "intent/data/inference_params_json.h"

#include <gtest/gtest.h>

#include "intent/data/data_file_error.h"

namespace intent::data {
namespace {

using nlohmann::json;

TEST(InferenceParamsJson, AFittedFileSetsTheProductsParametersAndRoundTrips) {
  const json doc = {{"params",
                     {{"velocity_sigma_mps", 0.3},
                      {"evidence_time_s", 0.8},
                      {"outlier_weight", 0.15},
                      {"goal_switch_rate_per_s", 0.03},
                      {"preferred_speed_from_observed", true},
                      {"obstacle_horizon_s", 2.0},
                      {"cone_horizon_s", 3.0},
                      {"companion_distance_m", 1.5},
                      {"route_weight", 2.0},
                      {"learn_from_tracks", true},
                      {"learn_margin_m", 15.0}}}};
  const inference::InferenceParams p = inferenceParamsFromJson(doc, "p.json");
  EXPECT_FALSE(p.fit_velocity_noise);
  EXPECT_DOUBLE_EQ(p.fixed_velocity_sigma_mps, 0.3);
  EXPECT_DOUBLE_EQ(p.evidence_time_s, 0.8);
  EXPECT_DOUBLE_EQ(p.outlier_weight, 0.15);
  EXPECT_DOUBLE_EQ(p.goal_switch_rate_per_s, 0.03);
  EXPECT_TRUE(p.preferred_speed_from_observed);
  EXPECT_DOUBLE_EQ(p.obstacle_horizon_s, 2.0);
  EXPECT_DOUBLE_EQ(p.cone_horizon_s, 3.0);
  EXPECT_DOUBLE_EQ(p.companion_distance_m, 1.5);
  EXPECT_DOUBLE_EQ(p.route_weight, 2.0);
  EXPECT_TRUE(p.learn_from_tracks);
  EXPECT_DOUBLE_EQ(p.learn_margin_m, 15.0);
  EXPECT_EQ(inferenceParamsJson(p), doc["params"]);
  // 0 sigma: the per-track fitted noise.
  EXPECT_TRUE(inferenceParamsFromJson({{"params", {{"velocity_sigma_mps", 0}}}}, "p.json").fit_velocity_noise);
}

TEST(InferenceParamsJson, ABadValueIsNamedByItsPath) {
  const auto refusal = [](const json& doc) {
    try {
      inferenceParamsFromJson(doc, "p.json");
    } catch (const DataFileError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal({{"params", {{"sigma", 0.3}}}}).find("/params/sigma: unknown parameter"), std::string::npos);
  EXPECT_NE(refusal({{"params", {{"outlier_weight", "x"}}}}).find("/params/outlier_weight: must be a number"),
            std::string::npos);
  EXPECT_NE(refusal({{"params", {{"outlier_weight", 1.0}}}}).find("outlier_weight must be in [0, 1)"),
            std::string::npos);
  EXPECT_NE(refusal(json::object()).find("/params: expected an object"), std::string::npos);
  EXPECT_NE(refusal({{"params", {{"learn_from_tracks", 1}}}}).find("/params/learn_from_tracks: must be true or false"),
            std::string::npos);
  EXPECT_THROW(readInferenceParams("/nonexistent/params.json"), DataFileError);
}

}  // namespace
}  // namespace intent::data
