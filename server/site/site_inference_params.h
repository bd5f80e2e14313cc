#pragma once
// The site's "inference_params": fitted goal-inference parameters (intent-eval fit --out),
// named by file (a path relative to --data) or given inline as that file's object. A named
// file is read by loadSiteData and inlined into the site document, so that a recording (which
// keeps the document) keeps the values used and a replay reuses them.

#include <optional>
#include <string>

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
void loadSiteInferenceParams(SiteInferenceParams& site, nlohmann::json& document, const std::string& data_dir);

}  // namespace intent::server
