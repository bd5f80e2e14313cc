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

// aloneAmong, for any few of the points, answers what aloneWithin answers for them.
std::vector<bool> picked(const std::vector<bool>& all, const std::vector<std::size_t>& queries) {
  std::vector<bool> out;
  for (const std::size_t q : queries) out.push_back(all[q]);
  return out;
}

TEST(Neighbourhood, AloneAmongAnswersForTheQueriesAsAllPairs) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> coord(-20.0, 60.0), jitter(-1.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec2> p;
    for (int i = 0; i < 400; ++i) p.push_back({coord(rng), coord(rng)});
    p.push_back({3.0, 0.0});
    p.push_back({4.0, 0.0});  // exactly the distance from the one before
    p.push_back({5.0 + 1e-12, 0.0});
    // A cluster some queries sit in, so that the box around them keeps points out and in.
    const Vec2 centre{coord(rng), coord(rng)};
    for (int i = 0; i < 30; ++i) p.push_back({centre.x + jitter(rng), centre.y + jitter(rng)});
    std::vector<std::size_t> queries;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (i >= 400 || i % (7 + static_cast<std::size_t>(trial)) == 0) queries.push_back(i);
    const auto all = allPairs(p, 1.0);
    EXPECT_EQ(aloneAmong(p, queries, 1.0), picked(all, queries)) << "trial " << trial;
    const std::vector<std::size_t> few = {400, 401, 402};
    EXPECT_EQ(aloneAmong(p, few, 1.0), picked(all, few));
  }
}

TEST(Neighbourhood, AloneAmongOffTheGridAndNotFinite) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Vec2> p = {{1e300, 0.0}, {1e300, 0.5}, {std::nan(""), 0.0}, {inf, 0.0}, {0.0, 0.0}, {0.2, 0.0}};
  const std::vector<std::size_t> every = {0, 1, 2, 3, 4, 5}, some = {2, 3, 5};
  EXPECT_EQ(aloneAmong(p, every, 1.0), allPairs(p, 1.0));
  EXPECT_EQ(aloneAmong(p, some, 1.0), picked(allPairs(p, 1.0), some));
  EXPECT_EQ(aloneAmong(p, some, 0.0), std::vector<bool>(some.size(), true));
  EXPECT_TRUE(aloneAmong(p, {}, 1.0).empty());
}

}  // namespace
}  // namespace intent::tracking
