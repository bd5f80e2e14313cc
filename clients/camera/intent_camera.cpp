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
#include "common/finite_number.h"
#include "dds_common/stop_signals.h"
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

constexpr const char* kUsage =
    "usage: intent-camera --pets DIR --view 1|3|8 [--speed X] [--id ID] [--seed N] [--duration S]\n"
    "       intent-camera --detections FILE --calibration FILE --id ID [--format keypoint_rcnn|motchallenge]\n"
    "                     [--fps F] [--min-score S] [--speed X] [--seed N] [--duration S]\n"
    "  --dds-enclave DIR  DDS Security: join with this SROS2 enclave (scripts/site-pki.sh)\n"
    "  publishes the view's beliefs on DDS topic intent/beliefs, partition intent/camera/<id>;\n"
    "  CYCLONEDDS_URI configures DDS\n";

int usage(const std::string& problem) {
  std::cerr << "intent-camera: " << problem << "\n" << kUsage;
  return 2;
}

std::optional<double> positive(const char* v) {
  const auto d = v ? toFiniteNumber(v) : std::nullopt;
  return d && *d > 0.0 ? d : std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  std::string pets, view, id, detections, calibration, format = "keypoint_rcnn", enclave;
  double speed = 1.0, fps = 7.0, min_score = 0.5;
  std::optional<double> duration_s;
  std::uint64_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (!v) return usage(arg + " needs a value");
    if (arg == "--pets") {
      pets = v;
    } else if (arg == "--view") {
      view = v;
      if (view != "1" && view != "3" && view != "8") return usage("--view must be 1, 3 or 8");
    } else if (arg == "--id") {
      id = v;
      if (id.empty() || id.size() > 64) return usage("--id must be 1..64 characters");
    } else if (arg == "--dds-enclave") {
      enclave = v;
    } else if (arg == "--detections") {
      detections = v;
    } else if (arg == "--calibration") {
      calibration = v;
    } else if (arg == "--format") {
      format = v;
      if (format != "keypoint_rcnn" && format != "motchallenge") return usage("--format must be keypoint_rcnn or motchallenge");
    } else if (arg == "--seed") {
      char* end = nullptr;
      seed = std::strtoull(v, &end, 10);
      if (end == v || *end != '\0' || v[0] == '-') return usage("--seed needs a non-negative integer");
    } else if (arg == "--min-score") {
      const auto n = toFiniteNumber(v);
      if (!n) return usage("--min-score needs a number");
      min_score = *n;
    } else if (arg == "--speed" || arg == "--duration" || arg == "--fps") {
      const auto n = positive(v);
      if (!n) return usage(arg + " needs a positive number");
      (arg == "--speed" ? speed : arg == "--fps" ? fps : duration_s.emplace()) = *n;
    } else {
      return usage("unknown argument '" + arg + "'");
    }
    ++i;
  }
  if (!pets.empty()) {
    if (view.empty()) return usage("--pets needs --view");
    if (!detections.empty() || !calibration.empty()) return usage("--pets or --detections, not both");
    const std::string v3 = "00" + view;
    if (id.empty()) id = "view-" + v3;
    const std::filesystem::path dir(pets);
    calibration = (dir / ("calibration_tsai/View_" + v3 + ".xml")).string();
    detections =
        (dir / ("detections_mot3d_keypointrcnn/keypointsrcnn_resnet50_fpn_View_" + v3 + "_finetuned_2.json")).string();
    format = "keypoint_rcnn";
    fps = 7.0;  // PETS09-S2L1
    min_score = 0.5;
  } else if (detections.empty() || calibration.empty() || id.empty()) {
    return usage("give --pets DIR --view N, or --detections FILE --calibration FILE --id ID");
  }
  if (!dds::isBeliefCameraId(id)) return usage(std::string("--id names the camera's DDS partition: ") + dds::kBeliefCameraIdRule);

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
      std::printf("{\"t\":%.3f,\"camera\":\"%s\",\"frames\":%zu,\"published\":%llu,\"components\":%zu,\"matched\":%u}\n",
                  t, id.c_str(), k + 1, static_cast<unsigned long long>(published), belief.components.size(),
                  writer.matched());
      std::fflush(stdout);
    }
  }
  return 0;
}
