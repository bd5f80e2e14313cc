// A site's fitted goal-inference parameters: inline, or a named file that loadSiteData reads and
// inlines into the document (which recordings keep, so a replay parses the same values).

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <tuple>

#include <gtest/gtest.h>

#include "intent/data/data_file_error.h"
#include "intent/json/json_check.h"
#include "site/site_config.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer
namespace {

using nlohmann::json;

const json kFitted = {
    {"params", {{"velocity_sigma_mps", 1.0}, {"obstacle_horizon_s", 1.0}, {"companion_distance_m", 2.5}}},
    {"fit", {{"trained_on", {"eth"}}}}};

TEST(SiteInferenceParams, InlineValuesAreParsedAndAbsentMeansNone) {
  EXPECT_FALSE(parseSite(demoSiteDocument()).inference.params.has_value());
  json doc = demoSiteDocument();
  doc["inference_params"] = kFitted;
  const SiteConfig site = parseSite(doc);
  ASSERT_TRUE(site.inference.params.has_value());
  EXPECT_FALSE(site.inference.params->fit_velocity_noise);
  EXPECT_DOUBLE_EQ(site.inference.params->fixed_velocity_sigma_mps, 1.0);
  EXPECT_DOUBLE_EQ(site.inference.params->companion_distance_m, 2.5);
}

TEST(SiteInferenceParams, ANamedFileIsReadAndInlinedSoAReplayParsesTheSameValues) {
  const auto dir = std::filesystem::temp_directory_path() / ("intent_site_params_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "fitted.json") << kFitted.dump();
  json doc = demoSiteDocument();
  doc["inference_params"] = "fitted.json";
  SiteConfig site = parseSite(doc);
  EXPECT_FALSE(site.inference.params.has_value());  // not read before loadSiteData
  loadSiteData(site, dir.string());
  ASSERT_TRUE(site.inference.params.has_value());
  EXPECT_DOUBLE_EQ(site.inference.params->obstacle_horizon_s, 1.0);
  const json& kept = site.document["inference_params"];
  EXPECT_EQ(kept["file"], "fitted.json");
  EXPECT_EQ(kept["params"], kFitted["params"]);
  // What a replay does with the recorded document: the same values, no file needed.
  const SiteConfig replayed = parseSite(site.document);
  ASSERT_TRUE(replayed.inference.params.has_value());
  EXPECT_DOUBLE_EQ(replayed.inference.params->companion_distance_m, 2.5);
  std::filesystem::remove_all(dir);
}

TEST(SiteInferenceParams, ABadValueIsRefusedByItsPath) {
  json doc = demoSiteDocument();
  doc["inference_params"] = {{"params", {{"velocity_sigma", 1.0}}}};
  try {
    parseSite(doc);
    FAIL() << "accepted an unknown parameter";
  } catch (const JsonError& e) {
    EXPECT_EQ(e.path(), "/inference_params/params/velocity_sigma");
    EXPECT_EQ(e.reason(), "unknown parameter");
  }
  doc["inference_params"] = 3;
  EXPECT_THROW(parseSite(doc), JsonError);
}

// A goal transition prior over the demo's goals (ids 1, 2, 3), or over others.
json withPrior(std::vector<int> ids) {
  json p = kFitted;
  p["prior_from_goal"] = {{"goals", ids}, {"rows", {{0.1, 0.8, 0.1}, {0.5, 0.0, 0.5}, {0.3, 0.3, 0.4}}}};
  return p;
}

TEST(SiteInferenceParams, ATransitionPriorOverTheSitesGoalsIsUsedAndOverOthersRefused) {
  json doc = demoSiteDocument();
  doc["inference_params"] = withPrior({1, 2, 3});
  const SiteConfig site = parseSite(doc);
  ASSERT_TRUE(site.inference.params.has_value());
  EXPECT_DOUBLE_EQ(site.inference.params->prior_from_goal[0][1], 0.8);
  EXPECT_EQ(goalsMismatch(site.inference, site.goals).why, "");
  EXPECT_EQ(goalsMismatch(site.inference, {site.goals[0], site.goals[1]}).member, "prior_from_goal")
      << "PUT /v1/goals is refused";

  doc["inference_params"] = withPrior({1, 3, 2});
  try {
    parseSite(doc);
    FAIL() << "accepted a prior over the goals in another order";
  } catch (const JsonError& e) {
    EXPECT_EQ(e.path(), "/inference_params/prior_from_goal/goals");
    EXPECT_NE(e.reason().find("over goals [1, 3, 2] but the goals are [1, 2, 3]"), std::string::npos) << e.reason();
  }
  doc["inference_params"] = withPrior({1, 2, 3});
  doc["inference_params"]["prior_from_goal"]["rows"][1] = {0.5, 0.1, 0.5};
  try {
    parseSite(doc);
    FAIL() << "accepted a row summing to 1.1";
  } catch (const JsonError& e) {
    EXPECT_EQ(e.path(), "/inference_params/prior_from_goal/rows/1");
  }
}

TEST(SiteInferenceParams, ANamedPriorIsKeptForReplayAndOneOverOtherGoalsRefusedNamingTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("intent_site_prior_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "prior.json") << withPrior({1, 2, 3}).dump();
  json doc = demoSiteDocument();
  doc["inference_params"] = "prior.json";
  SiteConfig kept = parseSite(doc);
  loadSiteData(kept, dir.string());
  // What a recording keeps and a replay parses: the prior with the values.
  const SiteConfig replayed = parseSite(kept.document);
  ASSERT_TRUE(replayed.inference.params.has_value());
  EXPECT_EQ(replayed.inference.params->prior_from_goal, kept.inference.params->prior_from_goal);
  EXPECT_EQ(replayed.inference.params->prior_from_goal_ids, (std::vector<int>{1, 2, 3}));

  std::ofstream(dir / "prior.json") << withPrior({1, 2, 4}).dump();
  SiteConfig site = parseSite(doc);
  try {
    loadSiteData(site, dir.string());
    ADD_FAILURE() << "accepted a prior over goal 4, which the site does not have";
  } catch (const data::DataFileError& e) {
    EXPECT_EQ(e.path(), (dir / "prior.json").string());
    EXPECT_NE(std::string(e.what()).find("/prior_from_goal/goals: "), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// A route map over the demo's goals (ids 1, 2, 3), or over others: two counts on a 3 x 2 grid.
json withRoutes(std::vector<int> ids) {
  json p = kFitted;
  p["params"]["route_weight"] = 1.5;
  p["routes"] = {{"goals", ids},         {"cell_m", 2.0},  {"prior_tracks", 2.0},
                 {"origin", {0.0, 0.0}}, {"size", {3, 2}}, {"counts", {{0, 0, 0, 1, 5}, {2, 1, 4, 2, 3}}}};
  return p;
}

TEST(SiteInferenceParams, ARouteMapOverTheSitesGoalsIsUsedAndOverOthersRefused) {
  json doc = demoSiteDocument();
  doc["inference_params"] = withRoutes({1, 2, 3});
  const SiteConfig site = parseSite(doc);
  ASSERT_TRUE(site.inference.params.has_value());
  ASSERT_NE(site.inference.params->routes, nullptr);
  EXPECT_EQ(site.inference.params->routes->counts().size(), 2u);
  EXPECT_DOUBLE_EQ(site.inference.params->route_weight, 1.5);
  EXPECT_EQ(goalsMismatch(site.inference, site.goals).why, "");
  const GoalsMismatch fewer = goalsMismatch(site.inference, {site.goals[0], site.goals[1]});
  EXPECT_EQ(fewer.member, "routes") << "PUT /v1/goals is refused";
  EXPECT_NE(fewer.why.find("routes is over goals [1, 2, 3] but the goals are [1, 2]"), std::string::npos) << fewer.why;

  doc["inference_params"] = withRoutes({2, 1, 3});
  try {
    parseSite(doc);
    FAIL() << "accepted a route map over the goals in another order";
  } catch (const JsonError& e) {
    EXPECT_EQ(e.path(), "/inference_params/routes/goals");
    EXPECT_NE(e.reason().find("over goals [2, 1, 3] but the goals are [1, 2, 3]"), std::string::npos) << e.reason();
  }
  doc["inference_params"] = withRoutes({1, 2, 3});
  doc["inference_params"]["routes"]["counts"][1][2] = 8;
  try {
    parseSite(doc);
    FAIL() << "accepted heading 8";
  } catch (const JsonError& e) {
    EXPECT_EQ(e.path(), "/inference_params/routes/counts/1/2");
  }
}

TEST(SiteInferenceParams, ANamedRouteMapIsKeptForReplayAndOneOverOtherGoalsRefusedNamingTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("intent_site_routes_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "routes.json") << withRoutes({1, 2, 3}).dump();
  json doc = demoSiteDocument();
  doc["inference_params"] = "routes.json";
  SiteConfig kept = parseSite(doc);
  loadSiteData(kept, dir.string());
  ASSERT_TRUE(kept.inference.params.has_value() && kept.inference.params->routes);
  // What a recording keeps (the document) and a replay parses: the same map, no file needed.
  std::filesystem::remove(dir / "routes.json");
  const SiteConfig replayed = parseSite(kept.document);
  ASSERT_TRUE(replayed.inference.params.has_value());
  ASSERT_NE(replayed.inference.params->routes, nullptr);
  const auto a = kept.inference.params->routes->counts(), b = replayed.inference.params->routes->counts();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::tie(a[i].x, a[i].y, a[i].heading, a[i].goal), std::tie(b[i].x, b[i].y, b[i].heading, b[i].goal));
    EXPECT_EQ(a[i].tracks, b[i].tracks);
  }
  EXPECT_DOUBLE_EQ(replayed.inference.params->route_weight, 1.5);

  std::ofstream(dir / "routes.json") << withRoutes({1, 2, 4}).dump();
  SiteConfig site = parseSite(doc);
  try {
    loadSiteData(site, dir.string());
    ADD_FAILURE() << "accepted a route map over goal 4, which the site does not have";
  } catch (const data::DataFileError& e) {
    EXPECT_EQ(e.path(), (dir / "routes.json").string());
    EXPECT_NE(std::string(e.what()).find("/routes/goals: "), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace intent::server
