#pragma once
// The site's "inference_params": fitted goal-inference parameters (intent-eval fit --out),
// named by file (a path relative to --data) or given inline as that file's object. A named
// file is read by loadSiteData and inlined into the site document, so that a recording (which
// keeps the document) keeps the values used and a replay reuses them.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "inference/goal_inference.h"

namespace intent::server {

struct SiteInferenceParams {
  std::string file;                                  // as named in the site, empty if inline/none
  std::optional<inference::InferenceParams> params;  // set once known (inline, or file read)
};

// From the site document's /inference_params (absent: nothing). Throws JsonError.
SiteInferenceParams parseSiteInferenceParams(const nlohmann::json& doc);
// Reads a named file (relative to data_dir) and inlines it into document["inference_params"]
// ({"file", "params", "fit"}). Throws data::DataFileError naming the file.
// Then checks a transition prior's and a route map's goals (prior_from_goal.goals,
// routes.goals) are the site's goals, in order.
void loadSiteInferenceParams(SiteInferenceParams& site, nlohmann::json& document, const std::string& data_dir,
                             const std::vector<inference::Goal>& goals);
// Why params' transition prior or route map cannot be used with these goals (learnt for other
// goals, or another order): `member` is the file's member at fault ("prior_from_goal" or
// "routes"), `why` the reason; both empty when they can or there is none. The site refuses to
// load such a pair, and PUT /v1/goals to change the goals under it.
struct GoalsMismatch {
  std::string member, why;
};
GoalsMismatch goalsMismatch(const SiteInferenceParams& site, const std::vector<inference::Goal>& goals);

}  // namespace intent::server
