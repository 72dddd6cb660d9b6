// tests/app/analysis/boundary_agreement_test.cpp: boundary errors counted on known segmentations.
#include "app/analysis/boundary_agreement.h"

#include <gtest/gtest.h>

namespace prosodb::analysis {
namespace {

TEST(BoundaryAgreementTest, ASharedBoundaryCountsOnceAndEachErrorFallsInItsTolerance) {
    // Three abutting items then one after a gap: boundaries 0, 0.1, 0.2, 0.3 (end), 0.5, 0.6.
    const std::vector<TimedSpan> ref{{0.0, 0.1}, {0.1, 0.2}, {0.2, 0.3}, {0.5, 0.6}};
    const std::vector<TimedSpan> hyp{{0.005, 0.115}, {0.115, 0.23}, {0.23, 0.36}, {0.5, 0.6}};
    const BoundaryAgreement a = compareBoundaries({ref}, {hyp});
    EXPECT_EQ(a.boundaries, 6u);
    EXPECT_EQ(a.within10ms, 3u);  // 5 ms, and the last item's two exact ones.
    EXPECT_EQ(a.within20ms, 4u);  // + 15 ms.
    EXPECT_EQ(a.within50ms, 5u);  // + 30 ms; 60 ms is outside.
    EXPECT_NEAR(a.meanAbsoluteError, (0.005 + 0.015 + 0.03 + 0.06) / 6, 1e-12);
    EXPECT_NEAR(a.share(a.within20ms), 4.0 / 6.0, 1e-12);
}

TEST(BoundaryAgreementTest, SequencesOfDifferentLengthsAreSkippedAndCounted) {
    const BoundaryAgreement a =
        compareBoundaries({{{0, 1}}, {{0, 1}, {1, 2}}}, {{{0, 1}}, {{0, 2}}});
    EXPECT_EQ(a.sequencesSkipped, 1u);
    EXPECT_EQ(a.boundaries, 2u);
    EXPECT_EQ(a.within10ms, 2u);
}

TEST(BoundaryAgreementTest, LevelSpansSkipPausesAndReadSegmentsInSeconds) {
    schema::Annotation a;
    schema::Item pau;
    pau.level = "Phonetic";
    pau.sampleStart = 0;
    pau.sampleDur = 99;
    pau.labels = {{"Phonetic", "pau"}};
    schema::Item ax = pau;
    ax.sampleStart = 100;
    ax.sampleDur = 199;
    ax.labels = {{"Phonetic", "ax"}};
    a.items = {pau, ax};
    const auto spans = levelSpans(a, "Phonetic", 1000.0, {"pau"});
    ASSERT_EQ(spans.size(), 1u);
    EXPECT_NEAR(spans[0].start, 0.1, 1e-12);
    EXPECT_NEAR(spans[0].end, 0.3, 1e-12);
}

TEST(BoundaryAgreementTest, AddingComparisonsSumsTheirCounts) {
    BoundaryAgreement a = compareBoundaries({{{0, 1}}}, {{{0.01, 1}}});
    a.add(compareBoundaries({{{0, 1}}}, {{{0.1, 1}}}));
    EXPECT_EQ(a.boundaries, 4u);
    EXPECT_EQ(a.within20ms, 3u);
}

}  // namespace
}  // namespace prosodb::analysis
