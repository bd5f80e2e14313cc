#include "site/site_inference_params.h"

#include <filesystem>
#include <stdexcept>

#include "intent/data/data_file_error.h"
#include "intent/data/inference_params_json.h"
#include "intent/json/json_check.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

SiteInferenceParams parseSiteInferenceParams(const nlohmann::json& doc) {
  SiteInferenceParams out;
  if (!doc.contains("inference_params")) return out;
  const nlohmann::json& p = doc["inference_params"];
  if (p.is_string()) {
    out.file = p.get<std::string>();
    if (out.file.empty()) throw JsonError("/inference_params", "must name a file or be an object");
    return out;
  }
  if (!p.is_object()) throw JsonError("/inference_params", "must name a file or be an object with \"params\"");
  try {
    out.params = data::inferenceParamsFromJson(p, "site");
  } catch (const data::DataFileError& e) {
    // The message reads "site: /params/x: reason" (or /prior_from_goal/..., /routes/...); the site's path is
    // /inference_params/params/x.
    const std::string what = e.what();
    const auto slash = what.find(" /");
    const auto at = slash == std::string::npos ? std::string::npos : slash + 1;
    if (at == std::string::npos) throw JsonError("/inference_params", what);
    const auto colon = what.find(": ", at);
    throw JsonError("/inference_params" + what.substr(at, colon - at),
                    colon == std::string::npos ? "invalid fitted parameters" : what.substr(colon + 2));
  }
  return out;
}

GoalsMismatch goalsMismatch(const SiteInferenceParams& site, const std::vector<inference::Goal>& goals) {
  if (!site.params) return {};
  // Each learnt part checked alone, so that the refusal names the one at fault.
  inference::InferenceParams prior_only = *site.params, routes_only = *site.params;
  prior_only.routes = nullptr;
  routes_only.prior_from_goal.clear();
  routes_only.prior_from_goal_ids.clear();
  const auto refusal = [&](const inference::InferenceParams& params) -> std::string {
    try {
      inference::GoalInference check(goals, params);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  if (!site.params->prior_from_goal_ids.empty())
    if (const std::string why = refusal(prior_only); !why.empty())
      return {"prior_from_goal", why +
                                     " (the site's goals, in order): learn the prior for these goals (intent-eval "
                                     "fit-prior) or use the goals it was learnt for"};
  if (site.params->routes)
    if (const std::string why = refusal(routes_only); !why.empty())
      return {"routes", why +
                            " (the site's goals, in order): learn the route map for these goals (intent-eval "
                            "fit-prior) or use the goals it was learnt for"};
  return {};
}

void loadSiteInferenceParams(SiteInferenceParams& site, nlohmann::json& document, const std::string& data_dir,
                             const std::vector<inference::Goal>& goals) {
  if (site.file.empty()) return;
  const std::string path = (std::filesystem::path(data_dir) / site.file).string();
  data::InferenceParamsFile file = data::readInferenceParams(path);
  site.params = file.params;
  if (const GoalsMismatch m = goalsMismatch(site, goals); !m.why.empty())
    throw data::DataFileError(path, 0, "/" + m.member + "/goals: " + m.why);
  nlohmann::json inlined = file.document;
  inlined["file"] = site.file;
  document["inference_params"] = inlined;
}

}  // namespace intent::server
