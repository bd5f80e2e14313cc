#pragma once
// A camera that intentd reads on its clock, one implementation per kind of source:
//
//   simulated   the demo's overhead camera model on the simulated world's people
//   replay      a recorded detection file, looped
//   frames      a folder of JPEG frames through the background detector, looped
//
// each driven by its one rate (frame k at site time k / rate_hz, cameras/frame_schedule.h).
// External and DDS cameras have no source here: their data come in from outside
// (Pipeline::post, Pipeline::receiveBelief), at their senders' rates.
//
// A source lives on the pipeline thread, or on one of the tick's workers: read() of two sources
// may run at once, one source's never.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "cameras/frames_camera.h"
#include "geometry/vec2.h"
#include "site/camera_config.h"
#include "tracking/detection.h"

namespace intent::server {

// What a source gives when one of its frames is due.
struct SourceFrame {
  std::vector<tracking::Detection> detections;
  double source_stamp_s = 0.0;       // the frame's stamp on the source's own clock (s)
  std::optional<CameraImage> image;  // a frames camera's JPEG, when the site asks to record this one
};

class CameraSource {
 public:
  virtual ~CameraSource() = default;
  // A clock tick at site time stamp_s (s): the frame that has come due since the last call, if
  // any. people_m: where the simulated world's people are (only a simulated camera sees them).
  // A frames camera's unreadable file throws data::DataFileError naming it.
  virtual std::optional<SourceFrame> read(double stamp_s, std::span<const Vec2> people_m) = 0;
  virtual double rateHz() const = 0;  // the camera's one rate (Hz), the site's rate_hz
};

// The source of the site's camera `index`, or nullptr for one fed from outside, and for a
// replay or frames camera without its data (a recording replayed where the files are not: a
// reprocess feeds it the recorded detections instead). seed: the site's running seed; a
// simulated camera draws with ++seed, so that every site keeps the seeds it always had.
std::unique_ptr<CameraSource> makeCameraSource(const CameraConfig& camera, std::size_t index, std::uint64_t& seed);

}  // namespace intent::server
