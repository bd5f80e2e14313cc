#include "intent/json/json_check.h"

#include <cmath>
#include <sstream>

namespace intent::json_check {

namespace {

std::string describe(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

std::string childPath(const std::string& path, const std::string& key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~') escaped += "~0";
    else if (c == '/') escaped += "~1";
    else escaped += c;
  }
  return path + "/" + escaped;
}

std::string childPath(const std::string& path, std::size_t index) { return path + "/" + std::to_string(index); }

const nlohmann::json& requireObject(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw JsonError(path, "must be an object");
  return j;
}

const nlohmann::json& requireArray(const nlohmann::json& j, const std::string& path, std::size_t min_items,
                                   std::size_t max_items) {
  if (!j.is_array()) throw JsonError(path, "must be an array");
  if (j.size() < min_items) throw JsonError(path, "must have at least " + std::to_string(min_items) + " items");
  if (j.size() > max_items) throw JsonError(path, "must have at most " + std::to_string(max_items) + " items");
  return j;
}

const nlohmann::json& member(const nlohmann::json& object, const std::string& key, const std::string& path) {
  requireObject(object, path);
  const auto it = object.find(key);
  if (it == object.end()) throw JsonError(childPath(path, key), "is required");
  return *it;
}

void onlyMembers(const nlohmann::json& object, std::initializer_list<const char*> allowed, const std::string& path) {
  requireObject(object, path);
  for (const auto& [key, value] : object.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) throw JsonError(childPath(path, key), "is not a known member");
  }
}

double finiteNumber(const nlohmann::json& j, const std::string& path, double min, double max) {
  if (!j.is_number()) throw JsonError(path, "must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw JsonError(path, "must be finite");
  if (v < min || v > max)
    throw JsonError(path, "must be in [" + describe(min) + ", " + describe(max) + "], got " + describe(v));
  return v;
}

double numberOr(const nlohmann::json& object, const std::string& key, const std::string& path, double fallback,
                double min, double max) {
  requireObject(object, path);
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  return finiteNumber(*it, childPath(path, key), min, max);
}

long long integer(const nlohmann::json& j, const std::string& path, long long min, long long max) {
  if (!j.is_number_integer()) throw JsonError(path, "must be an integer");
  // Unsigned values above the signed range compare as out of range instead of wrapping.
  if (j.is_number_unsigned() && j.get<unsigned long long>() > static_cast<unsigned long long>(max))
    throw JsonError(path, "must be at most " + std::to_string(max));
  const long long v = j.get<long long>();
  if (v < min || v > max)
    throw JsonError(path,
                    "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + std::to_string(v));
  return v;
}

std::string string(const nlohmann::json& j, const std::string& path, std::size_t max_length) {
  if (!j.is_string()) throw JsonError(path, "must be a string");
  const auto& s = j.get_ref<const std::string&>();
  if (s.empty()) throw JsonError(path, "must not be empty");
  if (s.size() > max_length) throw JsonError(path, "must be at most " + std::to_string(max_length) + " characters");
  return s;
}

Point2 point(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2) throw JsonError(path, "must be [x, y]");
  return {finiteNumber(j[0], childPath(path, std::size_t{0})), finiteNumber(j[1], childPath(path, std::size_t{1}))};
}

}  // namespace intent::json_check
