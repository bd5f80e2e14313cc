#include "recording_eval.h"

#include "clear_mot_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "intent/data/data_file_error.h"
#include "intent/data/mot_files.h"
#include "intent/mcap/intent_topics.h"
#include "intent/mcap/mcap_reader.h"

namespace intent::eval_cli {

namespace {

using nlohmann::json;

using recording::kSnapshotTopic;

struct Area {
  double min_x = 1e18, max_x = -1e18, min_y = 1e18, max_y = -1e18;
  bool contains(double x, double y) const { return x >= min_x && x <= max_x && y >= min_y && y <= max_y; }
};

// One snapshot's tracks as ground-plane objects; json exceptions (a missing field, a wrong type)
// are turned into a DataFileError by the caller, which knows the message's position.
std::vector<metrics::FrameObject> snapshotTracks(const json& snapshot, const Area& area) {
  std::vector<metrics::FrameObject> out;
  for (const json& t : snapshot.at("tracks")) {
    const json& p = t.at("position");
    const double x = p.at(0).get<double>(), y = p.at(1).get<double>();
    if (!std::isfinite(x) || !std::isfinite(y)) throw std::invalid_argument("a track position is not finite");
    if (!area.contains(x, y)) continue;
    out.push_back({static_cast<std::int64_t>(t.at("id").get<std::uint64_t>()), {x, y}});
  }
  return out;
}

// The stamp of the newest data a snapshot reflects, on the cameras' clock (the recording's time
// axis): the latest of its cameras' last stamps. A replay camera's is the frame's own stamp, a
// camera node's the frame it replayed; site time says when intentd got it, which for a camera
// node is no frame of the sequence at all (it started when it started). Without any camera
// stamp, the snapshot's site time.
double dataStamp(const json& snapshot, bool& from_cameras) {
  std::optional<double> latest;
  if (snapshot.contains("cameras"))
    for (const json& c : snapshot.at("cameras")) {
      const json& stamp = c.at("last_stamp");
      if (!stamp.is_null()) latest = std::max(latest.value_or(stamp.get<double>()), stamp.get<double>());
    }
  from_cameras = latest.has_value();
  return latest.value_or(snapshot.at("stamp").get<double>());
}

// The ground truth's extent plus a margin: where hypotheses are counted.
Area truthArea(const std::vector<data::MotRow>& truth, double margin_m) {
  Area area;
  for (const auto& r : truth) {
    area.min_x = std::min(area.min_x, r.x), area.max_x = std::max(area.max_x, r.x);
    area.min_y = std::min(area.min_y, r.y), area.max_y = std::max(area.max_y, r.y);
  }
  area.min_x -= margin_m, area.max_x += margin_m;
  area.min_y -= margin_m, area.max_y += margin_m;
  return area;
}

// The recording's snapshot channel (JSON), read into `contents`; a DataFileError naming the file
// when it is not an intentd recording.
const recording::Channel& snapshotChannel(const std::string& mcap_path, recording::McapContents& contents) {
  try {
    contents = recording::readMcap(mcap_path);
  } catch (const std::exception& e) {  // McapFormatError, McapIoError: neither names the file
    throw data::DataFileError(mcap_path, 0, std::string("not a readable MCAP file: ") + e.what());
  }
  const recording::Channel* channel = contents.channel(kSnapshotTopic);
  if (!channel)
    throw data::DataFileError(mcap_path, 0,
                              std::string("no ") + kSnapshotTopic + " channel (not an intentd recording?)");
  if (channel->message_encoding != "json")
    throw data::DataFileError(
        mcap_path, 0, std::string(kSnapshotTopic) + " is encoded as '" + channel->message_encoding + "', not json");
  return *channel;
}

}  // namespace

RecordingEvalRun runRecordingEval(const std::string& mcap_path, const std::string& gt_path,
                                  const RecordingEvalParams& params) {
  const auto truth = data::readMot3d(gt_path);
  if (truth.empty()) throw data::DataFileError(gt_path, 0, "no ground truth rows");
  const Area area = truthArea(truth, params.area_margin_m);
  // Every truth frame, checked (duplicate ids, ...) by the same code as --gt/--hyp; hypotheses
  // are attached below to the frames the recording covers.
  std::vector<metrics::Frame> truth_frames = data::alignFrames(truth, gt_path, {}, mcap_path);

  recording::McapContents contents;
  const recording::Channel& channel = snapshotChannel(mcap_path, contents);

  RecordingEvalRun run;
  run.truth_first = truth_frames.front().number;
  run.truth_last = truth_frames.back().number;
  std::map<std::int64_t, std::vector<metrics::FrameObject>>
      hypotheses;  // by frame: ordered, so frames stay in time order
  for (std::size_t m = 0; m < contents.messages.size(); ++m) {
    const auto& msg = contents.messages[m];
    if (msg.channel_id != channel.id) continue;
    ++run.snapshots;
    // Errors name the snapshot by its position on the channel (there are no lines in MCAP).
    const auto bad = [&](const std::string& why) {
      return data::DataFileError(mcap_path, 0,
                                 "snapshot " + std::to_string(run.snapshots) + " on " + kSnapshotTopic + ": " + why);
    };
    std::int64_t frame = 0;
    std::vector<metrics::FrameObject> tracks;
    try {
      const json snapshot = json::parse(msg.data.begin(), msg.data.end());
      bool from_cameras = false;
      const double stamp_s = dataStamp(snapshot, from_cameras);
      if (!std::isfinite(stamp_s) || stamp_s < 0.0) throw std::invalid_argument("stamp is not a time >= 0");
      (from_cameras ? run.by_camera_stamps : run.by_site_time) += 1;
      frame = static_cast<std::int64_t>(std::llround(stamp_s * params.frames_per_second)) + 1;
      tracks = snapshotTracks(snapshot, area);
    } catch (const std::exception& e) {  // json::exception or invalid_argument
      throw bad(e.what());
    }
    if (frame < run.truth_first || frame > run.truth_last)
      throw bad("frame " + std::to_string(frame) + " is not in the ground truth (" + std::to_string(run.truth_first) +
                ".." + std::to_string(run.truth_last) + ", " + gt_path + ")");
    // Several snapshots reflect one frame (each camera's belief ticks once): the last one has
    // them all.
    if (!hypotheses.insert_or_assign(frame, std::move(tracks)).second) ++run.duplicate_frames;
  }
  if (hypotheses.empty()) throw data::DataFileError(mcap_path, 0, std::string("no snapshots on ") + kSnapshotTopic);

  // alignFrames gives every frame first..last, so frame n sits at index n - first.
  std::vector<metrics::Frame> scored;
  for (auto& [frame, tracks] : hypotheses) {
    metrics::Frame f = truth_frames[static_cast<std::size_t>(frame - run.truth_first)];
    f.hypotheses = std::move(tracks);
    scored.push_back(std::move(f));
  }
  run.first_frame = hypotheses.begin()->first;
  run.last_frame = hypotheses.rbegin()->first;
  metrics::ClearMotParams mot;
  mot.threshold_m = params.threshold_m;
  run.result = metrics::evaluateClearMot(scored, mot);
  char text[160];
  std::snprintf(text, sizeof text, "x %.2f..%.2f m, y %.2f..%.2f m (ground truth's extent plus %.0f m)", area.min_x,
                area.max_x, area.min_y, area.max_y, params.area_margin_m);
  run.area = text;
  return run;
}

int reportRecordingEval(const std::string& mcap_path, const std::string& gt_path, const RecordingEvalParams& params,
                        bool as_json) {
  RecordingEvalRun run;
  try {
    run = runRecordingEval(mcap_path, gt_path, params);
  } catch (const data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  }
  const auto& r = run.result;
  if (as_json) {
    json out = clearMotJson(r, params.threshold_m);
    out["recording"] = mcap_path;
    out["snapshots"] = run.snapshots;
    out["duplicate_frames"] = run.duplicate_frames;
    out["framed_by_camera_stamps"] = run.by_camera_stamps;
    out["framed_by_site_time"] = run.by_site_time;
    out["first_frame"] = run.first_frame;
    out["last_frame"] = run.last_frame;
    out["truth_frames"] = json::array({run.truth_first, run.truth_last});
    out["frames_per_second"] = params.frames_per_second;
    out["area"] = run.area;
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::printf(
      "%s: %zu snapshots, frames %lld..%lld of the ground truth's %lld..%lld (only frames with a snapshot "
      "are scored; %.3g frames per second)\n",
      mcap_path.c_str(), run.snapshots, static_cast<long long>(run.first_frame), static_cast<long long>(run.last_frame),
      static_cast<long long>(run.truth_first), static_cast<long long>(run.truth_last), params.frames_per_second);
  std::printf("counted area %s\n", run.area.c_str());
  std::printf("%zu frames, %zu ground-truth objects, %zu trajectories, gate %.2f m\n", r.frames, r.ground_truth,
              r.truth_trajectories, params.threshold_m);
  printClearMot(r);
  if (run.duplicate_frames > 0)
    std::printf("  %zu snapshots fell on a frame a later snapshot also reflects, and were left out\n",
                run.duplicate_frames);
  std::printf("  frames from the cameras' stamps in %zu snapshots, from site time in %zu\n", run.by_camera_stamps,
              run.by_site_time);
  return 0;
}

}  // namespace intent::eval_cli
