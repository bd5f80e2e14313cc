// Appearance: the Bhattacharyya distance between normalised histograms and the slow blend a
// track's appearance follows.

#include "tracking/appearance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

namespace intent::tracking {
namespace {

// A fixed, irregular 16-bin histogram (sums to 1 up to rounding), shifted by `phase`.
Appearance irregular(double phase) {
  Appearance h(16);
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = 1.0 + std::sin(0.7 * static_cast<double>(i) + phase);
  const double total = std::accumulate(h.begin(), h.end(), 0.0);
  for (double& v : h) v /= total;
  return h;
}

TEST(Appearance, IdenticalHistogramsAreAtDistanceZero) {
  const Appearance a{0.3, 0.3, 0.4};
  EXPECT_EQ(bhattacharyyaDistance(a, a), 0.0);
  // Twenty bins of 0.05 sum to a hair over 1 in floating point: the coefficient exceeds 1 and
  // the distance must still be 0, not NaN.
  const Appearance flat(20, 0.05);
  EXPECT_EQ(bhattacharyyaDistance(flat, flat), 0.0);
  // A sum a hair under 1 leaves a remainder of ~1e-16, which the square root makes ~1e-8.
  const Appearance under{0.7, 0.2, 0.1};
  EXPECT_NEAR(bhattacharyyaDistance(under, under), 0.0, 1e-7);
  const Appearance h = irregular(0.0);
  EXPECT_NEAR(bhattacharyyaDistance(h, h), 0.0, 1e-7);
}

TEST(Appearance, DisjointHistogramsAreAtDistanceOne) {
  EXPECT_EQ(bhattacharyyaDistance(Appearance{1.0, 0.0}, Appearance{0.0, 1.0}), 1.0);
  EXPECT_EQ(bhattacharyyaDistance(Appearance{0.5, 0.5, 0.0, 0.0}, Appearance{0.0, 0.0, 0.2, 0.8}), 1.0);
}

TEST(Appearance, NothingKnownIsAsFarAsNothingAlike) {
  const Appearance a{0.5, 0.5};
  EXPECT_EQ(bhattacharyyaDistance(a, Appearance{}), 1.0);
  EXPECT_EQ(bhattacharyyaDistance(Appearance{}, a), 1.0);
  EXPECT_EQ(bhattacharyyaDistance(Appearance{}, Appearance{}), 1.0);
  // Histograms of different layouts are not comparable, even where their first bins agree.
  EXPECT_EQ(bhattacharyyaDistance(a, Appearance{0.5, 0.5, 0.0}), 1.0);
  EXPECT_EQ(bhattacharyyaDistance(Appearance{0.5, 0.5, 0.0}, a), 1.0);
}

TEST(Appearance, PartialOverlapHasTheClosedFormValue) {
  // Coefficient sqrt(0.5 * 0.5) = 0.5 over the one shared bin: distance sqrt(0.5).
  EXPECT_NEAR(bhattacharyyaDistance(Appearance{0.5, 0.5, 0.0}, Appearance{0.0, 0.5, 0.5}), std::sqrt(0.5), 1e-15);
  // Coefficient sqrt(1 * 0.5) = 0.7071...: distance sqrt(1 - sqrt(0.5)).
  EXPECT_NEAR(bhattacharyyaDistance(Appearance{1.0, 0.0}, Appearance{0.5, 0.5}), std::sqrt(1.0 - std::sqrt(0.5)),
              1e-15);
}

TEST(Appearance, TheDistanceIsSymmetricAndBetweenZeroAndOne) {
  for (double phase = 0.0; phase < 6.0; phase += 0.5) {
    const Appearance a = irregular(0.0), b = irregular(phase);
    const double ab = bhattacharyyaDistance(a, b);
    EXPECT_EQ(ab, bhattacharyyaDistance(b, a)) << phase;  // bit for bit
    EXPECT_GE(ab, 0.0);
    EXPECT_LE(ab, 1.0);
  }
  // Farther shifts of the same pattern look less alike.
  EXPECT_LT(bhattacharyyaDistance(irregular(0.0), irregular(0.2)),
            bhattacharyyaDistance(irregular(0.0), irregular(1.0)));
}

TEST(Appearance, BlendIsTheWeightedAverage) {
  Appearance a{1.0, 0.0};
  blendAppearance(a, Appearance{0.0, 1.0}, 0.25);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_DOUBLE_EQ(a[0], 0.75);
  EXPECT_DOUBLE_EQ(a[1], 0.25);
  blendAppearance(a, Appearance{0.0, 1.0}, 0.5);
  EXPECT_DOUBLE_EQ(a[0], 0.375);
  EXPECT_DOUBLE_EQ(a[1], 0.625);
}

TEST(Appearance, BlendKeepsAHistogramNormalisedAndMovesItTowardTheNewOne) {
  Appearance a = irregular(0.0);
  const Appearance b = irregular(2.0);
  const double before = bhattacharyyaDistance(a, b);
  blendAppearance(a, b, 0.1);
  EXPECT_NEAR(std::accumulate(a.begin(), a.end(), 0.0), 1.0, 1e-12);
  EXPECT_LT(bhattacharyyaDistance(a, b), before);
}

TEST(Appearance, BlendRatesZeroAndOneKeepOrReplace) {
  const Appearance original{0.2, 0.3, 0.5};
  const Appearance b{0.6, 0.1, 0.3};
  Appearance kept = original;
  blendAppearance(kept, b, 0.0);
  EXPECT_EQ(kept, original);
  Appearance replaced = original;
  blendAppearance(replaced, b, 1.0);
  EXPECT_EQ(replaced, b);
}

TEST(Appearance, AnUnknownAppearanceBecomesTheFirstOneSeen) {
  Appearance a;
  const Appearance b{0.6, 0.1, 0.3};
  blendAppearance(a, b, 0.05);  // not 5 % of b: all of it
  EXPECT_EQ(a, b);
  // One of another layout is replaced the same way.
  Appearance other{0.5, 0.5};
  blendAppearance(other, b, 0.05);
  EXPECT_EQ(other, b);
}

TEST(Appearance, BlendingWithNothingChangesNothing) {
  Appearance a{0.2, 0.8};
  blendAppearance(a, Appearance{}, 0.5);
  EXPECT_EQ(a, (Appearance{0.2, 0.8}));
  Appearance empty;
  blendAppearance(empty, Appearance{}, 0.5);
  EXPECT_TRUE(empty.empty());
}

}  // namespace
}  // namespace intent::tracking
