#pragma once
// A site's camera: its id and its source, one configuration type per kind of source, as the
// site file's "cameras" give them (schemas/site.schema.json). parseCamera() is the one place a
// camera is read from JSON and cameraKindName() the one place a kind gets its name back (for the
// JSON the service writes); everywhere else a camera's kind is its type.
//
// One rate per camera, `rate_hz` in the site file, for the cameras intentd reads on its clock
// (simulated, replay, frames): frame k is due at site time k / rate_hz and is fed at the first
// clock tick at or after it (server/cameras/frame_schedule.h), so no such camera may be faster
// than rates.tracking_hz. Cameras fed from outside (external: POST /v1/detections; dds: a camera
// node's beliefs) send at their own rate and have none in the site; GET /v1/cameras reports
// what each camera delivers, measured.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/vec2.h"
#include "inference/goal_set.h"
#include "sim/simulated_camera.h"
#include "tracking/detection.h"
#include "vision/camera.h"
#include "vision/tsai_camera.h"

namespace intent::data {
class FrameFolder;
}

namespace intent::server {

// The demo's overhead camera model, observing the simulated world's people.
struct SimulatedCameraConfig {
  sim::SimulatedCameraParams params{};  // site file "simulated" (foot, height_m, field_of_view, noise figures)
  double rate_hz = 30.0;  // frames per second of site time; default the site's rates.tracking_hz (one per clock tick)
};

// A recorded detection file replayed through its calibration, looped (PETS 2009 views). Paths
// are relative to --data; frames are filled by loadSiteData(), not by parseCamera().
struct ReplayCameraConfig {
  std::string calibration;               // Tsai XML
  std::string detections;                // detection file
  std::string format = "keypoint_rcnn";  // "keypoint_rcnn" (mot3d JSON) | "motchallenge" (det.txt)
  double min_score = 0.5;                // detections at or below are dropped
  double rate_hz = 7.0;  // the recording's frame rate, Hz (default PETS 2009's): frame k at site time k / rate_hz
  std::vector<tracking::DetectionFrame> frames;
};

// A folder of numbered frames (MOTChallenge img1/000001.jpg ...) through the background
// detector and the camera's calibration, looped. The folder is relative to --data and listed
// by loadSiteData(), not by parseCamera().
struct FramesCameraConfig {
  std::string folder;
  std::string calibration;  // Tsai XML (required: the detector's size gate and the foot points need it)
  double rate_hz = 7.0;  // the frames' rate, Hz (default PETS 2009's): frame k (from the folder's first) at k / rate_hz
  // Every how many frames one goes to the recorder as a foxglove.CompressedImage (1: all; at
  // PETS's 7 fps that is about 0.86 MB/s of JPEG).
  int record_every = 1;
  std::shared_ptr<const data::FrameFolder> listing;  // filled by loadSiteData()
  vision::TsaiCalibration tsai{};  // the calibration's numbers, for the recorder's pinhole approximation
};

// Fed only by POST /v1/detections.
struct ExternalCameraConfig {
  // Optional: a Tsai calibration (relative to --data) that lets a post send image boxes
  // instead of ground points, and tells fusion where the camera sees the floor.
  std::string calibration;
  // Optional, without a calibration: the floor it sees (m), so that fusion weighs its misses
  // only there and confirms across views (a calibration's footprint wins when both are given).
  std::optional<inference::Region> field_of_view;
};

// A camera node on DDS (intent-camera), whose beliefs go straight to fusion; its id names its
// partition, intent/camera/<id>.
struct DdsCameraConfig {
  std::string calibration;                         // optional, as an external camera's
  std::optional<inference::Region> field_of_view;  // optional, as an external camera's
};

using CameraSourceConfig =
    std::variant<SimulatedCameraConfig, ExternalCameraConfig, ReplayCameraConfig, FramesCameraConfig, DdsCameraConfig>;

struct CameraConfig {
  std::string id;
  CameraSourceConfig source = ExternalCameraConfig{};
  std::shared_ptr<const vision::Camera> model;  // the calibration, loaded by loadSiteData(); shared between threads

  template <class Kind>
  const Kind* as() const {
    return std::get_if<Kind>(&source);
  }
  template <class Kind>
  Kind* as() {
    return std::get_if<Kind>(&source);
  }
  template <class Kind>
  bool is() const {
    return std::holds_alternative<Kind>(source);
  }
};

// The site file's name of the camera's kind ("simulated", "external", "replay", "frames",
// "dds"), for the JSON the service writes (GET /v1/cameras, snapshots, recordings).
const char* cameraKindName(const CameraSourceConfig& source);
// The camera's one rate (Hz) when intentd reads it on its clock; nullopt for a camera fed from outside.
std::optional<double> cameraRateHz(const CameraConfig& camera);
// The calibration file the camera names (relative to --data), "" for none.
std::string cameraCalibration(const CameraConfig& camera);
// Where the camera sees the floor, a polygon (m): a simulated camera's field of view, else the
// calibration's ground footprint, else the site's field_of_view; empty when nothing says.
std::vector<Vec2> cameraFootprint(const CameraConfig& camera);

// One camera of the site file at JSON path `path` ("/cameras/<index>"): its kind's members only,
// each checked; throws json_check::JsonError naming the offending member's path and why.
// tracking_hz: the site's clock (a simulated camera's default rate, every camera's bound).
CameraConfig parseCamera(const nlohmann::json& j, const std::string& path, std::size_t index,
                         const inference::Region& floor, double tracking_hz);

}  // namespace intent::server
