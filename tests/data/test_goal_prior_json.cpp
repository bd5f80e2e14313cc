#include "intent/data/goal_prior_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "intent/data/data_file_error.h"
#include "intent/data/inference_params_json.h"

namespace intent::data {
namespace {

using nlohmann::json;

const std::vector<inference::Goal> kGoals = {{4, "a", {0.0, 0.0}, 1.0}, {7, "b", {10.0, 0.0}, 1.0}};

json priorDoc() {
  return {{"params", {{"outlier_weight", 0.1}}},
          {"prior_from_goal", {{"goals", {4, 7}}, {"rows", {{0.25, 0.75}, {0.9, 0.1}}}, {"distance_m", 4.0}}}};
}

// The refusal's message, or "accepted".
std::string refusal(const json& doc) {
  try {
    inferenceParamsFromJson(doc, "p.json");
  } catch (const DataFileError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(GoalPriorJson, TheTransitionPriorRoundTripsThroughTheParamsFile) {
  const inference::InferenceParams read = inferenceParamsFromJson(priorDoc(), "p.json");
  ASSERT_EQ(read.prior_from_goal.size(), 2u);
  EXPECT_DOUBLE_EQ(read.prior_from_goal[0][1], 0.75);
  EXPECT_DOUBLE_EQ(read.prior_from_goal[1][0], 0.9);
  EXPECT_EQ(read.prior_from_goal_ids, (std::vector<int>{4, 7}));
  EXPECT_DOUBLE_EQ(read.prior_from_goal_distance_m, 4.0);
  EXPECT_DOUBLE_EQ(read.outlier_weight, 0.1);
  // Written back (counts are normalised on the way out) and read again: the same prior.
  inference::InferenceParams counts = read;
  counts.prior_from_goal = {{1.0, 3.0}, {9.0, 1.0}};
  const json written = goalPriorJson(kGoals, counts);
  EXPECT_EQ(written, priorDoc()["prior_from_goal"]);
  const inference::InferenceParams again =
      inferenceParamsFromJson({{"params", json::object()}, {"prior_from_goal", written}}, "p.json");
  EXPECT_EQ(again.prior_from_goal, read.prior_from_goal);
  EXPECT_EQ(again.prior_from_goal_ids, read.prior_from_goal_ids);
  // Without one: as before, no prior and no goals to match.
  const inference::InferenceParams none = inferenceParamsFromJson({{"params", json::object()}}, "p.json");
  EXPECT_TRUE(none.prior_from_goal.empty());
  EXPECT_TRUE(none.prior_from_goal_ids.empty());
}

TEST(GoalPriorJson, EachBadPriorIsRefusedNamingTheFileAndItsPath) {
  const auto with = [](const std::string& pointer, const json& value) {
    json doc = priorDoc();
    doc[json::json_pointer(pointer)] = value;
    return refusal(doc);
  };
  const auto names = [](const std::string& message, const std::string& expected) {
    EXPECT_EQ(message.rfind("p.json: " + expected, 0), 0u) << message;
  };
  names(with("/prior_from_goal/rows/0", {0.5, 0.4}), "/prior_from_goal/rows/0: sums to 0.9");
  names(with("/prior_from_goal/rows/1", {1.2, -0.2}), "/prior_from_goal/rows/1/1: must be finite and >= 0");
  names(with("/prior_from_goal/rows/1", {1.0}), "/prior_from_goal/rows/1: expected 2 numbers, one per goal");
  names(with("/prior_from_goal/rows", {{0.5, 0.5}}), "/prior_from_goal/rows: expected 2 rows, one per goal");
  names(with("/prior_from_goal/rows/0/0", "x"), "/prior_from_goal/rows/0/0: must be a number");
  names(with("/prior_from_goal/goals", {4, 4}), "/prior_from_goal/goals/1: duplicate goal id");
  names(with("/prior_from_goal/goals", json::array()), "/prior_from_goal/goals: expected a non-empty array");
  names(with("/prior_from_goal/goals/0", 1.5), "/prior_from_goal/goals/0: must be an integer goal id");
  names(with("/prior_from_goal/distance_m", -1.0), "/prior_from_goal/distance_m: must be a number >= 0");
  names(with("/prior_from_goal/weights", 1), "/prior_from_goal/weights: unknown member");
  names(with("/prior_from_goal", 3), "/prior_from_goal: expected an object");
  // Within the tolerance is a distribution (a written file's rounding), beyond it is not.
  EXPECT_EQ(with("/prior_from_goal/rows/0", {0.25, 0.75 + kRowSumTolerance / 2}), "accepted");
}

TEST(GoalPriorJson, AFileIsRefusedByItsOwnName) {
  const auto path = std::filesystem::temp_directory_path() / "intent_goal_prior_json_test.json";
  json doc = priorDoc();
  doc["prior_from_goal"]["rows"][1] = {0.3, 0.3};
  std::ofstream(path) << doc.dump();
  try {
    readInferenceParams(path.string());
    ADD_FAILURE() << "accepted a row summing to 0.6";
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.path(), path.string());
    EXPECT_NE(std::string(e.what()).find("/prior_from_goal/rows/1: sums to 0.6"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(GoalPriorJson, InferenceRefusesGoalsThePriorWasNotLearntFor) {
  const inference::InferenceParams read = inferenceParamsFromJson(priorDoc(), "p.json");
  EXPECT_NO_THROW(inference::GoalInference(kGoals, read));
  const std::vector<inference::Goal> swapped = {kGoals[1], kGoals[0]};
  try {
    inference::GoalInference refused(swapped, read);
    ADD_FAILURE() << "accepted goals in another order";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("over goals [4, 7] but the goals are [7, 4]"), std::string::npos) << e.what();
  }
  const std::vector<inference::Goal> fewer = {kGoals[0]};
  EXPECT_THROW(inference::GoalInference(fewer, read), std::invalid_argument);
}

}  // namespace
}  // namespace intent::data
