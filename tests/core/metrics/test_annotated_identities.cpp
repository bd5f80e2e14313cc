#include "metrics/annotated_identities.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace intent::metrics {
namespace {

// View 1's floor in these tests: x in [0, 10]. A person walks out to x = 15 and comes back.
const std::vector<Vec2> kView{{0, -5}, {10, -5}, {10, 5}, {0, 5}};

// One truth id per stay, as PETS's annotation numbers people; the track keeps id 7 throughout.
std::vector<Frame> outAndBack(int frames_away) {
  std::vector<Frame> frames;
  std::int64_t n = 1;
  const auto add = [&](double x, std::int64_t truth_id) {
    Frame f{n++, {}, {{7, {x, 0}}}};
    if (truth_id > 0) f.truth.push_back({truth_id, {x, 0}});
    frames.push_back(f);
  };
  for (int i = 0; i < 10; ++i) add(5.0, 1);
  for (int i = 0; i < frames_away; ++i) add(15.0, 0);  // outside view 1: nobody annotated
  for (int i = 0; i < 10; ++i) add(5.0, 2);
  return frames;
}

TEST(AnnotatedIdentities, AReturnAfterLongEnoughElsewhereIsANewIdentity) {
  const auto frames = renumberStays(outAndBack(7), kView);
  EXPECT_EQ(frames.front().hypotheses[0].id, 70);
  EXPECT_EQ(frames.back().hypotheses[0].id, 71);
  EXPECT_EQ(frames[12].hypotheses[0].id, 70);  // away: still the first stay's
  // Scored plainly, one track on two annotated people costs identity; renumbered, it does not.
  EXPECT_LT(evaluateClearMot(outAndBack(7)).idf1, 0.999);
  const ClearMotResult renumbered = evaluateClearMot(frames);
  EXPECT_EQ(renumbered.id_switches, 0u);
  EXPECT_GT(renumbered.idf1, evaluateClearMot(outAndBack(7)).idf1);
}

TEST(AnnotatedIdentities, AShortExcursionKeepsTheIdentity) {
  const auto frames = renumberStays(outAndBack(6), kView);
  EXPECT_EQ(frames.front().hypotheses[0].id, frames.back().hypotheses[0].id);
}

TEST(AnnotatedIdentities, FramesWithoutTheTrackAreNotTimeAway) {
  // Not reported for 20 frames (an occlusion in view 1), then back in view 1: the same person.
  std::vector<Frame> frames;
  for (std::int64_t n = 1; n <= 40; ++n) {
    Frame f{n, {{1, {5, 0}}}, {}};
    if (n <= 10 || n > 30) f.hypotheses.push_back({7, {5, 0}});
    frames.push_back(f);
  }
  const auto renumbered = renumberStays(frames, kView);
  EXPECT_EQ(renumbered.front().hypotheses[0].id, renumbered.back().hypotheses[0].id);
}

TEST(AnnotatedIdentities, ManyStaysWidenTheStrideAndKeepIdsApart) {
  // Track 1 comes back 11 times: ids 1 * 100 + k, never colliding with track 2's.
  std::vector<Frame> frames;
  std::int64_t n = 1;
  for (int stay = 0; stay < 12; ++stay) {
    frames.push_back({n++, {}, {{1, {5, 0}}, {2, {6, 0}}}});
    for (int i = 0; i < 7; ++i) frames.push_back({n++, {}, {{1, {15, 0}}, {2, {6, 0}}}});
  }
  const auto renumbered = renumberStays(frames, kView);
  EXPECT_EQ(renumbered.back().hypotheses[0].id, 111);
  EXPECT_EQ(renumbered.back().hypotheses[1].id, 200);
}

TEST(AnnotatedIdentities, RefusesANonPositiveAbsence) {
  EXPECT_THROW(renumberStays({}, kView, {.min_frames_away = 0}), std::invalid_argument);
}

}  // namespace
}  // namespace intent::metrics
