#pragma once
// Checking untrusted JSON (site files, request bodies) field by field, so that every refusal
// names the JSON Pointer of the offending value and why: {"error": reason, "path": "/goals/0/id"}.

#include <cstddef>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace intent::json_check {

class JsonError : public std::runtime_error {
 public:
  JsonError(std::string path, const std::string& reason)
      : std::runtime_error(path.empty() ? reason : path + ": " + reason), path_(std::move(path)), reason_(reason) {}
  const std::string& path() const { return path_; }  // JSON Pointer, "" for the whole document
  const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

// A JSON Pointer one level down (escapes '~' and '/' as RFC 6901 says).
std::string childPath(const std::string& path, const std::string& key);
std::string childPath(const std::string& path, std::size_t index);

// Each throws JsonError naming path (or path/key) when the value is missing or of the wrong kind.
const nlohmann::json& requireObject(const nlohmann::json& j, const std::string& path);
const nlohmann::json& requireArray(const nlohmann::json& j, const std::string& path, std::size_t min_items = 0,
                                   std::size_t max_items = static_cast<std::size_t>(-1));
const nlohmann::json& member(const nlohmann::json& object, const std::string& key, const std::string& path);
// Rejects members not in allowed (a typo in a site file must not be silently ignored).
void onlyMembers(const nlohmann::json& object, std::initializer_list<const char*> allowed, const std::string& path);

double finiteNumber(const nlohmann::json& j, const std::string& path, double min = -1e300, double max = 1e300);
double numberOr(const nlohmann::json& object, const std::string& key, const std::string& path, double fallback,
                double min = -1e300, double max = 1e300);
long long integer(const nlohmann::json& j, const std::string& path, long long min, long long max);
std::string string(const nlohmann::json& j, const std::string& path, std::size_t max_length = 256);
// [x, y], finite.
struct Point2 {
  double x, y;
};
Point2 point(const nlohmann::json& j, const std::string& path);

}  // namespace intent::json_check
