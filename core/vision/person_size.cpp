#include "vision/person_size.h"

#include <cmath>
#include <stdexcept>

namespace intent::vision {

std::optional<double> expectedPersonHeightPx(const Camera& camera, Vec2 foot_px, double person_height_m) {
  const auto ground = camera.imageToGround(foot_px);
  if (!ground) return std::nullopt;
  const auto foot = camera.worldToImage({ground->x, ground->y, 0.0});
  const auto head = camera.worldToImage({ground->x, ground->y, person_height_m});
  if (!foot || !head || !(foot->y > head->y)) return std::nullopt;
  // The vertical extent, because that is what a box's height measures.
  return foot->y - head->y;
}

bool personSized(const Camera& camera, const tracking::BoxPx& box, const PersonSizeGate& gate) {
  const auto expected =
      expectedPersonHeightPx(camera, {box.left + 0.5 * box.width, box.top + box.height}, gate.person_height_m);
  return expected && std::abs(box.height / *expected - 1.0) <= gate.height_tolerance;
}

void checkPersonSizeGate(const PersonSizeGate& gate) {
  if (!(gate.person_height_m > 0.0) || !(gate.height_tolerance > 0.0 && gate.height_tolerance < 1.0))
    throw std::invalid_argument("PersonSizeGate: person_height_m must be > 0 and height_tolerance in (0, 1)");
}

}  // namespace intent::vision
