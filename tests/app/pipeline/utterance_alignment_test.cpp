// tests/app/pipeline/utterance_alignment_test.cpp: pause edges moved from the silence to the
// speech.
#include "app/pipeline/utterance_alignment.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace prosodb::pipeline {
namespace {

// 0.3 s of faint noise (-60 dB re the burst), 0.5 s of a loud noise burst, 0.3 s of faint noise.
dsp::Sound burst() {
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<double> x(17600);
    for (std::size_t i = 0; i < x.size(); ++i) {
        const bool loud = i >= 4800 && i < 12800;
        x[i] = (loud ? 0.3 : 0.0003) * n(rng);
    }
    return dsp::Sound(std::move(x), 16000.0);
}

importers::FestivalSegment segment(double end, bool pause) {
    importers::FestivalSegment s;
    s.name = pause ? "pau" : "s";
    s.end = end;
    s.syllable = pause ? -1 : 0;
    return s;
}

TEST(UtteranceAlignmentTest, PauseEdgesInTheSilenceMoveToWhereTheSpeechIs) {
    // The aligner put the speech 40 ms early and let it end 50 ms late.
    std::vector<importers::FestivalSegment> s{segment(0.26, true), segment(0.55, false),
                                              segment(0.85, false), segment(1.1, true)};
    refinePauseEdges(s, burst(), 40.0);
    EXPECT_NEAR(s[0].end, 0.30, 0.010);
    EXPECT_DOUBLE_EQ(s[1].end, 0.55);  // Between two phones: not a pause edge.
    EXPECT_NEAR(s[2].end, 0.80, 0.010);
    EXPECT_DOUBLE_EQ(s[3].end, 1.1);
}

TEST(UtteranceAlignmentTest, AnEdgeFartherThan80msFromTheSpeechStaysWhereItIs) {
    std::vector<importers::FestivalSegment> far{segment(0.10, true), segment(0.85, false),
                                                segment(1.1, true)};
    refinePauseEdges(far, burst(), 40.0);
    EXPECT_DOUBLE_EQ(far[0].end, 0.10);  // The speech starts 200 ms later: out of reach.
    EXPECT_NEAR(far[1].end, 0.80, 0.010);
}

TEST(UtteranceAlignmentTest, AlignersAreNamedHmmAndDtw) {
    EXPECT_EQ(alignerFromName("hmm"), AlignerKind::kHmm);
    EXPECT_EQ(alignerFromName("dtw"), AlignerKind::kDtw);
    EXPECT_FALSE(alignerFromName("mfa"));
    EXPECT_STREQ(alignerName(AlignerKind::kDtw), "dtw");
}

}  // namespace
}  // namespace prosodb::pipeline
