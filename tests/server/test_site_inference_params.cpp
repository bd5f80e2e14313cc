// A site's fitted goal-inference parameters: inline, or a named file that loadSiteData reads and
// inlines into the document (which recordings keep, so a replay parses the same values).

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace intent::server
