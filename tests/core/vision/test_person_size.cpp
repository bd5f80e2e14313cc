// The person-size gate through PETS 2009 view 1's calibration: a person is about 75 px tall mid
// image, and a cone-sized box at the same foot point is not a person.

#include "vision/person_size.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "pets_view1_camera.h"
#include "vision/tsai_camera.h"

namespace intent::vision {
namespace {

TsaiCamera view1() { return testing::petsView1Camera(); }

tracking::BoxPx boxWithFootAt(Vec2 foot_px, double height_px) {
  return {foot_px.x - 0.2 * height_px, foot_px.y - height_px, 0.4 * height_px, height_px};
}

TEST(PersonSize, APersonsBoxPassesAndAConeOrAGiantAtTheSamePlaceDoNot) {
  const TsaiCamera camera = view1();
  const PersonSizeGate gate;
  const Vec2 foot{430, 205};
  const auto h = expectedPersonHeightPx(camera, foot, gate.person_height_m);
  ASSERT_TRUE(h.has_value());
  EXPECT_GT(*h, 40.0);
  EXPECT_TRUE(personSized(camera, boxWithFootAt(foot, *h), gate));
  EXPECT_TRUE(personSized(camera, boxWithFootAt(foot, 0.8 * *h), gate)) << "a child or a short adult";
  EXPECT_FALSE(personSized(camera, boxWithFootAt(foot, 0.3 * *h), gate)) << "a traffic cone";
  EXPECT_FALSE(personSized(camera, boxWithFootAt(foot, 1.6 * *h), gate));
  // Nearer the camera (lower in the image) a person is taller; the same pixels no longer pass.
  const Vec2 near{430, 540};
  EXPECT_GT(*expectedPersonHeightPx(camera, near, gate.person_height_m), 1.3 * *h);
  EXPECT_FALSE(personSized(camera, boxWithFootAt(near, *h), gate));
}

TEST(PersonSize, AFootAboveTheHorizonIsNotAPersonAndBadGatesAreRefused) {
  const TsaiCamera camera = view1();
  EXPECT_FALSE(expectedPersonHeightPx(camera, {400, -2000}, 1.75).has_value());
  EXPECT_FALSE(personSized(camera, boxWithFootAt({400, -2000}, 50), {}));
  EXPECT_NO_THROW(checkPersonSizeGate({}));
  EXPECT_THROW(checkPersonSizeGate({0.0, 0.35}), std::invalid_argument);
  EXPECT_THROW(checkPersonSizeGate({1.75, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace intent::vision
