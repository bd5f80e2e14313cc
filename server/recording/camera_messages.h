#pragma once
// A frames camera's image and calibration as Foxglove Protobuf messages:
//
//   /camera/<id>/image        foxglove.CompressedImage    the JPEG bytes as read, format "jpeg"
//   /camera/<id>/calibration  foxglove.CameraCalibration  an approximate pinhole model
//
// Both carry frame_id = the camera's id. Foxglove and Rerun know no Tsai model, so the
// calibration is its pinhole part: fx = sx f / dpx, fy = f / dpy (focal length over the
// sensor element size, in pixels), principal point (cx, cy), R identity, P = [K | 0]. Tsai's
// one radial term (kappa1, on the sensor plane) is left out, distortion_model "plumb_bob" with
// D all zero: on PETS view 1 kappa1 moves a corner pixel by a few pixels, fine for overlaying
// an image, not for measuring in it (use the Tsai file for that).

#include <string>
#include <vector>

#include "cameras/frames_camera.h"
#include "recording/foxglove_messages.h"
#include "vision/tsai_camera.h"

namespace intent::recording {

std::vector<FoxgloveTopic> cameraTopics(const std::string& camera_id);
// As foxgloveDescriptorSet, for the two schemas above.
std::string cameraDescriptorSet(const std::string& schema);
// The image and the calibration, stamped with the tick's site time.
std::vector<EncodedMessage> cameraMessages(const server::CameraImage& image, const std::string& camera_id,
                                           const vision::TsaiCalibration& calibration);

// The pinhole approximation's K, row-major (exposed for its test).
std::vector<double> pinholeK(const vision::TsaiCalibration& calibration);

}  // namespace intent::recording
