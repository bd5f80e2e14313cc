#include "tracking/global_fusion.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace intent::tracking {
namespace {

BeliefComponent person(Vec2 at, Vec2 velocity, Covariance2 covariance = {0.04, 0.0, 0.04}) {
  return {{0.5, at, covariance}, velocity};
}

TEST(GlobalFusion, TwoViewsOfTheSamePeopleGiveOneTrackEach) {
  GlobalFusion fusion;
  std::vector<std::uint64_t> first_ids;
  for (int f = 0; f < 20; ++f) {
    const double t = f / 7.0;
    const Vec2 a{1.3 * t, 0.0}, b{10.0 - 1.3 * t, 4.0};
    // Camera 1 sees both 0.3 m off where camera 0 does (calibration error).
    const std::vector<BeliefComponent> cam0{person(a, {1.3, 0}), person(b, {-1.3, 0})};
    const std::vector<BeliefComponent> cam1{person(a + Vec2{0.3, -0.1}, {1.3, 0}),
                                            person(b + Vec2{-0.2, 0.3}, {-1.3, 0})};
    fusion.receive(0, t, cam0);
    fusion.receive(1, t, cam1);
    const auto tracks = fusion.update(t);
    EXPECT_EQ(fusion.lastCameras().size(), 2u);
    if (f == 0) continue;
    ASSERT_EQ(tracks.size(), 2u) << "frame " << f;
    for (const Track& track : tracks) EXPECT_EQ(track.cameras, (std::vector<int>{0, 1}));
    std::vector<std::uint64_t> ids{tracks[0].id, tracks[1].id};
    std::sort(ids.begin(), ids.end());
    if (first_ids.empty()) first_ids = ids;
    EXPECT_EQ(ids, first_ids) << "identities changed at frame " << f;
  }
}

TEST(GlobalFusion, ViewsUnsureAlongDifferentRaysMeetWhereBothAgree) {
  // Camera 0 looks along x and is unsure along x; camera 1 along y. The person stands at the
  // origin; each view is 0.6 m off along its own ray. Fused, the track sits near the origin,
  // closer than either view.
  GlobalFusionParams params;
  params.hits_to_confirm = 1;
  GlobalFusion fusion(params);
  fusion.receive(0, 0.0, std::vector<BeliefComponent>{person({0.6, 0.0}, {}, {0.5, 0.0, 0.01})});
  fusion.receive(1, 0.0, std::vector<BeliefComponent>{person({0.0, 0.6}, {}, {0.01, 0.0, 0.5})});
  fusion.update(0.0);
  fusion.receive(0, 0.1, std::vector<BeliefComponent>{person({0.6, 0.0}, {}, {0.5, 0.0, 0.01})});
  fusion.receive(1, 0.1, std::vector<BeliefComponent>{person({0.0, 0.6}, {}, {0.01, 0.0, 0.5})});
  const auto tracks = fusion.update(0.1);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT(norm(tracks[0].position_m), 0.1);
}

TEST(GlobalFusion, ALateOrDeadCameraIsLeftOutNotWaitedFor) {
  GlobalFusion fusion;
  fusion.receive(0, 0.0, std::vector<BeliefComponent>{person({0, 0}, {})});
  fusion.receive(1, 0.0, std::vector<BeliefComponent>{person({5, 5}, {})});
  fusion.update(0.0);
  EXPECT_EQ(fusion.lastCameras().size(), 2u);
  fusion.receive(0, 1.0, std::vector<BeliefComponent>{person({0.1, 0}, {})});  // camera 1 went quiet
  fusion.update(1.0);
  ASSERT_EQ(fusion.lastCameras().size(), 1u);
  EXPECT_EQ(fusion.lastCameras().front(), 0);
}

TEST(GlobalFusion, AGhostOnlyOneOfTwoOverlappingCamerasSeesIsNotConfirmed) {
  GlobalFusion fusion;
  const std::vector<Vec2> square{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  fusion.setFieldOfView(0, square);
  fusion.setFieldOfView(1, square);
  for (int f = 0; f < 10; ++f) {
    const double t = f * 0.1;
    fusion.receive(0, t, std::vector<BeliefComponent>{person({0, 0}, {}), person({5, 5}, {})});
    fusion.receive(1, t, std::vector<BeliefComponent>{person({0.1, 0}, {})});  // no one at (5, 5)
    const auto tracks = fusion.update(t);
    if (f == 0) continue;
    ASSERT_EQ(tracks.size(), 1u) << "frame " << f;
    EXPECT_LT(norm(tracks[0].position_m), 0.2);
  }
  // Outside camera 1's view, camera 0 alone is enough.
  fusion.setFieldOfView(1, {{-10, -10}, {2, -10}, {2, 2}, {-10, 2}});
  for (int f = 10; f < 13; ++f) {
    const double t = f * 0.1;
    fusion.receive(0, t, std::vector<BeliefComponent>{person({0, 0}, {}), person({5, 5}, {})});
    fusion.receive(1, t, std::vector<BeliefComponent>{person({0.1, 0}, {})});
    fusion.update(t);
  }
  fusion.receive(0, 1.3, std::vector<BeliefComponent>{person({0, 0}, {}), person({5, 5}, {})});
  fusion.receive(1, 1.3, std::vector<BeliefComponent>{person({0.1, 0}, {})});
  EXPECT_EQ(fusion.update(1.3).size(), 2u);
}

TEST(GlobalFusion, TwoCamerasThatEachSawAPlaceAtAnotherTimeDoNotConfirmIt) {
  // A ghost at (5, 5): camera 0 reports it for four frames, then camera 1 once, never both in the
  // same step. One camera at a time is not two cameras seeing somebody.
  GlobalFusion fusion;
  const std::vector<Vec2> square{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  fusion.setFieldOfView(0, square);
  fusion.setFieldOfView(1, square);
  for (int f = 0; f < 8; ++f) {
    const double t = f * 0.1;
    std::vector<BeliefComponent> cam0{person({0, 0}, {})}, cam1{person({0.1, 0}, {})};
    (f < 4 ? cam0 : cam1).push_back(person({5, 5}, {}));
    fusion.receive(0, t, cam0);
    fusion.receive(1, t, cam1);
    const auto tracks = fusion.update(t);
    // The person both cameras see is reported from the second frame on (two hits), the ghost never.
    if (f > 0) {
      ASSERT_EQ(tracks.size(), 1u) << "frame " << f;
    }
    for (const Track& track : tracks) EXPECT_LT(norm(track.position_m), 0.2) << "frame " << f;
  }
}

// Two overlapping cameras see one person; their beliefs never share a fusion step: camera 1's
// come `lag_s` after camera 0's, and fusion runs for each (as intentd's arrival ticks do).
// Returns the tracks reported after each of camera 1's beliefs.
std::vector<std::size_t> tracksOutOfStep(double lag_s, bool ghost_in_camera_0) {
  GlobalFusion fusion;
  const std::vector<Vec2> square{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  fusion.setFieldOfView(0, square);
  fusion.setFieldOfView(1, square);
  std::vector<std::size_t> reported;
  for (int f = 0; f < 10; ++f) {
    const double t = f / 7.0;
    const Vec2 at{1.4 * t, 0.0};
    std::vector<BeliefComponent> cam0{person(at, {1.4, 0})};
    if (ghost_in_camera_0) cam0.push_back(person({5, 5}, {}));
    fusion.receive(0, t, cam0);
    fusion.update(t);
    // Camera 1's belief is of the same instant t, arriving later: fused where the person is now.
    fusion.receive(1, t, std::vector<BeliefComponent>{person(at + Vec2{0.2, 0.1}, {1.4, 0})});
    const auto tracks = fusion.update(t + lag_s);
    reported.push_back(tracks.size());
    for (const Track& track : tracks) {
      EXPECT_LT(norm(track.position_m - (at + Vec2{1.4 * lag_s, 0.0})), 0.3) << "frame " << f;
    }
  }
  return reported;
}

TEST(GlobalFusion, CamerasOutOfStepConfirmWhomTheyBothSeeAndNotOneCamerasGhost) {
  for (const double lag : {0.01, 0.07, 0.13}) {
    const auto reported = tracksOutOfStep(lag, true);
    // Confirmed once one camera has seen the person twice and both cameras' latest beliefs have
    // them (camera 0's second frame); the ghost at (5, 5) only camera 0 reports, never.
    for (std::size_t f = 1; f < reported.size(); ++f) EXPECT_EQ(reported[f], 1u) << "lag " << lag << " frame " << f;
  }
}

TEST(GlobalFusion, ASecondPersonBesideATrackedOneIsBornWhenTheCameraTellsThemApart) {
  // One camera, two people 0.5 m apart (inside each other's gate): both get a track.
  GlobalFusion fusion;
  std::size_t tracks = 0;
  for (int f = 0; f < 6; ++f) {
    const double t = f / 7.0;
    fusion.receive(0, t,
                   std::vector<BeliefComponent>{person({0.2 * f, 0}, {1.4, 0}), person({0.2 * f, 0.5}, {1.4, 0})});
    tracks = fusion.update(t).size();
  }
  EXPECT_EQ(tracks, 2u);
}

TEST(GlobalFusion, AViewFarOffPullsATrackLessThanAGaussianWould) {
  // Camera 0 pins a person at the origin; camera 1, unsure along x, puts them 1.6 m off (inside
  // the gate). With Student-t measurements the fused track stays nearer camera 0's view.
  const auto fusedX = [](double dof) {
    GlobalFusionParams params;
    params.measurement_dof = dof;
    GlobalFusion fusion(params);
    double x = 0.0;
    for (int f = 0; f < 10; ++f) {
      const double t = f / 7.0;
      fusion.receive(0, t, std::vector<BeliefComponent>{person({0, 0}, {}, {0.04, 0.0, 0.04})});
      fusion.receive(1, t, std::vector<BeliefComponent>{person({1.6, 0}, {}, {0.4, 0.0, 0.04})});
      const auto tracks = fusion.update(t);
      if (!tracks.empty()) x = tracks.front().position_m.x;
    }
    return x;
  };
  const double gaussian = fusedX(0.0), student = fusedX(4.0);
  EXPECT_GT(gaussian, 0.1);
  EXPECT_LT(student, 0.75 * gaussian);
  GlobalFusionParams bad;
  bad.measurement_dof = -1.0;
  EXPECT_THROW(GlobalFusion{bad}, std::invalid_argument);
}

// Camera 0 sees a person walking along x; camera 1, unsure along y (its viewing ray), sees them
// `offset` m off along y from the fourth frame on, beyond the gate. With `second`, camera 0 also
// sees somebody where camera 1 does. Returns the number of tracks reported per frame.
std::vector<std::size_t> tracksPerFrame(double offset, bool second, double merge_after_s) {
  GlobalFusionParams params;
  params.merge_after_s = merge_after_s;
  GlobalFusion fusion(params);
  std::vector<std::size_t> counts;
  for (int f = 0; f < 16; ++f) {
    const double t = f / 7.0;
    const Vec2 at{1.4 * t, 0.0}, off{1.4 * t, offset};
    std::vector<BeliefComponent> cam0{person(at, {1.4, 0})};
    if (second) cam0.push_back(person(off, {1.4, 0}));
    const std::vector<BeliefComponent> cam1{person(f < 3 ? at : off, {1.4, 0}, {0.04, 0.0, 0.6})};
    fusion.receive(0, t, cam0);
    fusion.receive(1, t, cam1);
    counts.push_back(fusion.update(t).size());
  }
  return counts;
}

TEST(GlobalFusion, TwoTracksThatNoCameraEverSeesApartAreMerged) {
  // One person, camera 1 2.5 m off: a second track from frame 4 on, which without merging stays.
  const auto unmerged = tracksPerFrame(2.5, false, 0.0);
  for (std::size_t f = 4; f < unmerged.size(); ++f) ASSERT_EQ(unmerged[f], 2u) << "frame " << f;
  // Merged once the two have been supported by different cameras for 0.5 s (the clock starts
  // while the second is still tentative: merged by frame 8). Camera 1 goes on disagreeing that
  // much, so it starts another duplicate, merged in turn.
  const auto merged = tracksPerFrame(2.5, false, 0.5);
  EXPECT_EQ(merged[8], 1u);
  EXPECT_EQ(merged[9], 1u);
  EXPECT_EQ(merged[14], 1u);
  // Two people there, and camera 0 sees both at once: two tracks stay two.
  const auto two = tracksPerFrame(2.5, true, 0.5);
  for (std::size_t f = 4; f < two.size(); ++f) EXPECT_EQ(two[f], 2u) << "frame " << f;
}

TEST(GlobalFusion, ABeliefIsFusedOnceEvenWhenFusionRunsFasterThanTheCamera) {
  GlobalFusionParams params;
  params.hits_to_confirm = 3;
  GlobalFusion fusion(params);
  fusion.receive(0, 0.0, std::vector<BeliefComponent>{person({0, 0}, {})});
  // Three fusion ticks on one belief are one observation, not three: nothing is confirmed.
  EXPECT_TRUE(fusion.update(0.0).empty());
  EXPECT_TRUE(fusion.update(0.05).empty());
  EXPECT_TRUE(fusion.update(0.1).empty());
}

// Frames at 7 Hz in which a person at the origin is seen (true) or missed (false) by `cameras`
// cameras that all see the place; returns, per frame, whether the person was reported.
std::vector<bool> reportedWhenMissed(int cameras, const std::vector<bool>& seen) {
  GlobalFusion fusion;
  const std::vector<Vec2> square{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  for (int c = 0; c < cameras; ++c) fusion.setFieldOfView(c, square);
  std::vector<bool> reported;
  for (std::size_t f = 0; f < seen.size(); ++f) {
    const double t = static_cast<double>(f) / 7.0;
    for (int c = 0; c < cameras; ++c)
      fusion.receive(c, t, seen[f] ? std::vector<BeliefComponent>{person({0, 0}, {})} : std::vector<BeliefComponent>{});
    const auto tracks = fusion.update(t);
    reported.push_back(!tracks.empty());
    if (!tracks.empty()) {
      EXPECT_EQ(tracks[0].cameras.empty(), !seen[f]) << "frame " << f;
    }
  }
  return reported;
}

TEST(GlobalFusion, AMissedPersonIsReportedWhileLikelyThereAndLessLongTheMoreCamerasMissThem) {
  const std::vector<bool> seen{true, true, true, false, false, false, false, false, false, false};
  // One camera: a detector's miss of a frame or two is not a person leaving, a second is.
  const auto one = reportedWhenMissed(1, seen);
  EXPECT_TRUE(one[3] && one[4]) << "dropped at the first misses";
  EXPECT_FALSE(one[9]) << "still reported after a second unseen";
  // Three cameras that all see the place and all miss: gone after the first miss.
  const auto three = reportedWhenMissed(3, seen);
  EXPECT_TRUE(three[2]);
  EXPECT_FALSE(three[4]);
  std::size_t count_one = 0, count_three = 0;
  for (std::size_t f = 3; f < seen.size(); ++f) count_one += one[f], count_three += three[f];
  EXPECT_GT(count_one, count_three);
}

// A person at the origin seen by camera 0 (7 Hz) for three frames, then missed. With
// `interleaved`, camera 1, which looks elsewhere, sends a belief halfway between camera 0's
// frames and fusion runs for it too (as intentd runs an arrival tick for each camera's data).
// Returns the track's existence at each of camera 0's frames while it is kept.
std::vector<double> existenceWhenMissed(bool interleaved) {
  GlobalFusionParams params;
  params.report_existence = 1e-6;  // report it while kept, to read its existence
  GlobalFusion fusion(params);
  fusion.setFieldOfView(0, {{-10, -10}, {10, -10}, {10, 10}, {-10, 10}});
  fusion.setFieldOfView(1, {{40, 40}, {60, 40}, {60, 60}, {40, 60}});
  std::vector<double> existence;
  for (int f = 0; f < 10; ++f) {
    const double t = f / 7.0;
    if (interleaved && f > 0) {
      fusion.receive(1, t - 0.5 / 7.0, std::vector<BeliefComponent>{person({50, 50}, {})});
      fusion.update(t - 0.5 / 7.0);
    }
    fusion.receive(0, t, f < 3 ? std::vector<BeliefComponent>{person({0, 0}, {})} : std::vector<BeliefComponent>{});
    for (const Track& track : fusion.update(t))
      if (norm(track.position_m) < 1.0) existence.push_back(track.existence);
  }
  return existence;
}

TEST(GlobalFusion, MissEvidenceIsTheTimeWatchedHoweverOftenFusionRuns) {
  const auto alone = existenceWhenMissed(false);
  const auto interleaved = existenceWhenMissed(true);
  ASSERT_GE(alone.size(), 5u);  // seen, then missed for a while
  ASSERT_EQ(interleaved.size(), alone.size());
  // Camera 0 watched the place for 1/7 s between its frames either way; the updates for camera
  // 1 between them neither add to that evidence nor take from it.
  for (std::size_t i = 0; i < alone.size(); ++i) EXPECT_NEAR(interleaved[i], alone[i], 1e-12) << "frame " << i;
  EXPECT_LT(alone.back(), 0.5);  // the misses did count
}

// Two people walk toward each other, meet, stand together for a moment (one camera sees one blob
// with the front person's colours) and walk back the way they came. Returns whether each kept
// their identity.
bool identitiesSurviveAMeetingAndTurnBack(const GlobalFusionParams& params) {
  GlobalFusion fusion(params);
  const Appearance red{0.9, 0.05, 0.05}, blue{0.05, 0.05, 0.9};
  const auto seen = [](Vec2 at, Vec2 v, const Appearance& colours) {
    BeliefComponent c = person(at, v);
    c.appearance = colours;
    return c;
  };
  std::uint64_t red_id = 0, blue_id = 0;
  bool kept = true;
  for (int f = 0; f < 40; ++f) {
    const double t = f / 7.0;
    // Red walks right from x 0, blue left from x 6, both at 1.4 m/s, until they meet at 3 m
    // (f 15); they stand together until f 20, then each walks back.
    const double walked = std::min(f, 15) * 0.2 - std::max(0, f - 20) * 0.2;
    const Vec2 r{walked, 0.0}, b{6.0 - walked, 0.3};
    const double vr = f < 15 ? 1.4 : (f < 20 ? 0.0 : -1.4);
    std::vector<BeliefComponent> components;
    if (norm(r - b) < 0.8) {
      components.push_back(seen((r + b) * 0.5, {}, red));  // one blob, red in front
    } else {
      components.push_back(seen(r, {vr, 0}, red));
      components.push_back(seen(b, {-vr, 0}, blue));
    }
    fusion.receive(0, t, components);
    for (const Track& track : fusion.update(t)) {
      if (track.cameras.empty() || norm(r - b) < 0.8) continue;
      const bool is_red = norm(track.position_m - r) < norm(track.position_m - b);
      std::uint64_t& id = is_red ? red_id : blue_id;
      if (id == 0) id = track.id;
      kept = kept && id == track.id;
    }
  }
  return kept && red_id != 0 && blue_id != 0;
}

TEST(GlobalFusion, ColoursGiveIdentitiesBackWhenAGroupSplits) {
  GlobalFusionParams with;
  EXPECT_TRUE(identitiesSurviveAMeetingAndTurnBack(with));
  // Without the colours the same scene swaps them: the test can fail.
  GlobalFusionParams without;
  without.appearance_std = 1e9;
  EXPECT_FALSE(identitiesSurviveAMeetingAndTurnBack(without));
}

TEST(GlobalFusion, RefusesABeliefOfAnotherVersion) {
  GlobalFusion fusion;
  Belief belief;
  belief.version = kBeliefVersion + 1;
  EXPECT_THROW(fusion.receive(belief), std::invalid_argument);
  belief.version = kBeliefVersion;
  belief.stamp_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fusion.receive(belief), std::invalid_argument);
}

TEST(GlobalFusion, IsAPureFunctionOfItsInputs) {
  const auto run = [] {
    GlobalFusion fusion;
    std::vector<Track> all;
    for (int f = 0; f < 30; ++f) {
      const double t = f / 7.0;
      fusion.receive(0, t, std::vector<BeliefComponent>{person({1.3 * t, 0}, {1.3, 0}), person({3, 1.0 * t}, {0, 1})});
      fusion.receive(2, t, std::vector<BeliefComponent>{person({1.3 * t + 0.2, 0.1}, {1.3, 0})});
      for (const Track& track : fusion.update(t)) all.push_back(track);
    }
    return all;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].position_m.x, b[i].position_m.x);
    EXPECT_EQ(a[i].position_m.y, b[i].position_m.y);
  }
}

}  // namespace
}  // namespace intent::tracking
