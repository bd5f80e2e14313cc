#include "site/site_inference_params.h"

#include <filesystem>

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
    // The message reads "site: /params/x: reason"; the site's path is /inference_params/params/x.
    const std::string what = e.what();
    const auto at = what.find("/params");
    if (at == std::string::npos) throw JsonError("/inference_params", what);
    const auto colon = what.find(": ", at);
    throw JsonError("/inference_params" + what.substr(at, colon - at),
                    colon == std::string::npos ? "invalid fitted parameters" : what.substr(colon + 2));
  }
  return out;
}

void loadSiteInferenceParams(SiteInferenceParams& site, nlohmann::json& document, const std::string& data_dir) {
  if (site.file.empty()) return;
  const std::string path = (std::filesystem::path(data_dir) / site.file).string();
  data::InferenceParamsFile file = data::readInferenceParams(path);
  site.params = file.params;
  nlohmann::json inlined = file.document;
  inlined["file"] = site.file;
  document["inference_params"] = inlined;
}

}  // namespace intent::server
