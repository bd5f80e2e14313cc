// TrackBook: the identities a tracker keeps (delayed birth, gated Hungarian matching with
// confirmed tracks first, prediction at constant velocity, deletion after a time unseen).

#include "tracking/track_book.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace intent::tracking {
namespace {

TrackObservation seen(Vec2 where, Vec2 velocity = {}) { return {where, velocity, 0.04, 0.01, 0.09}; }

std::vector<TrackEstimate> step(TrackBook& book, double stamp_s, std::vector<TrackObservation> observations) {
  return book.update(stamp_s, observations);
}

const BookTrack* trackWithId(const TrackBook& book, std::uint64_t id) {
  for (const BookTrack& t : book.tracks())
    if (t.id == id) return &t;
  return nullptr;
}

TEST(TrackBook, ATrackIsReportedOnlyOnceItHasBeenSeenHitsToConfirmTimes) {
  TrackBook book({.gate_m = 1.0, .hits_to_confirm = 3, .max_coast_s = 1.0});
  EXPECT_TRUE(step(book, 0.0, {seen({1.0, 2.0})}).empty());
  ASSERT_EQ(book.tracks().size(), 1u);
  EXPECT_EQ(book.tracks()[0].hits, 1);
  EXPECT_TRUE(step(book, 0.25, {seen({1.1, 2.0})}).empty());
  EXPECT_EQ(book.tracks()[0].hits, 2);
  const auto third = step(book, 0.5, {seen({1.2, 2.0}, {0.4, 0.0})});
  ASSERT_EQ(third.size(), 1u);
  EXPECT_EQ(third[0].id, book.tracks()[0].id);
  EXPECT_EQ(third[0].position_m, (Vec2{1.2, 2.0}));
  EXPECT_EQ(third[0].velocity_mps, (Vec2{0.4, 0.0}));
  EXPECT_DOUBLE_EQ(third[0].age_s, 0.5);  // from the first sighting, not from confirmation
  // The covariance reported is the observation's own.
  EXPECT_EQ(third[0].covariance_xx, 0.04);
  EXPECT_EQ(third[0].covariance_xy, 0.01);
  EXPECT_EQ(third[0].covariance_yy, 0.09);
  EXPECT_EQ(step(book, 0.75, {seen({1.3, 2.0})}).size(), 1u);  // stays confirmed
}

TEST(TrackBook, OneHitToConfirmReportsAtBirth) {
  TrackBook book({.gate_m = 1.0, .hits_to_confirm = 1, .max_coast_s = 1.0});
  const auto out = step(book, 3.0, {seen({0.0, 0.0}), seen({5.0, 0.0})});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NE(out[0].id, out[1].id);
  EXPECT_EQ(out[0].age_s, 0.0);
}

TEST(TrackBook, AnObservationBeyondTheGateStartsAnotherTrack) {
  TrackBook book({.gate_m = 1.0, .hits_to_confirm = 1, .max_coast_s = 1.0});
  const auto first = step(book, 0.0, {seen({0.0, 0.0})});
  ASSERT_EQ(first.size(), 1u);
  const auto far = step(book, 0.1, {seen({1.5, 0.0})});
  ASSERT_EQ(far.size(), 1u);
  EXPECT_NE(far[0].id, first[0].id);
  EXPECT_EQ(book.tracks().size(), 2u);
  // Inside the gate of the first track's prediction (still at the origin): the same person.
  const auto near = step(book, 0.2, {seen({0.0, 0.9})});
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].id, first[0].id);
}

TEST(TrackBook, TracksArePredictedAtTheirVelocityBeforeGating) {
  TrackBook book({.gate_m = 0.2, .hits_to_confirm = 1, .max_coast_s = 1.0});
  const auto first = step(book, 0.0, {seen({0.0, 0.0}, {2.0, 0.0})});
  ASSERT_EQ(first.size(), 1u);
  // Half a second later the track is predicted at (1, 0): an observation there is it, one at
  // the old position (1 m from the prediction) is someone else.
  const auto later = step(book, 0.5, {seen({0.0, 0.0}), seen({1.05, 0.0}, {2.0, 0.0})});
  ASSERT_EQ(later.size(), 2u);
  EXPECT_EQ(later[1].id, first[0].id);
  EXPECT_NE(later[0].id, first[0].id);
  // A coasting track moves on: unobserved for 0.25 s more, it is at 1.05 + 2 * 0.25.
  step(book, 0.75, {});
  const BookTrack* coasting = trackWithId(book, first[0].id);
  ASSERT_NE(coasting, nullptr);
  EXPECT_NEAR(coasting->position.x, 1.55, 1e-12);
  EXPECT_EQ(coasting->last_seen_s, 0.5);
}

TEST(TrackBook, MatchingMinimisesTheTotalDistanceNotEachTracksNearest) {
  TrackBook book({.gate_m = 2.0, .hits_to_confirm = 1, .max_coast_s = 1.0});
  const auto first = step(book, 0.0, {seen({0.0, 0.0}), seen({1.0, 0.0})});
  ASSERT_EQ(first.size(), 2u);
  // Greedy nearest-pair would give (0.6) to the track at 1 (0.4 away) and (1.7) to the one at 0
  // (1.7): total 2.1. The optimum crosses nothing: 0.6 + 0.7 = 1.3.
  const auto out = step(book, 0.1, {seen({0.6, 0.0}), seen({1.7, 0.0})});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].id, first[0].id);
  EXPECT_EQ(out[1].id, first[1].id);
}

TEST(TrackBook, ABrieflyMissedConfirmedPersonKeepsTheirIdentityAgainstANewerNearerCandidate) {
  TrackBook book({.gate_m = 1.0, .hits_to_confirm = 2, .max_coast_s = 1.0});
  step(book, 0.0, {seen({0.0, 0.0})});
  const auto confirmed = step(book, 0.1, {seen({0.0, 0.0})});
  ASSERT_EQ(confirmed.size(), 1u);
  const std::uint64_t person = confirmed[0].id;
  // The person is missed for a frame; a false detection 1.5 m away starts a candidate.
  EXPECT_TRUE(step(book, 0.2, {seen({1.5, 0.0})}).empty());
  ASSERT_EQ(book.tracks().size(), 2u);
  // The person reappears 0.9 m from where they were: 0.6 m from the candidate, which is nearer,
  // but the confirmed track is matched first and it is inside its gate.
  const auto back = step(book, 0.3, {seen({0.9, 0.0})});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, person);
  const BookTrack* candidate = nullptr;
  for (const BookTrack& t : book.tracks())
    if (t.id != person) candidate = &t;
  ASSERT_NE(candidate, nullptr);
  EXPECT_EQ(candidate->hits, 1);  // not fed the person's observation
}

TEST(TrackBook, WhatConfirmedTracksLeaveGoesToCandidates) {
  TrackBook book({.gate_m = 1.0, .hits_to_confirm = 2, .max_coast_s = 1.0});
  step(book, 0.0, {seen({0.0, 0.0})});
  const std::uint64_t person = step(book, 0.1, {seen({0.0, 0.0})}).at(0).id;
  step(book, 0.2, {seen({1.5, 0.0})});  // candidate
  const auto out = step(book, 0.3, {seen({1.6, 0.0}), seen({0.9, 0.0})});
  // The person takes 0.9 (1.6 is out of their gate); the candidate takes 1.6 and is confirmed.
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].id, person);
  EXPECT_NE(out[0].id, person);
  EXPECT_EQ(book.tracks().size(), 2u);
}

TEST(TrackBook, ATrackIsDeletedOnceUnseenForLongerThanMaxCoast) {
  TrackBook book({.gate_m = 1.0, .hits_to_confirm = 1, .max_coast_s = 0.5});
  const std::uint64_t id = step(book, 0.0, {seen({0.0, 0.0})}).at(0).id;
  step(book, 0.25, {});
  ASSERT_NE(trackWithId(book, id), nullptr);
  step(book, 0.5, {});  // unseen for exactly max_coast_s: kept
  ASSERT_NE(trackWithId(book, id), nullptr);
  step(book, 0.75, {});
  EXPECT_EQ(trackWithId(book, id), nullptr);
  EXPECT_TRUE(book.tracks().empty());
  // Whoever is seen there next is a new identity: ids are never reused.
  const auto again = step(book, 1.0, {seen({0.0, 0.0})});
  ASSERT_EQ(again.size(), 1u);
  EXPECT_GT(again[0].id, id);
}

TEST(TrackBook, ATrackSeenAgainWithinMaxCoastKeepsItsIdentity) {
  TrackBook book({.gate_m = 1.0, .hits_to_confirm = 1, .max_coast_s = 0.5});
  const std::uint64_t id = step(book, 0.0, {seen({0.0, 0.0})}).at(0).id;
  step(book, 0.25, {});
  step(book, 0.5, {});
  const auto back = step(book, 0.75, {seen({0.2, 0.0})});  // last seen at 0.0, still in the book
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, id);
  EXPECT_EQ(back[0].age_s, 0.75);
}

TEST(TrackBook, UnconfirmedCandidatesAreDeletedByTheSameRule) {
  TrackBook book({.gate_m = 1.0, .hits_to_confirm = 3, .max_coast_s = 0.25});
  step(book, 0.0, {seen({0.0, 0.0})});
  step(book, 0.5, {});
  EXPECT_TRUE(book.tracks().empty());
  // A later sighting at the same place starts over from one hit.
  step(book, 0.75, {seen({0.0, 0.0})});
  ASSERT_EQ(book.tracks().size(), 1u);
  EXPECT_EQ(book.tracks()[0].hits, 1);
}

TEST(TrackBook, StampsMustIncrease) {
  TrackBook book;
  step(book, -2.0, {seen({0.0, 0.0})});  // any finite first stamp
  EXPECT_THROW(step(book, -2.0, {}), std::invalid_argument);
  EXPECT_THROW(step(book, -3.0, {}), std::invalid_argument);
  EXPECT_THROW(step(book, std::numeric_limits<double>::quiet_NaN(), {}), std::invalid_argument);
  EXPECT_THROW(step(book, std::numeric_limits<double>::infinity(), {}), std::invalid_argument);
  // A rejected update changes nothing.
  ASSERT_EQ(book.tracks().size(), 1u);
  EXPECT_EQ(book.tracks()[0].hits, 1);
  EXPECT_NO_THROW(step(book, -1.9, {seen({0.0, 0.0})}));
  EXPECT_EQ(book.tracks()[0].hits, 2);
}

TEST(TrackBook, AFirstStampThatIsNotFiniteIsRejected) {
  TrackBook book;
  EXPECT_THROW(step(book, std::numeric_limits<double>::quiet_NaN(), {seen({0.0, 0.0})}), std::invalid_argument);
  EXPECT_TRUE(book.tracks().empty());
}

TEST(TrackBook, RejectsParametersThatCannotWork) {
  EXPECT_THROW(TrackBook({.gate_m = 0.0}), std::invalid_argument);
  EXPECT_THROW(TrackBook({.gate_m = std::nan("")}), std::invalid_argument);
  EXPECT_THROW(TrackBook({.gate_m = 1.0, .hits_to_confirm = 0}), std::invalid_argument);
  EXPECT_THROW(TrackBook({.gate_m = 1.0, .hits_to_confirm = 1, .max_coast_s = -0.1}), std::invalid_argument);
  EXPECT_NO_THROW(TrackBook({.gate_m = 1.0, .hits_to_confirm = 1, .max_coast_s = 0.0}));
}

TEST(TrackBook, TheSameInputsGiveTheSameIdentities) {
  auto run = [] {
    TrackBook book({.gate_m = 0.8, .hits_to_confirm = 2, .max_coast_s = 0.3});
    std::vector<std::uint64_t> ids;
    for (int k = 0; k < 40; ++k) {
      std::vector<TrackObservation> obs;
      for (int p = 0; p < 5; ++p)
        if ((k + p) % 7 != 0) obs.push_back(seen({0.7 * p + 0.05 * k, std::sin(0.3 * k + p)}, {0.5, 0.0}));
      for (const TrackEstimate& e : book.update(0.1 * (k + 1), obs)) ids.push_back(e.id);
    }
    return ids;
  };
  const auto first = run();
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first, run());
}

}  // namespace
}  // namespace intent::tracking
