#include "intent/data/calibration.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "intent/data/data_file_error.h"
#include "intent/data/json_file.h"
#include "intent/data/parse_number.h"

namespace intent::data {

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataFileError(path, 0, "cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t lineOf(const std::string& text, std::size_t offset) {
  return 1 +
         static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

// The classic locale's \w and \s, which is what std::regex used: ASCII only.
bool isWordChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }

// Every name="value" pair of an element, the later of a repeated name winning: what the regex
// (\w+)\s*=\s*"([^"]*)" finds searched left to right, scanned by hand (std::regex compiled per
// element was most of the reader's time, and all of it under the fuzzer's sanitizers). A name is
// a whole run of word characters; a run not followed by = and a quoted value is skipped.
std::map<std::string, std::string> attributePairs(std::string_view element) {
  std::map<std::string, std::string> out;
  std::size_t at = 0;
  while (at < element.size()) {
    if (!isWordChar(element[at])) {
      ++at;
      continue;
    }
    const std::size_t name_begin = at;
    while (at < element.size() && isWordChar(element[at])) ++at;
    const std::size_t name_end = at;
    std::size_t p = at;
    while (p < element.size() && isSpace(element[p])) ++p;
    if (p == element.size() || element[p] != '=') continue;
    ++p;
    while (p < element.size() && isSpace(element[p])) ++p;
    if (p == element.size() || element[p] != '"') continue;
    const std::size_t value_begin = p + 1;
    const std::size_t value_end = element.find('"', value_begin);
    if (value_end == std::string_view::npos) break;  // no later pair can close either
    out[std::string(element.substr(name_begin, name_end - name_begin))] =
        std::string(element.substr(value_begin, value_end - value_begin));
    at = value_end + 1;
  }
  return out;
}

// The attributes of the first <tag .../> element.
std::map<std::string, std::string> attributes(const std::string& text, const std::string& path, const std::string& tag,
                                              std::size_t& line) {
  const std::size_t at = text.find("<" + tag);
  if (at == std::string::npos) throw DataFileError(path, 0, "no <" + tag + "> element");
  const std::size_t end = text.find('>', at);
  if (end == std::string::npos) throw DataFileError(path, lineOf(text, at), "<" + tag + "> is not closed");
  line = lineOf(text, at);
  const std::string element = text.substr(at, end - at);
  return attributePairs(element);
}

double number(const std::map<std::string, std::string>& attrs, const std::string& key, const std::string& path,
              std::size_t line, const std::string& tag) {
  const auto it = attrs.find(key);
  if (it == attrs.end()) throw DataFileError(path, line, "<" + tag + "> has no " + key);
  return parseFiniteNumber(it->second, path, line, "<" + tag + "> " + key);
}

// An image side in pixels: a whole number, 1..100000 (a double beyond int's range converted to
// int is undefined behaviour: fuzz_tsai_calibration found width="5.7e12").
int pixels(const std::map<std::string, std::string>& attrs, const std::string& key, const std::string& path,
           std::size_t line, const std::string& tag) {
  const double v = number(attrs, key, path, line, tag);
  if (v != std::floor(v) || v < 1.0 || v > 100000.0)
    throw DataFileError(
        path, line,
        "<" + tag + "> " + key + " must be a whole number of pixels in 1..100000, got '" + attrs.at(key) + "'");
  return static_cast<int>(v);
}

}  // namespace

vision::TsaiCalibration readTsaiCalibration(const std::string& path, std::string* name) {
  const std::string text = slurp(path);
  std::size_t line = 0;
  const auto camera = attributes(text, path, "Camera", line);
  if (name) *name = camera.count("name") ? camera.at("name") : path;
  vision::TsaiCalibration c;
  const auto geometry = attributes(text, path, "Geometry", line);
  c.width = pixels(geometry, "width", path, line, "Geometry");
  c.height = pixels(geometry, "height", path, line, "Geometry");
  c.dpx_mm = number(geometry, "dpx", path, line, "Geometry");
  c.dpy_mm = number(geometry, "dpy", path, line, "Geometry");
  const auto intrinsic = attributes(text, path, "Intrinsic", line);
  c.focal_mm = number(intrinsic, "focal", path, line, "Intrinsic");
  c.kappa1_per_mm2 = number(intrinsic, "kappa1", path, line, "Intrinsic");
  c.cx_px = number(intrinsic, "cx", path, line, "Intrinsic");
  c.cy_px = number(intrinsic, "cy", path, line, "Intrinsic");
  c.sx = number(intrinsic, "sx", path, line, "Intrinsic");
  const auto extrinsic = attributes(text, path, "Extrinsic", line);
  c.tx_mm = number(extrinsic, "tx", path, line, "Extrinsic");
  c.ty_mm = number(extrinsic, "ty", path, line, "Extrinsic");
  c.tz_mm = number(extrinsic, "tz", path, line, "Extrinsic");
  c.rx_rad = number(extrinsic, "rx", path, line, "Extrinsic");
  c.ry_rad = number(extrinsic, "ry", path, line, "Extrinsic");
  c.rz_rad = number(extrinsic, "rz", path, line, "Extrinsic");
  return c;
}

std::unique_ptr<vision::TsaiCamera> readTsaiCamera(const std::string& path) {
  std::string name;
  const vision::TsaiCalibration c = readTsaiCalibration(path, &name);
  try {
    return std::make_unique<vision::TsaiCamera>(name, c);
  } catch (const std::invalid_argument& e) {
    throw DataFileError(path, 0, e.what());
  }
}

vision::PinholeCalibration readPinholeCalibration(const std::string& path, const std::string& view, int width,
                                                  int height) {
  using nlohmann::json;
  const json doc = readJsonFile(path);
  if (!doc.contains(view)) throw DataFileError(path, 0, "/" + view + ": no such camera");
  const json& cam = doc[view];
  const auto numbers = [&](const char* key, std::size_t count, double* out) {
    const std::string where = "/" + view + "/" + key;
    if (!cam.contains(key)) throw DataFileError(path, 0, where + ": missing");
    std::vector<double> flat;
    const json& j = cam[key];
    const auto take = [&](const json& v) {
      if (!v.is_number()) throw DataFileError(path, 0, where + ": expected numbers");
      flat.push_back(v.get<double>());
    };
    for (const json& row : j) {
      if (row.is_array())
        for (const json& v : row) take(v);
      else take(row);
    }
    if (flat.size() != count)
      throw DataFileError(
          path, 0, where + ": expected " + std::to_string(count) + " numbers, found " + std::to_string(flat.size()));
    for (std::size_t i = 0; i < count; ++i) {
      if (!std::isfinite(flat[i])) throw DataFileError(path, 0, where + ": not finite");
      out[i] = flat[i];
    }
  };
  vision::PinholeCalibration c;
  c.width = width;
  c.height = height;
  numbers("K", 9, c.k);
  numbers("dist", 5, c.dist);
  numbers("R", 9, c.r);
  numbers("t", 3, c.t);
  c.world_unit_m = 0.001;
  return c;
}

}  // namespace intent::data
