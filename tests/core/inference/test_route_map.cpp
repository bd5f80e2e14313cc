// A site's walkable layout (route_map.h) and a GoalInference that learns it as it runs.
#include "inference/route_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "inference/goal_inference.h"

namespace intent::inference {
namespace {

// Two exits 3 m apart at the east end: from the west end their directions differ by under 9°.
const std::vector<Goal> kGoals{{7, "lane A", {20, 0}, 1}, {9, "lane B", {20, 3}, 1}};

// A walk east along y from x = 0 to 20, one sample every step_m.
RouteTrack walkEast(double y, double step_m) {
  RouteTrack t;
  for (double x = 0.0; x <= 20.0 + 1e-9; x += step_m) t.push_back({x, y});
  return t;
}

std::vector<double> share(const RouteMap& map, Vec2 p, Vec2 v) {
  std::vector<double> out;
  map.logShare(p, v, out);
  for (double& l : out) l = std::exp(l);
  return out;
}

TEST(RouteMap, PeopleInALaneGoWhereThatLanesWalkersWent) {
  const std::vector<RouteTrack> tracks{walkEast(0, 0.5), walkEast(0, 0.5), walkEast(0, 0.5), walkEast(3, 0.5)};
  const RouteMap map(kGoals, tracks);
  EXPECT_EQ(map.tracksCounted(), 4u);
  const auto in_a = share(map, {2, 0}, {1.3, 0});
  const auto in_b = share(map, {2, 3.2}, {1.3, 0});
  // Three tracks and the prior's 2 split evenly: (3 + 1) / (3 + 2) in lane A.
  EXPECT_NEAR(in_a[0], 0.8, 1e-12);
  EXPECT_GT(in_b[1], in_b[0]);
  EXPECT_NEAR(in_a[0] + in_a[1], 1.0, 1e-12);
  // Nobody walked west, nobody is there, and a standing person has no heading: uniform.
  for (const auto& s : {share(map, {2, 0}, {-1.3, 0}), share(map, {2, 40}, {1.3, 0}), share(map, {2, 0}, {0.1, 0})})
    EXPECT_NEAR(s[0], 0.5, 1e-12);
}

TEST(RouteMap, CountsTracksNotSamplesSoTheFrameRateDoesNotMatter) {
  const RouteMap slow(kGoals, std::vector<RouteTrack>{walkEast(0, 0.52)});   // 2.5 fps at 1.3 m/s
  const RouteMap fast(kGoals, std::vector<RouteTrack>{walkEast(0, 0.144)});  // 9 fps
  EXPECT_EQ(share(slow, {6, 0}, {1.3, 0}), share(fast, {6, 0}, {1.3, 0}));
  EXPECT_NEAR(share(fast, {6, 0}, {1.3, 0})[0], 2.0 / 3.0, 1e-12);  // one track, the prior's 2
}

TEST(RouteMap, ATrackEndingFarFromEveryGoalCountsNowhere) {
  RouteTrack stray = walkEast(0, 0.5);
  stray.push_back({20, 30});
  const RouteMap map(kGoals, std::vector<RouteTrack>{stray});
  EXPECT_EQ(map.tracksCounted(), 0u);
  EXPECT_TRUE(map.counts().empty());
}

TEST(RouteMap, StoredCountsGiveTheSameMapAndBadOnesAreRefused) {
  const RouteMap learnt(kGoals, std::vector<RouteTrack>{walkEast(0, 0.5), walkEast(3, 0.5)});
  const auto counts = learnt.counts();
  ASSERT_FALSE(counts.empty());
  const RouteMap stored({7, 9}, learnt.grid(), learnt.params(), counts);
  for (const Vec2 p : {Vec2{2, 0}, Vec2{10, 3}, Vec2{19, 1.5}})
    EXPECT_EQ(share(stored, p, {1.3, 0}), share(learnt, p, {1.3, 0}));
  auto refused = [&](RouteMap::Count c) {
    EXPECT_THROW(RouteMap({7, 9}, learnt.grid(), learnt.params(), std::vector<RouteMap::Count>{c}),
                 std::invalid_argument);
  };
  refused({learnt.grid().nx, 0, 0, 0, 1.0});  // outside the grid
  refused({0, 0, 8, 0, 1.0});                 // no ninth heading
  refused({0, 0, 0, 2, 1.0});                 // two goals only
  refused({0, 0, 0, 0, -1.0});
  refused({0, 0, 0, 0, NAN});
  // A map too large to be meant (more than 2^24 counts) is refused, however it would be made.
  const std::vector<Goal> far{{7, "here", {0, 0}, 1}, {9, "a continent away", {1e6, 1e6}, 1}};
  EXPECT_THROW(RouteMap::overGoals(far, 20.0), std::invalid_argument);
  EXPECT_THROW(RouteMap(kGoals, std::vector<RouteTrack>{{{0, 0}, {1e300, 1e300}}}), std::invalid_argument);
  EXPECT_THROW(RouteMap({7, 9}, {{0, 0}, 100000, 100000}, learnt.params(), std::vector<RouteMap::Count>{}),
               std::invalid_argument);
  RouteMapParams bad;
  bad.cell_m = 0.0;
  EXPECT_THROW(RouteMap(kGoals, std::vector<RouteTrack>{}, bad), std::invalid_argument);
}

// One agent walking east along y at 1.3 m/s from x = 0, at 2.5 Hz, for `steps` updates.
std::vector<double> walkAndAsk(GoalInference& inference, double& t, std::uint64_t id, double y, int steps) {
  for (int i = 0; i < steps; ++i, t += 0.4)
    inference.update(t, std::vector<ObservedAgent>{{id, {0.52 * i, y}, {1.3, 0}}});
  return inference.belief(id)->posterior;
}

InferenceParams withRoutes() {
  InferenceParams params;
  params.fit_velocity_noise = false;
  params.fixed_velocity_sigma_mps = 1.0;
  params.evidence_time_s = 0.4;
  params.route_weight = 1.0;
  return params;
}

TEST(RouteMap, GoalInferenceTakesTheRoutesAsEvidenceForTheGoalsTheyWereLearntFor) {
  InferenceParams params = withRoutes();
  double t = 0.0;
  GoalInference without(kGoals, params);
  const auto plain = walkAndAsk(without, t, 1, 0.0, 6);
  params.routes = std::make_shared<const RouteMap>(kGoals, std::vector<RouteTrack>{walkEast(0, 0.5), walkEast(0, 0.5)});
  GoalInference with(kGoals, params);
  t = 0.0;
  const auto routed = walkAndAsk(with, t, 1, 0.0, 6);
  EXPECT_GT(routed[0], plain[0] + 0.1);  // lane A's walkers went to A
  const std::vector<Goal> others{{7, "lane A", {20, 0}, 1}, {8, "elsewhere", {20, 3}, 1}};
  EXPECT_THROW(GoalInference(others, params), std::invalid_argument);
  params.route_weight = -1.0;
  EXPECT_THROW(GoalInference(kGoals, params), std::invalid_argument);
}

TEST(RouteMap, ASiteThatLearnsAsItRunsUsesOnlyTracksItHasForgotten) {
  InferenceParams params = withRoutes();
  GoalInference fixed(kGoals, params);
  params.learn_from_tracks = true;
  GoalInference learning(kGoals, params);
  double t_fixed = 0.0, t_learning = 0.0;
  // The first walker goes down lane A to its end; nothing is learnt while it is seen.
  for (int i = 0; i <= 38; ++i, t_fixed += 0.4, t_learning += 0.4) {
    const std::vector<ObservedAgent> now{{1, {0.52 * i, 0.0}, {1.3, 0}}};
    fixed.update(t_fixed, now);
    learning.update(t_learning, now);
    // An empty map's share is uniform: the same posterior (but for rounding in the normalisation).
    for (std::size_t g = 0; g < kGoals.size(); ++g)
      EXPECT_NEAR(learning.belief(1)->posterior[g], fixed.belief(1)->posterior[g], 1e-12) << "step " << i;
  }
  // Gone for longer than forget_after_s: it is counted. The next walker in lane A is told.
  t_fixed += 3.0;
  t_learning += 3.0;
  const auto before = walkAndAsk(fixed, t_fixed, 2, 0.0, 6);
  const auto after = walkAndAsk(learning, t_learning, 2, 0.0, 6);
  EXPECT_GT(after[0], before[0] + 0.05);
}

TEST(RouteMap, ASiteThatLearnsAsItRunsLearnsWherePeopleGoFromEachGoal) {
  const std::vector<Goal> goals{{1, "west", {0, 0}, 1}, {2, "east", {20, 0}, 1}, {3, "north", {10, 10}, 1}};
  InferenceParams params = withRoutes();
  params.learn_from_tracks = true;
  GoalInference inference(goals, params);
  double t = 0.0;
  // Two people, one after the other, walk from west to east and are forgotten.
  for (std::uint64_t id : {1u, 2u}) {
    for (int i = 0; i <= 38; ++i, t += 0.4)
      inference.update(t, std::vector<ObservedAgent>{{id, {0.52 * i, 0.0}, {1.3, 0}}});
    t += 3.0;
  }
  // The update that forgets a track learns from it after its own agents: nobody is there yet.
  inference.update(t, std::vector<ObservedAgent>{});
  // A newcomer at west, before any step: the learnt row, (1 + 2) / (3 + 2) for east.
  inference.update(t += 0.4, std::vector<ObservedAgent>{{3, {0.5, 0.0}, {0, 0}}});
  EXPECT_NEAR(inference.belief(3)->posterior[1], 3.0 / 5.0, 1e-12);
  EXPECT_NEAR(inference.belief(3)->posterior[0], 1.0 / 5.0, 1e-12);
  // One far from every goal starts uniform.
  inference.update(t + 0.4, std::vector<ObservedAgent>{{3, {0.5, 0.0}, {0, 0}}, {4, {10, -30}, {0, 0}}});
  EXPECT_NEAR(inference.belief(4)->posterior[2], 1.0 / 3.0, 1e-12);
}

TEST(RouteMap, ACopyOfALearningInferenceLearnsOnItsOwn) {
  InferenceParams params = withRoutes();
  params.learn_from_tracks = true;
  GoalInference original(kGoals, params);
  GoalInference copy = original;
  double t = 0.0;
  for (int i = 0; i <= 38; ++i, t += 0.4) copy.update(t, std::vector<ObservedAgent>{{1, {0.52 * i, 0.0}, {1.3, 0}}});
  t += 3.0;
  double t_original = t;
  const auto taught = walkAndAsk(copy, t, 2, 0.0, 6);
  const auto untaught = walkAndAsk(original, t_original, 2, 0.0, 6);
  EXPECT_GT(taught[0], untaught[0] + 0.05);  // only the copy saw the first walker
}

}  // namespace
}  // namespace intent::inference
