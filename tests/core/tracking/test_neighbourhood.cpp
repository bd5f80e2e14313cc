// aloneWithin answers what the all-pairs loop it replaced answered, including points exactly at
// the distance, on cell borders, far off the grid and not finite.

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "tracking/neighbourhood.h"

namespace intent::tracking {
namespace {

std::vector<bool> allPairs(const std::vector<Vec2>& p, double d) {
  std::vector<bool> alone(p.size(), true);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t k = 0; k < p.size(); ++k)
      if (k != i && norm(p[i] - p[k]) < d) alone[i] = false;
  return alone;
}

TEST(Neighbourhood, SameAnswerAsAllPairs) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> coord(-20.0, 60.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec2> p;
    for (int i = 0; i < 400; ++i) p.push_back({coord(rng), coord(rng)});
    // Pairs exactly at the distance and straddling cell borders.
    p.push_back({3.0, 0.0});
    p.push_back({4.0, 0.0});
    p.push_back({-1e-12, 7.0});
    p.push_back({0.999999999, 7.0});
    const double d = 1.0;
    EXPECT_EQ(aloneWithin(p, d), allPairs(p, d)) << "trial " << trial;
  }
}

TEST(Neighbourhood, OffTheGridAndNotFinite) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Vec2> p = {{1e300, 0.0}, {1e300, 0.5}, {std::nan(""), 0.0}, {inf, 0.0}, {0.0, 0.0}, {0.2, 0.0}};
  EXPECT_EQ(aloneWithin(p, 1.0), allPairs(p, 1.0));
  EXPECT_EQ(aloneWithin(p, 0.0), std::vector<bool>(p.size(), true));
}

}  // namespace
}  // namespace intent::tracking
