#include "intent/data/trajectories.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "intent/data/data_file_error.h"
#include "intent/data/goals_json.h"

namespace intent::data {
namespace {

class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    // Unique across the test processes ctest runs in parallel (pid) and the files one test
    // holds at once (this object's address).
    path_ = (std::filesystem::temp_directory_path() / ("intent_test_" + std::to_string(::getpid()) + "_" +
                                                       std::to_string(reinterpret_cast<std::uintptr_t>(this)) + ".txt"))
                .string();
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

TEST(Obsmat, ReadsFramesAsSecondsAndSortsByTimeThenId) {
  TempFile f("  12 2 1.0 0 2.0 0 0 0\n 6 1 3.0 0 4.0 0 0 0\n\n 12 1 3.5 0 4.5 0 0 0\n");
  const TrajectorySet set = readObsmat(f.path(), 0.4 / 6.0);
  ASSERT_EQ(set.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(set.samples[0].t_s, 0.4);
  EXPECT_EQ(set.samples[1].id, 1u);
  EXPECT_DOUBLE_EQ(set.samples[1].t_s, 0.8);
  EXPECT_EQ(set.samples[2].position, (Vec2{1.0, 2.0}));  // x is column 3, y column 5
}

TEST(Obsmat, ABadLineIsReportedWithFileAndLine) {
  TempFile f("6 1 3.0 0 4.0 0 0 0\n12 1 3.5 0 4.5 0 0\n");
  try {
    readObsmat(f.path(), 0.1);
    FAIL() << "accepted a short line";
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_NE(std::string(e.what()).find(f.path() + ":2:"), std::string::npos) << e.what();
  }
  TempFile nan("6 1 nan 0 4.0 0 0 0\n");
  EXPECT_THROW(readObsmat(nan.path(), 0.1), DataFileError);
  EXPECT_THROW(readObsmat("/nonexistent/obsmat.txt", 0.1), DataFileError);
}

TEST(TrajectoriesCsv, SkipsAHeaderAndRejectsDuplicates) {
  TempFile ok("t,id,x,y\n0.0,1,0,0\n0.4,1,0.5,0\n");
  EXPECT_EQ(readTrajectoriesCsv(ok.path()).samples.size(), 2u);
  TempFile dup("0.0,1,0,0\n0.0,1,0.5,0\n");
  EXPECT_THROW(readTrajectoriesCsv(dup.path()), DataFileError);
  TempFile bad_id("0.0,1.5,0,0\n");
  EXPECT_THROW(readTrajectoriesCsv(bad_id.path()), DataFileError);
}

TEST(TrajectoriesCsv, ARepeatedIdAtOneTimeIsRefusedNamingItsLineOrDedupedKeepingTheFirst) {
  TempFile dup("t,id,x,y\n0.0,1,0,0\n0.4,1,0.5,0\n0.0,2,9,9\n0.4,1,7,7\n0.4,1,8,8\n");
  try {
    readTrajectoriesCsv(dup.path());
    FAIL() << "accepted a repeated (id, t)";
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.line(), 5u) << e.what();  // the first repeat of line 3
    EXPECT_NE(std::string(e.what()).find("first on line 3"), std::string::npos) << e.what();
  }
  const TrajectorySet set = readTrajectoriesCsv(dup.path(), true);
  EXPECT_EQ(set.duplicates_dropped, 2u);
  ASSERT_EQ(set.samples.size(), 3u);
  EXPECT_EQ(set.samples[2].id, 1u);
  EXPECT_EQ(set.samples[2].position, (Vec2{0.5, 0.0}));  // line 3, the first at t = 0.4
}

TEST(SganText, ReadsTabSeparatedFramesAsSeconds) {
  TempFile f("0.0\t1.0\t11.2\t3.7\n10.0\t1.0\t11.4\t3.2\n");
  const TrajectorySet set = readSganText(f.path(), 0.04);
  ASSERT_EQ(set.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(set.samples[1].t_s, 0.4);
  EXPECT_EQ(set.samples[1].position, (Vec2{11.4, 3.2}));
  TempFile bad("0.0\t1.0\t11.2\n");
  EXPECT_THROW(readSganText(bad.path(), 0.04), DataFileError);
}

TEST(GoalsCsv, ReadsGoalsAndNamesTheBadLine) {
  TempFile ok("id,x,y,radius\n3,1,2,0.5\n7,-1,-2,1\n");
  const auto goals = readGoalsCsv(ok.path());
  ASSERT_EQ(goals.size(), 2u);
  EXPECT_EQ(goals[1].id, 7);
  EXPECT_DOUBLE_EQ(goals[0].radius_m, 0.5);
  TempFile bad("3,1,2,0.5\n4,1,2,-1\n");
  try {
    readGoalsCsv(bad.path());
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.line(), 2u);
  }
}

TEST(GoalsJson, ReadsTheApisGoalFormAndNamesTheBadValueByItsPath) {
  TempFile ok(R"({"goals": [{"id": 1, "name": "door", "position": [2.0, 3.5], "radius": 0.8},
                            {"id": 2, "position": [-1, 0]}]})");
  const std::string json_path = ok.path() + ".json";
  std::filesystem::copy_file(ok.path(), json_path, std::filesystem::copy_options::overwrite_existing);
  const auto goals = readGoals(json_path);
  std::filesystem::remove(json_path);
  ASSERT_EQ(goals.size(), 2u);
  EXPECT_EQ(goals[0].name, "door");
  EXPECT_DOUBLE_EQ(goals[0].radius_m, 0.8);
  EXPECT_DOUBLE_EQ(goals[0].position.y, 3.5);
  EXPECT_EQ(goals[1].name, "goal 2");
  EXPECT_DOUBLE_EQ(goals[1].radius_m, 0.5);  // the site's default
  // What GET /v1/goals answers reads back as the same goals.
  EXPECT_EQ(parseGoals(goalsJson(goals)["goals"], "/goals")[0].name, "door");
  TempFile bad(R"({"goals": [{"id": 1, "position": [0, 0]}, {"id": 2, "position": [0, 1], "radius": -2}]})");
  try {
    readGoalsJson(bad.path());
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.path() + ": /goals/1/radius: must be in [0.05, 10], got -2"),
              std::string::npos)
        << e.what();
  }
  // The old form (x and y beside each other) is refused by name, not read as something else.
  TempFile old_form(R"({"goals": [{"id": 1, "x": 0, "y": 0}]})");
  try {
    readGoalsJson(old_form.path());
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/goals/0/x: is not a known member"), std::string::npos) << e.what();
  }
  TempFile broken("{\"goals\": [");
  EXPECT_THROW(readGoalsJson(broken.path()), DataFileError);
  TempFile dup(R"({"goals": [{"id": 1, "position": [0, 0]}, {"id": 1, "position": [0, 1]}]})");
  EXPECT_THROW(readGoalsJson(dup.path()), DataFileError);
  // fuzz_goals_json's finding: a number beyond a double's range made nlohmann throw
  // out_of_range, which escaped the reader instead of naming the file.
  TempFile overflow(R"({"goals": [{"id": 1, "position": [4444444440000000000000000000018888888888888e88536, 0]}]})");
  try {
    readGoalsJson(overflow.path());
    FAIL() << "accepted a number beyond a double's range";
  } catch (const DataFileError& e) {
    EXPECT_NE(std::string(e.what()).find(overflow.path() + ": not valid JSON: "), std::string::npos) << e.what();
  }
}

TEST(Destinations, ReadsPoints) {
  TempFile f("  -2.0e+01   5.8566027e+00\n   1.5107171e+01   5.5659299e+00\n");
  const auto goals = readDestinations(f.path(), 1.0);
  ASSERT_EQ(goals.size(), 2u);
  EXPECT_DOUBLE_EQ(goals[0].position.x, -20.0);
}

}  // namespace
}  // namespace intent::data
