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

}  // namespace

int main(int argc, char** argv) {
  std::string pets, view, id, detections, calibration, format = "keypoint_rcnn", enclave;
  double speed = 1.0, fps = 7.0, min_score = 0.5;
  std::optional<double> duration_s;
  std::uint64_t seed = 1;
  CLI::App app{
      "intent-camera: one camera's local tracking in its own process; publishes its beliefs on DDS\n"
      "topic intent/beliefs, partition intent/camera/<id>. CYCLONEDDS_URI configures DDS.",
      "intent-camera"};
  const auto path = intent::cli::nonEmpty();
  auto* pets_opt =
      app.add_option("--pets", pets, "a PETS09-S2L1 folder: replay one view's keypoint-RCNN detections")->check(path);
  app.add_option("--view", view, "the PETS view")->check(CLI::IsMember({"1", "3", "8"}))->needs(pets_opt);
  auto* detections_opt =
      app.add_option("--detections", detections, "any recorded detection file (with --calibration, --id)")
          ->check(path)
          ->excludes(pets_opt);
  app.add_option("--calibration", calibration, "its Tsai calibration")->check(path)->needs(detections_opt);
  app.add_option("--format", format, "the detection file's format")
      ->capture_default_str()
      ->check(CLI::IsMember({"keypoint_rcnn", "motchallenge"}))
      ->needs(detections_opt);
  app.add_option("--fps", fps, "the detection file's frame rate")
      ->capture_default_str()
      ->check(intent::cli::positive())
      ->needs(detections_opt);
  app.add_option("--min-score", min_score, "detections below this score are dropped")
      ->capture_default_str()
      ->check(intent::cli::finite())
      ->needs(detections_opt);
  app.add_option("--id", id, "the camera id in the site (PETS: view-00N)")
      ->check(CLI::Validator(
          [](std::string& v) { return !v.empty() && v.size() <= 64 ? std::string() : "must be 1..64 characters"; },
          "ID"));
  app.add_option("--speed", speed, "times real time")->capture_default_str()->check(intent::cli::positive());
  app.add_option("--seed", seed, "the site's seed: the filter is seeded from it and the id, as intentd seeds it")
      ->capture_default_str()
      ->check(intent::cli::digits());
  app.add_option("--duration", duration_s, "stop after S seconds (default: loop the recording for ever)")
      ->check(intent::cli::positive());
  app.add_option("--dds-enclave", enclave, "DDS Security: join with this SROS2 enclave (scripts/site-pki.sh)")
      ->check(path);
  if (const auto exit_code = intent::cli::parse(app, argc, argv)) return *exit_code;
  if (!pets.empty()) {
    if (view.empty()) return intent::cli::refuse("intent-camera", "--pets needs --view");
    const std::string v3 = "00" + view;
    if (id.empty()) id = "view-" + v3;
    const std::filesystem::path dir(pets);
    calibration = (dir / ("calibration_tsai/View_" + v3 + ".xml")).string();
    detections =
        (dir / ("detections_mot3d_keypointrcnn/keypointsrcnn_resnet50_fpn_View_" + v3 + "_finetuned_2.json")).string();
  } else if (detections.empty() || calibration.empty() || id.empty()) {
    return intent::cli::refuse("intent-camera",
                               "give --pets DIR --view N, or --detections FILE --calibration FILE --id ID");
  }
  if (!dds::isBeliefCameraId(id))
    return intent::cli::refuse("intent-camera",
                               std::string("--id names the camera's DDS partition: ") + dds::kBeliefCameraIdRule);

  const double kFps = fps;
  std::vector<tracking::DetectionFrame> frames;
  try {
    const auto camera = data::readTsaiCamera(calibration);
    data::DetectionSourceParams params;
    params.min_score = min_score;
    params.seconds_per_frame = 1.0 / fps;
    frames = format == "motchallenge" ? data::readMotDetections(detections, *camera, params)
                                      : data::readKeypointDetections(detections, *camera, params);
  } catch (const std::exception& e) {
    std::cerr << "intent-camera: " << e.what() << "\n";
    return 1;
  }
  if (frames.empty()) {
    std::cerr << "intent-camera: no frames in " << detections << "\n";
    return 1;
  }

  clients::StopSignals stop;  // before DDS starts its threads
  dds::Entity participant;
  dds::Writer<intent_dds_Belief> writer;
  try {
    participant = dds::createParticipant(enclave);
    // In its own camera's partition: with DDS Security, the only one its identity may write in.
    writer = dds::Writer<intent_dds_Belief>(participant, &intent_dds_Belief_desc, "intent/beliefs",
                                            dds::QosKind::kBeliefs, 0, dds::beliefPartition(id));
  } catch (const dds::DdsError& e) {
    std::cerr << "intent-camera: " << e.what() << "\n";
    return 1;
  }

  tracking::LocalTrackerParams local;
  local.seed = tracking::cameraSeed(seed, id);
  tracking::LocalTracker tracker(local);
  std::vector<intent_dds_BeliefComponent> storage;
  const auto start = Clock::now();
  std::uint64_t seq = 0, published = 0;
  double next_report = 1.0;
  for (std::size_t k = 0;; ++k) {
    // Frame k of the looped recording, k / fps seconds of recording time after the start.
    const double stamp = static_cast<double>(k) / kFps;
    const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stamp / speed));
    while (Clock::now() < due) {
      if (stop.requested()) return 0;
      std::this_thread::sleep_until(std::min(due, Clock::now() + std::chrono::milliseconds(50)));
    }
    if (stop.requested()) break;
    const double t = std::chrono::duration<double>(Clock::now() - start).count();
    if (duration_s && t >= *duration_s) break;

    const auto& frame = frames[k % frames.size()];
    tracker.update(stamp, frame.detections);
    tracking::Belief belief;
    belief.stamp_s = stamp;
    belief.components.assign(tracker.belief().begin(), tracker.belief().end());
    const auto wire = dds::toWire(belief, id, ++seq, dds::realtimeNs(), storage);
    if (writer.write(wire)) ++published;
    if (t >= next_report) {
      next_report += 1.0;
      std::printf(
          "{\"t\":%.3f,\"camera\":\"%s\",\"frames\":%zu,\"published\":%llu,\"components\":%zu,\"matched\":%u}\n", t,
          id.c_str(), k + 1, static_cast<unsigned long long>(published), belief.components.size(), writer.matched());
      std::fflush(stdout);
    }
  }
  return 0;
}
