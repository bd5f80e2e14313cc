#include "site/camera_config.h"

#include <iterator>
#include <string>
#include <vector>

#include "intent/dds/belief_partition.h"
#include "intent/json/json_check.h"
#include "site/site_region.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

namespace {

using nlohmann::json;

// Where in the site file the camera is, and what its parse needs of the rest of the site.
struct CameraAt {
  const std::string& path;  // "/cameras/<index>"
  std::size_t index;
  const inference::Region& floor;
  double tracking_hz;
};

std::string hz(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s + " Hz";
}

// A camera read on the clock: its rate, at most the clock's (one frame per clock tick at most;
// a faster one would lose frames without a word).
double clockRate(const json& j, const CameraAt& at, double fallback, const char* kind) {
  const double rate = numberOr(j, "rate_hz", at.path, fallback, 0.1, 1000.0);
  if (rate > at.tracking_hz * (1.0 + 1e-12))
    throw JsonError(childPath(at.path, "rate_hz"),
                    std::string("a ") + kind +
                        " camera gives at most one frame per clock tick: at most rates.tracking_hz (" +
                        hz(at.tracking_hz) + ")" + (j.contains("rate_hz") ? "" : "; its default is " + hz(fallback)));
  return rate;
}

// The rate used to be a kind's "fps" beside an unused camera "rate_hz": refused, naming the one
// that counts, so that no old file silently changes its meaning.
void refuseOldRate(const json& object, const std::string& object_path, const CameraAt& at) {
  if (object.is_object() && object.contains("fps"))
    throw JsonError(childPath(object_path, "fps"),
                    "renamed: a camera has one rate, " + childPath(at.path, "rate_hz") + " (Hz); move the value there");
}

SimulatedCameraConfig parseSimulated(const json& j, const CameraAt& at) {
  SimulatedCameraConfig c;
  const std::string sp = childPath(at.path, "simulated");
  const json& s = member(j, "simulated", at.path);
  onlyMembers(s,
              {"foot", "height_m", "field_of_view", "noise_std_m", "miss_probability", "false_positives_per_frame",
               "occlusion_width_m"},
              sp);
  auto& p = c.params;
  p.camera = static_cast<int>(at.index);
  const Point2 foot = point(member(s, "foot", sp), childPath(sp, "foot"));
  p.foot_m = {foot.x, foot.y};
  p.height_m = numberOr(s, "height_m", sp, 3.0, 1.8, 50.0);
  p.field_of_view = parseRegion(member(s, "field_of_view", sp), childPath(sp, "field_of_view"));
  p.noise_std_m = numberOr(s, "noise_std_m", sp, 0.08, 0.0, 2.0);
  p.miss_probability = numberOr(s, "miss_probability", sp, 0.05, 0.0, 1.0);
  p.false_positives_per_frame = numberOr(s, "false_positives_per_frame", sp, 0.05, 0.0, 20.0);
  p.occlusion_width_m = numberOr(s, "occlusion_width_m", sp, 0.3, 0.0, 2.0);
  if (!insideRegion(at.floor, p.foot_m)) throw JsonError(childPath(sp, "foot"), "must be on the floor");
  c.rate_hz = clockRate(j, at, at.tracking_hz, "simulated");
  return c;
}

ReplayCameraConfig parseReplay(const json& j, const CameraAt& at) {
  ReplayCameraConfig c;
  const std::string rp = childPath(at.path, "replay");
  const json& r = member(j, "replay", at.path);
  refuseOldRate(r, rp, at);
  onlyMembers(r, {"calibration", "detections", "format", "min_score"}, rp);
  c.calibration = string(member(r, "calibration", rp), childPath(rp, "calibration"), 1024);
  c.detections = string(member(r, "detections", rp), childPath(rp, "detections"), 1024);
  if (r.contains("format")) c.format = string(r["format"], childPath(rp, "format"));
  if (c.format != "keypoint_rcnn" && c.format != "motchallenge")
    throw JsonError(childPath(rp, "format"), "must be \"keypoint_rcnn\" or \"motchallenge\"");
  c.min_score = numberOr(r, "min_score", rp, 0.5, -1e9, 1e9);
  c.rate_hz = clockRate(j, at, 7.0, "replay");
  return c;
}

FramesCameraConfig parseFrames(const json& j, const CameraAt& at) {
  FramesCameraConfig c;
  const std::string fp = childPath(at.path, "frames");
  const json& f = member(j, "frames", at.path);
  refuseOldRate(f, fp, at);
  onlyMembers(f, {"folder", "record_every"}, fp);
  c.folder = string(member(f, "folder", fp), childPath(fp, "folder"), 1024);
  if (f.contains("record_every"))
    c.record_every = static_cast<int>(integer(f["record_every"], childPath(fp, "record_every"), 1, 100000));
  if (!j.contains("calibration"))
    throw JsonError(childPath(at.path, "calibration"), "a frames camera needs its calibration (Tsai XML)");
  c.calibration = string(j["calibration"], childPath(at.path, "calibration"), 1024);
  c.rate_hz = clockRate(j, at, 7.0, "frames");
  return c;
}

// External and DDS cameras: fed from outside, with an optional calibration or field of view.
template <class Config>
Config parseFedFromOutside(const json& j, const CameraAt& at) {
  Config c;
  if (j.contains("calibration")) c.calibration = string(j["calibration"], childPath(at.path, "calibration"), 1024);
  if (j.contains("field_of_view"))
    c.field_of_view = parseRegion(j["field_of_view"], childPath(at.path, "field_of_view"));
  return c;
}

DdsCameraConfig parseDds(const json& j, const CameraAt& at) {
  const std::string id = string(member(j, "id", at.path), childPath(at.path, "id"), 64);
  if (!dds::isBeliefCameraId(id))
    throw JsonError(
        childPath(at.path, "id"),
        std::string("a DDS camera's id names its partition (intent/camera/<id>): ") + dds::kBeliefCameraIdRule);
  return parseFedFromOutside<DdsCameraConfig>(j, at);
}

// The one table of kinds: the name in the site file, the camera's members besides id and
// source, why a camera of this kind has no rate (nullptr: it has one), and its parse.
struct Kind {
  const char* name;
  const char* members[3];  // nullptr after the last
  const char* no_rate;
  CameraSourceConfig (*parse)(const json&, const CameraAt&);
};

const Kind kKinds[] = {
    {"simulated",
     {"rate_hz", "simulated"},
     nullptr,
     [](const json& j, const CameraAt& at) -> CameraSourceConfig { return parseSimulated(j, at); }},
    {"external",
     {"calibration", "field_of_view"},
     "an external camera sends at its own rate (POST /v1/detections); GET /v1/cameras reports it, measured",
     [](const json& j, const CameraAt& at) -> CameraSourceConfig {
       return parseFedFromOutside<ExternalCameraConfig>(j, at);
     }},
    {"replay",
     {"rate_hz", "replay"},
     nullptr,
     [](const json& j, const CameraAt& at) -> CameraSourceConfig { return parseReplay(j, at); }},
    {"frames",
     {"rate_hz", "frames", "calibration"},
     nullptr,
     [](const json& j, const CameraAt& at) -> CameraSourceConfig { return parseFrames(j, at); }},
    {"dds",
     {"calibration", "field_of_view"},
     "a dds camera node sends at its own rate (intent-camera: the recording's --fps times --speed); GET /v1/cameras "
     "reports it, measured",
     [](const json& j, const CameraAt& at) -> CameraSourceConfig { return parseDds(j, at); }},
};

static_assert(std::size(kKinds) == std::variant_size_v<CameraSourceConfig>,
              "one name per kind, in the variant's order");

std::string withArticle(const std::string& word) {
  return (std::string("aeiou").find(word.front()) != std::string::npos ? "an " : "a ") + word;
}

// "x", "x or y", "x, y or z".
std::string either(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i)
    out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return out;
}

bool hasMember(const Kind& kind, const std::string& key) {
  for (const char* m : kind.members)
    if (m && key == m) return true;
  return false;
}

// The camera's members besides id and source must be its kind's; one of another kind says
// whose it is (a replay camera's calibration is inside "replay", ...).
void onlyKindMembers(const json& j, const Kind& kind, const std::string& path) {
  for (const auto& [key, value] : j.items()) {
    if (key == "id" || key == "source" || hasMember(kind, key)) continue;
    const std::string at = childPath(path, key);
    if (key == "rate_hz" && kind.no_rate) throw JsonError(at, std::string(kind.no_rate) + ": no rate_hz here");
    std::vector<std::string> owners;
    for (const Kind& k : kKinds)
      if (hasMember(k, key)) owners.push_back(k.name);
    if (owners.empty()) throw JsonError(at, "is not a known member");
    std::string members = "id, source";
    for (const char* m : kind.members)
      if (m) members += std::string(", ") + m;
    throw JsonError(at, "only " + withArticle(either(owners)) + " camera has " + key + " here (" +
                            withArticle(kind.name) + " camera's members: " + members + ")");
  }
}

}  // namespace

const char* cameraKindName(const CameraSourceConfig& source) { return kKinds[source.index()].name; }

std::optional<double> cameraRateHz(const CameraConfig& camera) {
  return std::visit(
      [](const auto& c) -> std::optional<double> {
        if constexpr (requires { c.rate_hz; }) return c.rate_hz;
        return std::nullopt;
      },
      camera.source);
}

std::string cameraCalibration(const CameraConfig& camera) {
  return std::visit(
      [](const auto& c) -> std::string {
        if constexpr (requires { c.calibration; }) return c.calibration;
        return {};
      },
      camera.source);
}

std::vector<Vec2> cameraFootprint(const CameraConfig& camera) {
  if (const auto* s = camera.as<SimulatedCameraConfig>()) return regionCorners(s->params.field_of_view);
  if (camera.model) return camera.model->groundFootprint();
  const auto field = std::visit(
      [](const auto& c) -> std::optional<inference::Region> {
        if constexpr (requires { c.field_of_view; }) return c.field_of_view;
        return std::nullopt;
      },
      camera.source);
  return field ? regionCorners(*field) : std::vector<Vec2>{};
}

CameraConfig parseCamera(const json& j, const std::string& path, std::size_t index, const inference::Region& floor,
                         double tracking_hz) {
  requireObject(j, path);
  CameraConfig c;
  c.id = string(member(j, "id", path), childPath(path, "id"), 64);
  const std::string name = string(member(j, "source", path), childPath(path, "source"));
  const Kind* kind = nullptr;
  std::vector<std::string> names;
  for (const Kind& k : kKinds) {
    if (name == k.name) kind = &k;
    names.push_back('"' + std::string(k.name) + '"');
  }
  if (!kind) throw JsonError(childPath(path, "source"), "must be " + either(names));
  onlyKindMembers(j, *kind, path);
  c.source = kind->parse(j, CameraAt{path, index, floor, tracking_hz});
  return c;
}

}  // namespace intent::server
