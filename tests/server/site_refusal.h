#pragma once
// What parseSite says of a site document: "accepted", or the refusal's JSON path and reason, so
// that a test can check both that a bad site is refused and that the message names the place.

#include <string>

#include <nlohmann/json.hpp>

#include "intent/json/json_check.h"
#include "site/site_config.h"

namespace intent::server {

inline std::string refusal(const nlohmann::json& site) {
  try {
    parseSite(site);
  } catch (const json_check::JsonError& e) {
    return e.path() + ": " + e.reason();
  }
  return "accepted";
}

}  // namespace intent::server
