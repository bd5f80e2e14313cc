#include "intent/data/route_map_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <tuple>

#include "intent/data/data_file_error.h"
#include "intent/data/inference_params_json.h"

namespace intent::data {
namespace {

using nlohmann::json;

const std::vector<inference::Goal> kGoals = {{4, "east", {10.0, 0.0}, 1.0}, {7, "north", {0.0, 10.0}, 1.0}};

// Two lanes from the origin: three people walked east along y = 0, one north along x = 0.
inference::RouteMap learnt() {
  std::vector<inference::RouteTrack> tracks;
  for (int k = 0; k < 3; ++k) {
    tracks.emplace_back();
    for (int i = 0; i <= 10; ++i) tracks.back().push_back({1.0 * i, 0.1 * k});
  }
  tracks.emplace_back();
  for (int i = 0; i <= 10; ++i) tracks.back().push_back({0.0, 1.0 * i});
  return inference::RouteMap(kGoals, tracks);
}

json routesDoc() {
  return {{"params", {{"route_weight", 1.5}}},
          {"routes",
           {{"goals", {4, 7}},
            {"cell_m", 2.0},
            {"prior_tracks", 2.0},
            {"origin", {-1.0, -1.0}},
            {"size", {4, 3}},
            {"counts", {{1, 0, 0, 0, 3}, {1, 0, 2, 1, 1}, {2, 1, 0, 0, 2.5}}},
            {"learnt_from", {{"tracks", 4}}}}}};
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

TEST(RouteMapJson, ALearntMapRoundTripsThroughTheParamsFile) {
  const inference::RouteMap map = learnt();
  ASSERT_EQ(map.tracksCounted(), 4u);
  const json doc = {{"params", {{"route_weight", 1.5}}}, {"routes", routeMapJson(map)}};
  const inference::InferenceParams read = inferenceParamsFromJson(doc, "p.json");
  EXPECT_DOUBLE_EQ(read.route_weight, 1.5);
  ASSERT_NE(read.routes, nullptr);
  const inference::RouteMap& back = *read.routes;
  EXPECT_EQ(std::vector<int>(back.goalIds().begin(), back.goalIds().end()), (std::vector<int>{4, 7}));
  EXPECT_EQ(back.grid().nx, map.grid().nx);
  EXPECT_EQ(back.grid().ny, map.grid().ny);
  EXPECT_EQ(back.grid().origin.x, map.grid().origin.x);
  EXPECT_EQ(back.grid().origin.y, map.grid().origin.y);
  EXPECT_EQ(back.params().cell_m, map.params().cell_m);
  EXPECT_EQ(back.params().prior_tracks, map.params().prior_tracks);
  EXPECT_EQ(back.params().smoothing_m, map.params().smoothing_m);
  EXPECT_EQ(back.params().max_goal_distance_m, map.params().max_goal_distance_m);
  EXPECT_EQ(back.params().min_step_m, map.params().min_step_m);
  const auto a = map.counts(), b = back.counts();
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::tie(a[i].x, a[i].y, a[i].heading, a[i].goal), std::tie(b[i].x, b[i].y, b[i].heading, b[i].goal));
    EXPECT_EQ(a[i].tracks, b[i].tracks);
  }
  // What it says where it is used: walking east on the east lane, east is the likelier goal;
  // the map read back says exactly the same.
  std::vector<double> before, after;
  map.logShare({5.0, 0.0}, {1.2, 0.0}, before);
  back.logShare({5.0, 0.0}, {1.2, 0.0}, after);
  EXPECT_GT(before[0], before[1]);
  EXPECT_EQ(before, after);
  // Written again: the same object.
  EXPECT_EQ(routeMapJson(back), doc["routes"]);
  // Without one: no map.
  EXPECT_EQ(inferenceParamsFromJson({{"params", json::object()}}, "p.json").routes, nullptr);
}

TEST(RouteMapJson, StoredCountsAreReadAsWritten) {
  const inference::InferenceParams read = inferenceParamsFromJson(routesDoc(), "p.json");
  ASSERT_NE(read.routes, nullptr);
  const auto counts = read.routes->counts();
  ASSERT_EQ(counts.size(), 3u);
  EXPECT_EQ(counts[2].x, 2u);
  EXPECT_EQ(counts[2].y, 1u);
  EXPECT_DOUBLE_EQ(counts[2].tracks, 2.5);
  // Optional members absent: RouteMapParams' defaults.
  EXPECT_EQ(read.routes->params().smoothing_m, inference::RouteMapParams{}.smoothing_m);
}

TEST(RouteMapJson, EachBadMapIsRefusedNamingTheFileAndItsPath) {
  const auto with = [](const std::string& pointer, const json& value) {
    json doc = routesDoc();
    doc[json::json_pointer(pointer)] = value;
    return refusal(doc);
  };
  const auto without = [](const std::string& member) {
    json doc = routesDoc();
    doc["routes"].erase(member);
    return refusal(doc);
  };
  const auto names = [](const std::string& message, const std::string& expected) {
    EXPECT_EQ(message.rfind("p.json: " + expected, 0), 0u) << message;
  };
  names(with("/routes", 3), "/routes: expected an object");
  names(with("/routes/lanes", 1), "/routes/lanes: unknown member");
  names(with("/routes/goals", json::array()), "/routes/goals: expected a non-empty array");
  names(with("/routes/goals", {4, 4}), "/routes/goals/1: duplicate goal id");
  names(without("cell_m"), "/routes/cell_m: missing");
  names(with("/routes/cell_m", 0.0), "/routes/cell_m: must be > 0");
  names(with("/routes/cell_m", "2"), "/routes/cell_m: must be a finite number");
  names(with("/routes/prior_tracks", -1.0), "/routes/prior_tracks: must be > 0");
  names(with("/routes/smoothing_m", -1.0), "/routes/smoothing_m: must be >= 0");
  names(with("/routes/max_goal_distance_m", 0.0), "/routes/max_goal_distance_m: must be > 0");
  names(with("/routes/origin", {1.0}), "/routes/origin: expected [x, y]");
  names(with("/routes/origin/1", "a"), "/routes/origin/1: must be a finite number");
  names(without("size"), "/routes/size: expected [nx, ny]");
  names(with("/routes/size/0", -1), "/routes/size/0: a cell count must be an integer");
  // Refused before it is allocated (10^10 cells).
  names(with("/routes/size", {100000, 100000}), "/routes/size: 100000 x 100000 cells x 8 headings x 2 goals is more");
  names(without("counts"), "/routes/counts: expected an array");
  names(with("/routes/counts/0", {1, 0, 0}), "/routes/counts/0: expected [x, y, heading, goal_index, tracks]");
  names(with("/routes/counts/0/0", 4), "/routes/counts/0/0: x (a cell of size/0) must be an integer in 0..3");
  names(with("/routes/counts/1/1", 3), "/routes/counts/1/1: y (a cell of size/1) must be an integer in 0..2");
  names(with("/routes/counts/0/2", 8), "/routes/counts/0/2: heading must be an integer in 0..7");
  names(with("/routes/counts/0/3", 2), "/routes/counts/0/3: goal_index (into goals) must be an integer in 0..1");
  names(with("/routes/counts/0/3", 0.5), "/routes/counts/0/3: goal_index (into goals) must be an integer");
  names(with("/routes/counts/2/4", -1.0), "/routes/counts/2/4: tracks must be a finite number >= 0");
  names(with("/routes/counts/2", {1, 0, 0, 0, 1}), "/routes/counts/2: repeats an earlier count's cell");
  names(with("/routes/size", {0, 0}), "/routes/counts/0/0: x (a cell of size/0): there are none to index");
  names(with("/params/route_weight", -1.0), "/params/route_weight: must be finite and >= 0");
  names(with("/params/route_weight", "x"), "/params/route_weight: must be a number");
  // A prior and a map over different goals can serve no site.
  json both = routesDoc();
  both["prior_from_goal"] = {{"goals", {7, 4}}, {"rows", {{0.5, 0.5}, {0.5, 0.5}}}};
  names(refusal(both), "/routes/goals: [4, 7] but prior_from_goal is over goals [7, 4]");
  both["prior_from_goal"]["goals"] = {4, 7};
  EXPECT_EQ(refusal(both), "accepted");
  // An empty grid is a map that knows nothing (uniform everywhere), not an error.
  json empty = routesDoc();
  empty["routes"]["size"] = {0, 0};
  empty["routes"]["counts"] = json::array();
  EXPECT_EQ(refusal(empty), "accepted");
}

TEST(RouteMapJson, AFileIsRefusedByItsOwnName) {
  const auto path = std::filesystem::temp_directory_path() / "intent_route_map_json_test.json";
  json doc = routesDoc();
  doc["routes"]["counts"][1][2] = 9;
  std::ofstream(path) << doc.dump();
  try {
    readInferenceParams(path.string());
    ADD_FAILURE() << "accepted heading 9";
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.path(), path.string());
    EXPECT_NE(std::string(e.what()).find("/routes/counts/1/2: heading"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(RouteMapJson, InferenceRefusesGoalsTheMapWasNotLearntFor) {
  const inference::InferenceParams read = inferenceParamsFromJson(routesDoc(), "p.json");
  EXPECT_NO_THROW(inference::GoalInference(kGoals, read));
  const std::vector<inference::Goal> swapped = {kGoals[1], kGoals[0]};
  try {
    inference::GoalInference refused(swapped, read);
    ADD_FAILURE() << "accepted goals in another order";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("routes is over goals [4, 7] but the goals are [7, 4]"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace intent::data
