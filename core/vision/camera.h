#pragma once
// A calibrated camera: world points (metres, ground plane z = 0) to pixels and pixels back to
// the ground. Two models implement it: Tsai (the PETS 2009 files) and OpenCV's pinhole with
// radial-tangential distortion. Calibration files are in millimetres; the conversion happens
// once, at construction, so everything outside a model is metres.

#include <optional>
#include <string>
#include <vector>

#include "geometry/vec2.h"

namespace intent::vision {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

class Camera {
 public:
  virtual ~Camera() = default;
  // Pixel (u right, v down) of a world point in metres; nullopt behind the camera.
  virtual std::optional<Vec2> worldToImage(const Vec3& world_m) const = 0;
  // Where the ray through a pixel meets the ground plane z = 0, in metres; nullopt when the ray
  // points at or above the horizon.
  virtual std::optional<Vec2> imageToGround(Vec2 pixel) const = 0;
  // Optical centre in world metres.
  virtual Vec3 centre() const = 0;
  int width() const { return width_; }
  int height() const { return height_; }
  const std::string& name() const { return name_; }

  // The part of the ground the image sees: the image border traced onto the ground (border
  // rays above the horizon are cut at max_range_m from the camera's foot), counter-clockwise.
  std::vector<Vec2> groundFootprint(double max_range_m = 60.0, int samples_per_edge = 16) const;

 protected:
  Camera(std::string name, int width, int height) : name_(std::move(name)), width_(width), height_(height) {}

 private:
  std::string name_;
  int width_;
  int height_;
};

// Where a ray from `origin` along `direction` meets z = 0; nullopt if it does not go down.
std::optional<Vec2> rayToGround(const Vec3& origin, const Vec3& direction);

}  // namespace intent::vision
