#include "recording/camera_messages.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <google/protobuf/descriptor.h>

#include "foxglove/CameraCalibration.pb.h"
#include "foxglove/CompressedImage.pb.h"

#include "recording/foxglove_time.h"

namespace intent::recording {

std::vector<FoxgloveTopic> cameraTopics(const std::string& camera_id) {
  return {{"/camera/" + camera_id + "/image", "foxglove.CompressedImage"},
          {"/camera/" + camera_id + "/calibration", "foxglove.CameraCalibration"}};
}

std::string cameraDescriptorSet(const std::string& schema) {
  const google::protobuf::Descriptor* d = nullptr;
  if (schema == "foxglove.CompressedImage") d = foxglove::CompressedImage::descriptor();
  if (schema == "foxglove.CameraCalibration") d = foxglove::CameraCalibration::descriptor();
  if (!d) throw std::invalid_argument("no camera schema '" + schema + "'");
  return descriptorSetOf(*d);
}

std::vector<double> pinholeK(const vision::TsaiCalibration& c) {
  const double fx = c.sx * c.focal_mm / c.dpx_mm;
  const double fy = c.focal_mm / c.dpy_mm;
  return {fx, 0.0, c.cx_px, 0.0, fy, c.cy_px, 0.0, 0.0, 1.0};
}

std::vector<EncodedMessage> cameraMessages(const server::CameraImage& image, const std::string& camera_id,
                                           const vision::TsaiCalibration& c) {
  const auto topics = cameraTopics(camera_id);
  foxglove::CompressedImage img;
  setFoxgloveStamp(img.mutable_timestamp(), image.stamp_s);
  img.set_frame_id(camera_id);
  if (image.jpeg) img.set_data(*image.jpeg);
  img.set_format("jpeg");

  foxglove::CameraCalibration cal;
  setFoxgloveStamp(cal.mutable_timestamp(), image.stamp_s);
  cal.set_frame_id(camera_id);
  cal.set_width(static_cast<std::uint32_t>(c.width));
  cal.set_height(static_cast<std::uint32_t>(c.height));
  cal.set_distortion_model("plumb_bob");
  for (int i = 0; i < 5; ++i) cal.add_d(0.0);
  const auto k = pinholeK(c);
  for (double v : k) cal.add_k(v);
  for (double v : {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}) cal.add_r(v);
  for (double v : {k[0], 0.0, k[2], 0.0, 0.0, k[4], k[5], 0.0, 0.0, 0.0, 1.0, 0.0}) cal.add_p(v);
  return {{topics[0].topic, img.SerializeAsString()}, {topics[1].topic, cal.SerializeAsString()}};
}

}  // namespace intent::recording
