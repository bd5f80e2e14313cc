#include "cameras/frames_camera.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "intent/data/data_file_error.h"
#include "vision/colour_histogram.h"

namespace intent::server {

namespace {

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw data::DataFileError(path, 0, "cannot open the image");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw data::DataFileError(path, 0, "cannot read the image");
  return bytes;
}

cv::Mat decode(const std::string& path, const std::string& bytes) {
  cv::Mat image;
  try {
    const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
    image = cv::imdecode(raw, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw data::DataFileError(path, 0, std::string("cannot decode the image: ") + e.what());
  }
  if (image.empty()) throw data::DataFileError(path, 0, "cannot decode the image");
  return image;
}

}  // namespace

FramesCamera::FramesCamera(std::shared_ptr<const data::FrameFolder> folder,
                           std::shared_ptr<const vision::Camera> camera, int camera_index)
    : folder_(std::move(folder)), camera_(std::move(camera)) {
  if (!folder_ || !camera_) throw std::invalid_argument("a frames camera needs its folder and its calibration");
  params_.camera = camera_index;
}

std::size_t FramesCamera::frames() const { return static_cast<std::size_t>(folder_->last() - folder_->first() + 1); }

std::optional<FramesFrame> FramesCamera::detect(std::size_t index) {
  // A new pass (or a jump back) starts a fresh background model: the same folder then always
  // gives the same detections, whatever came before.
  if (!detector_ || !last_index_ || index <= *last_index_) detector_.emplace(*camera_, params_);
  last_index_ = index;
  FramesFrame out;
  out.number = folder_->first() + static_cast<std::int64_t>(index);
  const std::string path = folder_->path(out.number);
  if (path.empty()) return std::nullopt;
  out.jpeg = readBytes(path);
  const cv::Mat image = decode(path, out.jpeg);
  if (image.cols != camera_->width() || image.rows != camera_->height())
    throw data::DataFileError(path, 0,
                              "image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                                  ", calibration " + camera_->name() + " is " + std::to_string(camera_->width()) + "x" +
                                  std::to_string(camera_->height()));
  out.detections = detector_->detect(image);
  // Each person's colours inside the foreground only (the floor around them is not them).
  for (tracking::Detection& d : out.detections)
    d.appearance = vision::colourHistogram(image, d.box, detector_->foreground()).mass;
  return out;
}

}  // namespace intent::server
