#include "intent/data/detections.h"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "intent/data/data_file_error.h"
#include "intent/data/json_file.h"
#include "intent/data/mot_files.h"

namespace intent::data {

namespace {

std::vector<tracking::DetectionFrame> emptyFrames(std::int64_t count, double seconds_per_frame) {
  std::vector<tracking::DetectionFrame> frames(static_cast<std::size_t>(count));
  for (std::int64_t f = 0; f < count; ++f) {
    frames[static_cast<std::size_t>(f)].frame = f + 1;
    frames[static_cast<std::size_t>(f)].stamp_s = static_cast<double>(f) * seconds_per_frame;
  }
  return frames;
}

// Adds the box's detection when it is a person on the ground (groundDetection).
void addIfOnGround(tracking::DetectionFrame& frame, const vision::Camera& camera, const DetectionSourceParams& params,
                   const tracking::BoxPx& box, double score, std::optional<Vec2> file_ground) {
  auto d = groundDetection(camera, box, params.foot, params.person_size);
  if (!d) return;
  d->camera = params.camera;
  d->score = score;
  d->file_ground_m = file_ground;
  frame.detections.push_back(std::move(*d));
}

}  // namespace

std::optional<tracking::Detection> groundDetection(const vision::Camera& camera, const tracking::BoxPx& box,
                                                   const vision::FootUncertaintyParams& foot,
                                                   const std::optional<vision::PersonSizeGate>& person_size) {
  if (person_size && !vision::personSized(camera, box, *person_size)) return std::nullopt;
  const Vec2 foot_px{box.left + 0.5 * box.width, box.top + box.height};
  const auto ground = camera.imageToGround(foot_px);
  const auto covariance = vision::footCovariance(camera, foot_px, box.height, foot);
  if (!ground || !covariance) return std::nullopt;
  tracking::Detection d;
  d.ground_m = *ground;
  d.box = box;
  d.ground_covariance_m2 = *covariance;
  return d;
}

std::vector<tracking::DetectionFrame> readMotDetections(const std::string& path, const vision::Camera& camera,
                                                        const DetectionSourceParams& params) {
  const std::vector<MotRow> rows = readMot3d(path);
  std::int64_t last = params.frames;
  for (const MotRow& r : rows) last = std::max(last, params.frames > 0 ? params.frames : r.frame);
  auto frames = emptyFrames(last, params.seconds_per_frame);
  for (const MotRow& r : rows) {
    if (r.frame > last) throw DataFileError(path, r.line, "frame " + std::to_string(r.frame) + " beyond the sequence");
    if (r.confidence <= params.min_score) continue;
    addIfOnGround(frames[static_cast<std::size_t>(r.frame - 1)], camera, params,
                  {r.box_left, r.box_top, r.box_width, r.box_height}, r.confidence, Vec2{r.x, r.y});
  }
  return frames;
}

std::vector<tracking::DetectionFrame> readKeypointDetections(const std::string& path, const vision::Camera& camera,
                                                             const DetectionSourceParams& params) {
  using nlohmann::json;
  const json doc = readJsonFile(path);
  for (const char* key : {"bboxes", "scores"})
    if (!doc.contains(key) || !doc[key].is_array())
      throw DataFileError(path, 0, std::string("/") + key + ": expected an array per frame");
  const json& boxes = doc["bboxes"];
  const json& scores = doc["scores"];
  if (boxes.size() != scores.size()) throw DataFileError(path, 0, "/bboxes and /scores differ in length");
  const auto count = params.frames > 0 ? params.frames : static_cast<std::int64_t>(boxes.size());
  if (static_cast<std::int64_t>(boxes.size()) > count)
    throw DataFileError(
        path, 0,
        "/bboxes: " + std::to_string(boxes.size()) + " frames, more than the sequence's " + std::to_string(count));
  auto frames = emptyFrames(count, params.seconds_per_frame);
  for (std::size_t f = 0; f < boxes.size(); ++f) {
    if (boxes[f].size() != scores[f].size())
      throw DataFileError(path, 0,
                          "/bboxes/" + std::to_string(f) + " and /scores/" + std::to_string(f) + " differ in length");
    for (std::size_t d = 0; d < boxes[f].size(); ++d) {
      const json& b = boxes[f][d];
      const std::string where = "/bboxes/" + std::to_string(f) + "/" + std::to_string(d);
      if (!b.is_array() || b.size() != 4) throw DataFileError(path, 0, where + ": expected [x1, y1, x2, y2]");
      for (const json& v : b)
        if (!v.is_number()) throw DataFileError(path, 0, where + ": expected numbers");
      if (!scores[f][d].is_number())
        throw DataFileError(path, 0, "/scores/" + std::to_string(f) + "/" + std::to_string(d) + ": expected a number");
      const double score = scores[f][d].get<double>();
      if (score <= params.min_score) continue;
      const double x1 = b[0].get<double>(), y1 = b[1].get<double>(), x2 = b[2].get<double>(), y2 = b[3].get<double>();
      // PETS frame f (from 0) is MOT frame f + 1.
      addIfOnGround(frames[f], camera, params, {x1, y1, x2 - x1, y2 - y1}, score, std::nullopt);
    }
  }
  return frames;
}

}  // namespace intent::data
