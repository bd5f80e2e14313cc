// intent-camera: one camera's local estimation (PTracking's LocalTracker) in its own process,
// publishing its belief on DDS topic "intent/beliefs", in its camera's partition
// "intent/camera/<id>" (dds/belief_partition.h), every frame (an empty belief is the camera's
// heartbeat). intentd fuses it like an in-process camera when its site has a camera with the
// same id and "source": "dds".
//
//   --pets DIR --view 1|3|8   replay a PETS09-S2L1 view's keypoint-RCNN detections (DIR is the
//                             sequence's folder: calibration_tsai/, detections_mot3d_keypointrcnn/)
//   --detections FILE --calibration FILE [--format keypoint_rcnn|motchallenge] [--fps F]
//                             any recorded detection file through a Tsai calibration (--id needed)
//   --speed X                 X times real time (the recording's fps at 1; PETS: 7)
//   --id ID                   the camera id in the site (default view-00N)
//   --seed N                  the site's seed (default 1, as a site's): the filter is seeded from it
//                             and the id (tracking::cameraSeed), as intentd and intent-eval seed it
//   --duration S              stop after S seconds (default: loop the recording for ever)
//
// Prints one JSON line per second: {"t","camera","frames","published","components","matched"}.
// Exit: 0 after SIGINT/SIGTERM or --duration, 1 on a bad file or when DDS cannot start, 2 on
// bad arguments.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "belief.h"
#include "dds_common/stop_signals.h"
#include "intent/cli/cli.h"
#include "intent/data/calibration.h"
#include "intent/data/data_file_error.h"
#include "intent/data/detections.h"
#include "intent/dds/belief_codec.h"
#include "intent/dds/belief_partition.h"
#include "intent/dds/dds_entity.h"
#include "intent/dds/wall_clock.h"
#include "tracking/local_tracker.h"
#include "tracking/multi_camera_tracker.h"

namespace {

using namespace intent;
using Clock = std::chrono::steady_clock;

// The command line, as parsed; --pets fills in the detection file, calibration and id.
struct CameraOptions {
  std::string pets, view, id, detections, calibration, format = "keypoint_rcnn", enclave;
  double speed = 1.0;      // times real time
  double fps = 7.0;        // the detection file's frame rate (PETS: 7)
  double min_score = 0.5;  // detections below it are dropped
  std::optional<double> duration_s;
  std::uint64_t seed = 1;
};

void addOptions(CLI::App& app, CameraOptions& o) {
  const auto path = intent::cli::nonEmpty();
  auto* pets_opt =
      app.add_option("--pets", o.pets, "a PETS09-S2L1 folder: replay one view's keypoint-RCNN detections")->check(path);
  app.add_option("--view", o.view, "the PETS view")->check(CLI::IsMember({"1", "3", "8"}))->needs(pets_opt);
  auto* detections_opt =
      app.add_option("--detections", o.detections, "any recorded detection file (with --calibration, --id)")
          ->check(path)
          ->excludes(pets_opt);
  app.add_option("--calibration", o.calibration, "its Tsai calibration")->check(path)->needs(detections_opt);
  app.add_option("--format", o.format, "the detection file's format")
      ->capture_default_str()
      ->check(CLI::IsMember({"keypoint_rcnn", "motchallenge"}))
      ->needs(detections_opt);
  app.add_option("--fps", o.fps, "the detection file's frame rate")
      ->capture_default_str()
      ->check(intent::cli::positive())
      ->needs(detections_opt);
  app.add_option("--min-score", o.min_score, "detections below this score are dropped")
      ->capture_default_str()
      ->check(intent::cli::finite())
      ->needs(detections_opt);
  app.add_option("--id", o.id, "the camera id in the site (PETS: view-00N)")
      ->check(CLI::Validator(
          [](std::string& v) { return !v.empty() && v.size() <= 64 ? std::string() : "must be 1..64 characters"; },
          "ID"));
  app.add_option("--speed", o.speed, "times real time")->capture_default_str()->check(intent::cli::positive());
  app.add_option("--seed", o.seed, "the site's seed: the filter is seeded from it and the id, as intentd seeds it")
      ->capture_default_str()
      ->check(intent::cli::digits());
  app.add_option("--duration", o.duration_s, "stop after S seconds (default: loop the recording for ever)")
      ->check(intent::cli::positive());
  app.add_option("--dds-enclave", o.enclave, "DDS Security: join with this SROS2 enclave (scripts/site-pki.sh)")
      ->check(path);
}

// The rules CLI11 cannot state; --pets VIEW names the view's files and id. An exit code when refused.
std::optional<int> resolveSource(CameraOptions& o) {
  if (!o.pets.empty()) {
    if (o.view.empty()) return intent::cli::refuse("intent-camera", "--pets needs --view");
    const std::string v3 = "00" + o.view;
    if (o.id.empty()) o.id = "view-" + v3;
    const std::filesystem::path dir(o.pets);
    o.calibration = (dir / ("calibration_tsai/View_" + v3 + ".xml")).string();
    o.detections =
        (dir / ("detections_mot3d_keypointrcnn/keypointsrcnn_resnet50_fpn_View_" + v3 + "_finetuned_2.json")).string();
  } else if (o.detections.empty() || o.calibration.empty() || o.id.empty()) {
    return intent::cli::refuse("intent-camera",
                               "give --pets DIR --view N, or --detections FILE --calibration FILE --id ID");
  }
  if (!dds::isBeliefCameraId(o.id))
    return intent::cli::refuse("intent-camera",
                               std::string("--id names the camera's DDS partition: ") + dds::kBeliefCameraIdRule);
  return std::nullopt;
}

// The recording's frames through the camera's calibration; throws naming file and line.
std::vector<tracking::DetectionFrame> readFrames(const CameraOptions& o) {
  const auto camera = data::readTsaiCamera(o.calibration);
  data::DetectionSourceParams params;
  params.min_score = o.min_score;
  params.seconds_per_frame = 1.0 / o.fps;
  return o.format == "motchallenge" ? data::readMotDetections(o.detections, *camera, params)
                                    : data::readKeypointDetections(o.detections, *camera, params);
}

// Frame k of the looped recording through the filter, published at k / fps seconds of recording
// time after the start, until a signal or --duration; a JSON line every second.
void publishLoop(const CameraOptions& o, const std::vector<tracking::DetectionFrame>& frames,
                 dds::Writer<intent_dds_Belief>& writer, clients::StopSignals& stop) {
  const double kFps = o.fps;
  tracking::LocalTrackerParams local;
  local.seed = tracking::cameraSeed(o.seed, o.id);
  tracking::LocalTracker tracker(local);
  std::vector<intent_dds_BeliefComponent> storage;
  const auto start = Clock::now();
  std::uint64_t seq = 0, published = 0;
  double next_report = 1.0;
  for (std::size_t k = 0;; ++k) {
    const double stamp = static_cast<double>(k) / kFps;
    const auto due =
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stamp / o.speed));
    while (Clock::now() < due) {
      if (stop.requested()) return;
      std::this_thread::sleep_until(std::min(due, Clock::now() + std::chrono::milliseconds(50)));
    }
    if (stop.requested()) break;
    const double t = std::chrono::duration<double>(Clock::now() - start).count();
    if (o.duration_s && t >= *o.duration_s) break;

    const auto& frame = frames[k % frames.size()];
    tracker.update(stamp, frame.detections);
    tracking::Belief belief;
    belief.stamp_s = stamp;
    belief.components.assign(tracker.belief().begin(), tracker.belief().end());
    const auto wire = dds::toWire(belief, o.id, ++seq, dds::realtimeNs(), storage);
    if (writer.write(wire)) ++published;
    if (t >= next_report) {
      next_report += 1.0;
      std::printf(
          "{\"t\":%.3f,\"camera\":\"%s\",\"frames\":%zu,\"published\":%llu,\"components\":%zu,\"matched\":%u}\n", t,
          o.id.c_str(), k + 1, static_cast<unsigned long long>(published), belief.components.size(), writer.matched());
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CameraOptions o;
  CLI::App app{
      "intent-camera: one camera's local tracking in its own process; publishes its beliefs on DDS\n"
      "topic intent/beliefs, partition intent/camera/<id>. CYCLONEDDS_URI configures DDS.",
      "intent-camera"};
  addOptions(app, o);
  if (const auto exit_code = intent::cli::parse(app, argc, argv)) return *exit_code;
  if (const auto refused = resolveSource(o)) return *refused;

  std::vector<tracking::DetectionFrame> frames;
  try {
    frames = readFrames(o);
  } catch (const std::exception& e) {
    std::cerr << "intent-camera: " << e.what() << "\n";
    return 1;
  }
  if (frames.empty()) {
    std::cerr << "intent-camera: no frames in " << o.detections << "\n";
    return 1;
  }

  clients::StopSignals stop;  // before DDS starts its threads
  dds::Entity participant;
  dds::Writer<intent_dds_Belief> writer;
  try {
    participant = dds::createParticipant(o.enclave);
    // In its own camera's partition: with DDS Security, the only one its identity may write in.
    writer = dds::Writer<intent_dds_Belief>(participant, &intent_dds_Belief_desc, "intent/beliefs",
                                            dds::QosKind::kBeliefs, 0, dds::beliefPartition(o.id));
  } catch (const dds::DdsError& e) {
    std::cerr << "intent-camera: " << e.what() << "\n";
    return 1;
  }
  publishLoop(o, frames, writer, stop);
  return 0;
}
