#include "vision/foot_uncertainty.h"

namespace intent::vision {

std::optional<Covariance2> footCovariance(const Camera& camera, Vec2 foot_px, double box_height_px,
                                          const FootUncertaintyParams& params) {
  // Jacobian of imageToGround by central differences over one pixel: the map is smooth at that
  // scale and every camera model gets it for free.
  constexpr double kStepPx = 1.0;
  const auto du_plus = camera.imageToGround(foot_px + Vec2{kStepPx, 0});
  const auto du_minus = camera.imageToGround(foot_px - Vec2{kStepPx, 0});
  const auto dv_plus = camera.imageToGround(foot_px + Vec2{0, kStepPx});
  const auto dv_minus = camera.imageToGround(foot_px - Vec2{0, kStepPx});
  if (!du_plus || !du_minus || !dv_plus || !dv_minus) return std::nullopt;
  const Vec2 ju = (*du_plus - *du_minus) * (0.5 / kStepPx);  // ground metres per pixel along u
  const Vec2 jv = (*dv_plus - *dv_minus) * (0.5 / kStepPx);  // along v
  const double su = params.horizontal_fraction * box_height_px;
  const double sv = params.vertical_fraction * box_height_px;
  const double c2 = params.calibration_std_m * params.calibration_std_m;
  return Covariance2{su * su * ju.x * ju.x + sv * sv * jv.x * jv.x + c2, su * su * ju.x * ju.y + sv * sv * jv.x * jv.y,
                     su * su * ju.y * ju.y + sv * sv * jv.y * jv.y + c2};
}

}  // namespace intent::vision
