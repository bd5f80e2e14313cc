#pragma once
// A frames camera's source: the folder's images, one at a time, through the background
// detector (MOG2 + calibrated size gate), each detection carrying its colour histogram as
// appearance. Lives on the pipeline thread, which calls detect() once per new frame: decoding a
// 768 x 576 JPEG and MOG2 take about 6 ms (docs/server.md), fine inline at 7 fps.
//
// Deterministic: the background model starts over whenever the loop does (or any frame comes
// out of order), so every pass over the folder gives the same detections.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "intent/data/frame_folder.h"
#include "tracking/detection.h"
#include "vision/background_detector.h"
#include "vision/camera.h"

namespace intent::server {

struct FramesFrame {
  std::int64_t number = 0;  // the file's frame number
  std::string jpeg;         // the file's bytes as read (for the recorder's CompressedImage)
  std::vector<tracking::Detection> detections;
};

// A frame's image as the recorder takes it: shared, so queueing it copies no JPEG.
struct CameraImage {
  std::size_t camera = 0;  // index into the site's cameras
  double stamp_s = 0.0;    // site time of the tick that fed it
  std::int64_t frame = 0;  // the file's frame number
  std::shared_ptr<const std::string> jpeg;
};

class FramesCamera {
 public:
  // camera_index goes into every Detection; both shared pointers must be non-null.
  FramesCamera(std::shared_ptr<const data::FrameFolder> folder, std::shared_ptr<const vision::Camera> camera,
               int camera_index);

  // Frames in one pass of the loop, gaps included (last - first + 1).
  std::size_t frames() const;
  std::int64_t first() const { return folder_->first(); }  // the folder's first frame number
  // The frame at loop position `index` (0 = the folder's first); nullopt for a gap (no file:
  // the background model does not see it either). Throws data::DataFileError naming the file
  // when it cannot be read, does not decode or is not the calibration's size.
  std::optional<FramesFrame> detect(std::size_t index);

 private:
  std::shared_ptr<const data::FrameFolder> folder_;
  std::shared_ptr<const vision::Camera> camera_;
  vision::BackgroundDetectorParams params_;
  std::optional<vision::BackgroundDetector> detector_;
  std::optional<std::size_t> last_index_;
};

}  // namespace intent::server
