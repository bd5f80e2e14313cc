#include "intent/data/wildtrack.h"

#include "intent/data/detections.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>

#include "intent/data/data_file_error.h"
#include "intent/data/json_file.h"
#include "intent/data/opencv_xml.h"

namespace intent::data {

namespace {

// "00000995.json" -> 995, or nothing when the name is not all digits.
std::optional<std::int64_t> videoFrame(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  if (stem.empty() || stem.size() > 12 ||
      !std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return std::stoll(stem);
}

std::int64_t integer(const nlohmann::json& object, const char* key, const std::string& path, const std::string& where) {
  if (!object.contains(key)) throw DataFileError(path, 0, where + "/" + key + ": missing");
  const nlohmann::json& v = object[key];
  if (!v.is_number_integer()) throw DataFileError(path, 0, where + "/" + key + ": expected an integer");
  return v.get<std::int64_t>();
}

}  // namespace

Vec2 wildtrackPosition(std::int64_t position_id) {
  constexpr std::int64_t kColumns = 480;
  constexpr double kCell_m = 0.025;
  return {-3.0 + kCell_m * static_cast<double>(position_id % kColumns),
          -9.0 + kCell_m * static_cast<double>(position_id / kColumns)};
}

vision::PinholeCalibration readWildtrackCalibration(const std::string& extrinsic_path,
                                                    const std::string& intrinsic_path, const WildtrackParams& params) {
  vision::PinholeCalibration c;
  c.width = params.image_width;
  c.height = params.image_height;
  c.world_unit_m = 0.01;  // WILDTRACK's extrinsics are in centimetres
  {
    const OpenCvXmlFile intrinsic(intrinsic_path);
    const auto k = intrinsic.numbers("camera_matrix", 9);
    const auto dist = intrinsic.numbers("distortion_coefficients", 5);
    std::copy(k.begin(), k.end(), c.k);
    std::copy(dist.begin(), dist.end(), c.dist);
  }
  const OpenCvXmlFile extrinsic(extrinsic_path);
  const auto rvec = extrinsic.numbers("rvec", 3);
  const auto tvec = extrinsic.numbers("tvec", 3);
  cv::Mat r;
  cv::Rodrigues(cv::Mat(rvec, true), r);  // 3x3 CV_64F
  for (int i = 0; i < 9; ++i) c.r[i] = r.at<double>(i / 3, i % 3);
  std::copy(tvec.begin(), tvec.end(), c.t);
  return c;
}

std::vector<std::unique_ptr<vision::PinholeCamera>> readWildtrackCameras(const std::string& dir,
                                                                         const WildtrackParams& params) {
  const std::filesystem::path root(dir);
  std::vector<std::unique_ptr<vision::PinholeCamera>> cameras;
  for (const char* view : kWildtrackViews) {
    const std::string extrinsic = (root / "calibrations/extrinsic" / ("extr_" + std::string(view) + ".xml")).string();
    const std::string intrinsic =
        (root / "calibrations/intrinsic_zero" / ("intr_" + std::string(view) + ".xml")).string();
    const auto c = readWildtrackCalibration(extrinsic, intrinsic, params);
    try {
      cameras.push_back(std::make_unique<vision::PinholeCamera>(view, c));
    } catch (const std::invalid_argument& e) {
      throw DataFileError(intrinsic, 0, e.what());
    }
  }
  return cameras;
}

WildtrackStep readWildtrackAnnotation(const std::string& path, const WildtrackParams& params) {
  using nlohmann::json;
  const auto frame = videoFrame(path);
  if (!frame || *frame % params.frames_per_step != 0)
    throw DataFileError(path, 0,
                        "the file name should be a video frame number divisible by " +
                            std::to_string(params.frames_per_step) + " (as 00000995.json)");
  WildtrackStep step;
  step.index = *frame / params.frames_per_step;
  step.stamp_s = static_cast<double>(step.index) * params.seconds_per_step;
  const json doc = readJsonFile(path);
  if (!doc.is_array()) throw DataFileError(path, 0, "/: expected a list of people");
  std::set<std::int64_t> ids;
  for (std::size_t p = 0; p < doc.size(); ++p) {
    const json& person = doc[p];
    std::string where = "/";  // built by appending: g++ 12 misreports -Wrestrict on literal-started concatenations
    where += std::to_string(p);
    if (!person.is_object()) throw DataFileError(path, 0, where + ": expected an object");
    WildtrackPerson out;
    out.id = integer(person, "personID", path, where);
    if (!ids.insert(out.id).second)
      throw DataFileError(path, 0, where + "/personID: " + std::to_string(out.id) + " twice");
    const std::int64_t position = integer(person, "positionID", path, where);
    if (position < 0) throw DataFileError(path, 0, where + "/positionID: negative");
    out.ground_m = wildtrackPosition(position);
    if (!person.contains("views") || !person["views"].is_array())
      throw DataFileError(path, 0, where + "/views: expected a list");
    const json& views = person["views"];
    for (std::size_t v = 0; v < views.size(); ++v) {
      const std::string at = where + "/views/" + std::to_string(v);
      if (!views[v].is_object()) throw DataFileError(path, 0, at + ": expected an object");
      const std::int64_t view = integer(views[v], "viewNum", path, at);
      if (view < 0 || view >= static_cast<std::int64_t>(kWildtrackViews.size()))
        throw DataFileError(path, 0, at + "/viewNum: " + std::to_string(view) + " is not 0..6");
      const std::int64_t x0 = integer(views[v], "xmin", path, at), y0 = integer(views[v], "ymin", path, at);
      const std::int64_t x1 = integer(views[v], "xmax", path, at), y1 = integer(views[v], "ymax", path, at);
      // All four -1: not visible. A single -1 is a real coordinate (a box cut by the border).
      if (x0 == -1 && y0 == -1 && x1 == -1 && y1 == -1) continue;
      if (x1 <= x0 || y1 <= y0) throw DataFileError(path, 0, at + ": empty box");
      out.boxes.push_back({static_cast<int>(view),
                           {static_cast<double>(x0), static_cast<double>(y0), static_cast<double>(x1 - x0),
                            static_cast<double>(y1 - y0)}});
    }
    step.people.push_back(std::move(out));
  }
  return step;
}

std::vector<WildtrackStep> readWildtrackAnnotations(const std::string& dir, const WildtrackParams& params) {
  const std::filesystem::path folder = std::filesystem::path(dir) / "annotations_positions";
  if (!std::filesystem::is_directory(folder)) throw DataFileError(folder.string(), 0, "no such folder");
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());  // zero-padded names: lexical is numeric order
  if (files.empty()) throw DataFileError(folder.string(), 0, "no annotation files (*.json)");
  std::vector<WildtrackStep> steps;
  for (const auto& f : files) steps.push_back(readWildtrackAnnotation(f.string(), params));
  return steps;
}

std::vector<std::vector<tracking::DetectionFrame>> wildtrackDetections(
    const std::vector<WildtrackStep>& steps, const std::vector<std::unique_ptr<vision::PinholeCamera>>& cameras,
    const WildtrackParams& params) {
  std::vector<std::vector<tracking::DetectionFrame>> views(cameras.size());
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    views[c].resize(steps.size());
    for (std::size_t s = 0; s < steps.size(); ++s) {
      views[c][s].frame = steps[s].index;
      views[c][s].stamp_s = steps[s].stamp_s;
    }
  }
  for (std::size_t s = 0; s < steps.size(); ++s)
    for (const WildtrackPerson& person : steps[s].people)
      for (const WildtrackBox& b : person.boxes) {
        if (b.view >= static_cast<int>(cameras.size())) continue;
        auto d = groundDetection(*cameras[static_cast<std::size_t>(b.view)], b.box, params.foot, params.person_size);
        if (!d) continue;
        d->camera = b.view;
        d->score = 1.0;  // an annotation, not a detector's guess
        d->file_ground_m = person.ground_m;
        views[static_cast<std::size_t>(b.view)][s].detections.push_back(std::move(*d));
      }
  return views;
}

}  // namespace intent::data
