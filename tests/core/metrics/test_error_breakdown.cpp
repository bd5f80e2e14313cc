#include "metrics/error_breakdown.h"

#include <gtest/gtest.h>

namespace intent::metrics {
namespace {

// The annotated view sees x 0..10; a second camera sees x 5..20 (both y -10..10).
const std::vector<std::vector<Vec2>> kFootprints{{{0, -10}, {10, -10}, {10, 10}, {0, 10}},
                                                 {{5, -10}, {20, -10}, {20, 10}, {5, 10}}};

TEST(ErrorBreakdown, NamesEachFalsePositiveAndMissByWhereItIs) {
  // Truth 1 at (2, 0) is tracked (hypothesis 10) and has a duplicate 1.5 m away (11); truth 2 at
  // (8, 0) has its track 1.5 m off (12: a FP and a FN); a ghost (13) stands at (2, 8), far from
  // everyone; 14 walks beyond the annotated view (15, 0); truth 3 at (6, -8) has nobody near.
  const std::vector<Frame> frames{{1,
                                   {{1, {2, 0}}, {2, {8, 0}}, {3, {6, -8}}},
                                   {{10, {2.1, 0}}, {11, {2, 1.5}}, {12, {8, 1.5}}, {13, {2, 8}}, {14, {15, 0}}}}};
  std::vector<FrameMatching> matching;
  const ClearMotResult r = evaluateClearMot(frames, {}, &matching);
  ASSERT_EQ(r.false_positives, 4u);
  ASSERT_EQ(r.false_negatives, 2u);
  const ErrorBreakdown b = breakDownErrors(frames, matching, kFootprints);
  EXPECT_EQ(b.fp_unannotated_span.total, 0u);
  EXPECT_EQ(b.fp_duplicate.total, 1u);
  EXPECT_EQ(b.fp_displaced.total, 1u);
  EXPECT_EQ(b.fp_far.total, 1u);
  EXPECT_EQ(b.fp_outside_annotated.total, 1u);
  EXPECT_EQ(b.fn_displaced.total, 1u);
  EXPECT_EQ(b.fn_missed.total, 1u);
  // By the number of cameras that see the place: 12 and truth 2 are at x 8 (both views), the
  // rest of the inside ones in the annotated view only, 14 in the second only.
  EXPECT_EQ(b.fp_displaced.by_views, (std::vector<std::size_t>{0, 0, 1}));
  EXPECT_EQ(b.fp_duplicate.by_views, (std::vector<std::size_t>{0, 1, 0}));
  EXPECT_EQ(b.fp_outside_annotated.by_views, (std::vector<std::size_t>{0, 1, 0}));
  EXPECT_EQ(b.fn_displaced.by_views, (std::vector<std::size_t>{0, 0, 1}));
  EXPECT_EQ(b.fn_missed.by_views, (std::vector<std::size_t>{0, 0, 1}));
}

TEST(ErrorBreakdown, ATrackFollowingSomebodyBeforeOrAfterTheirAnnotationIsNamedSo) {
  // Hypothesis 10 follows truth 1 in frames 2 and 3; truth 1 is annotated only then. Its frames
  // 1 and 4 are false positives on an annotated person's track, outside the annotation. The
  // ghost 11 in frame 4 at the same distance is not.
  const std::vector<Frame> frames{{1, {}, {{10, {1, 0}}}},
                                  {2, {{1, {2, 0}}}, {{10, {2, 0}}}},
                                  {3, {{1, {3, 0}}}, {{10, {3, 0}}}},
                                  {4, {}, {{10, {4, 0}}, {11, {4, 5}}}}};
  std::vector<FrameMatching> matching;
  ASSERT_EQ(evaluateClearMot(frames, {}, &matching).false_positives, 3u);
  const ErrorBreakdown b = breakDownErrors(frames, matching, kFootprints);
  EXPECT_EQ(b.fp_unannotated_span.total, 2u);
  EXPECT_EQ(b.fp_far.total, 1u);
  EXPECT_EQ(b.fp_unannotated_span.by_views, (std::vector<std::size_t>{0, 2, 0}));
}

TEST(ErrorBreakdown, RefusesAMatchingThatDoesNotFit) {
  const std::vector<Frame> frames{{1, {{1, {2, 0}}}, {}}};
  EXPECT_THROW(breakDownErrors(frames, {}, kFootprints), std::invalid_argument);
  EXPECT_THROW(breakDownErrors(frames, {{{-1, -1}}}, kFootprints), std::invalid_argument);
  EXPECT_THROW(breakDownErrors(frames, {{{-1}}}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace intent::metrics
