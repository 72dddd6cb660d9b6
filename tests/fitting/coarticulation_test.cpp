// tests/fitting/coarticulation_test.cpp: known answers of the Cohen-Massaro dominance blend.
#include "fitting/coarticulation.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "schema/error.h"

namespace prosodb::fitting {
namespace {

constexpr std::size_t kJaw = 0;  // OPEN_JAW
constexpr std::size_t kOrb = 3;  // ORB_ORIS

Viseme viseme(double jaw, double orb, double alpha, double theta) {
    Viseme v;
    v.target[kJaw] = jaw;
    v.target[kOrb] = orb;
    v.dominance.fill(Dominance{alpha, theta, theta, 1.0});
    return v;
}

// A small table: an open vowel, a rounded glide, a bilabial, rest at a non-zero jaw.
VisemeTable table() {
    VisemeTable t;
    t.rest = viseme(0.02, 0.0, 1.0, 15.0);
    t.phonemes["AA"] = viseme(0.4, 0.0, 1.0, 20.0);
    t.phonemes["W"] = viseme(0.05, 0.8, 1.0, 20.0);
    t.phonemes["B"] = viseme(0.0, 0.1, 6.0, 30.0);
    t.silenceLabels = {"sil"};
    t.stressScale = {0.8, 1.2, 1.0};
    t.conditionScale = {{"normal", 1.0}, {"loud", 1.25}};
    return t;
}

PhoneSegment seg(const std::string& label, double start, double end, int stress = -1) {
    PhoneSegment s;
    s.label = label;
    s.start = start;
    s.end = end;
    s.stress = stress;
    return s;
}

// The value of one parameter at the frame nearest to t.
double at(const Trajectory& tr, double t, std::size_t p) {
    const auto f = static_cast<std::size_t>(std::lround((t - tr.startTime) * tr.frameRate));
    return tr.values.at(f)[p];
}

TEST(CoarticulationTest, ALongSegmentReachesItsTargetWithinAThousandth) {
    const Coarticulation model(table());
    const auto tr =
        model.trajectory({seg("sil", 0, 0.5), seg("AA", 0.5, 1.5), seg("sil", 1.5, 2.0)});
    EXPECT_NEAR(at(tr, 1.0, kJaw), 0.4, 1e-3);
    EXPECT_NEAR(at(tr, 1.0, kOrb), 0.0, 1e-3);
}

TEST(CoarticulationTest, TheFrameCountCoversTheSpanAtTheFrameRate) {
    const Coarticulation model(table());
    CoarticulationOptions o;
    o.frameRate = 100;
    const auto tr = model.trajectory({seg("sil", 0.25, 0.75), seg("AA", 0.75, 1.25)}, o);
    EXPECT_EQ(tr.values.size(), 101u);
    EXPECT_DOUBLE_EQ(tr.startTime, 0.25);
    EXPECT_DOUBLE_EQ(tr.time(100), 1.25);
}

TEST(CoarticulationTest, BetweenTwoSegmentsTheValueIsTheDominanceWeightedBlend) {
    VisemeTable t = table();
    t.phonemes["AA"].dominance.fill(Dominance{2.0, 10.0, 10.0, 1.0});
    t.phonemes["W"].dominance.fill(Dominance{1.0, 25.0, 25.0, 1.0});
    const Coarticulation model(t);
    const std::vector<PhoneSegment> segments{seg("AA", 0.0, 0.2), seg("W", 0.2, 0.3)};
    const auto targets = model.scaledTargets(segments, 1.0);
    for (double time : {0.1, 0.17, 0.2, 0.23, 0.29}) {
        const double d1 = 2.0 * std::exp(-10.0 * std::abs(time - 0.1));
        const double d2 = 1.0 * std::exp(-25.0 * std::abs(time - 0.25));
        const RigParameters v = model.valueAt(segments, targets, time);
        EXPECT_NEAR(v[kJaw], (d1 * 0.4 + d2 * 0.05) / (d1 + d2), 1e-12) << time;
        EXPECT_NEAR(v[kOrb], (d1 * 0.0 + d2 * 0.8) / (d1 + d2), 1e-12) << time;
    }
}

TEST(CoarticulationTest, AnticipationAndCarryOverUseTheirOwnRates) {
    VisemeTable t = table();
    t.phonemes["W"].dominance.fill(Dominance{1.0, 5.0, 40.0, 1.0});
    const Coarticulation model(t);
    const std::vector<PhoneSegment> segments{seg("AA", 0.0, 0.2), seg("W", 0.2, 0.3),
                                             seg("AA", 0.3, 0.5)};
    const auto targets = model.scaledTargets(segments, 1.0);
    // 0.1 s before and after the glide's centre: rounding is anticipated far more than it lingers.
    const double before = model.valueAt(segments, targets, 0.15)[kOrb];
    const double after = model.valueAt(segments, targets, 0.35)[kOrb];
    const double dW = std::exp(-5.0 * 0.1), dA = std::exp(-20.0 * 0.05),
                 dA2 = std::exp(-20.0 * 0.25);
    EXPECT_NEAR(before, 0.8 * dW / (dW + dA + dA2), 1e-12);
    EXPECT_LT(after, before / 5);
}

TEST(CoarticulationTest, AShortSegmentBetweenTwoOthersUndershootsItsTarget) {
    const Coarticulation model(table());
    const auto peak = [&](double duration) {
        const auto tr = model.trajectory({seg("AA", 0, 0.12), seg("W", 0.12, 0.12 + duration),
                                          seg("AA", 0.12 + duration, 0.24 + duration)});
        return at(tr, 0.12 + duration / 2, kOrb);
    };
    // With equal alphas and θ = 20/s the neighbours' centres 80 ms away weigh e^−1.6 each: a
    // 40 ms glide reaches 1 / (1 + 2 e^−1.6) = 71% of its target.
    const double longPeak = peak(0.4), mid = peak(0.1), shortPeak = peak(0.04);
    EXPECT_GT(longPeak, 0.95 * 0.8);
    EXPECT_LT(shortPeak, 0.75 * 0.8);
    EXPECT_LT(shortPeak, mid);
    EXPECT_LT(mid, longPeak);
}

TEST(CoarticulationTest, ABilabialWithHighDominanceClosesTheJawBetweenOpenVowels) {
    const Coarticulation model(table());
    const auto tr =
        model.trajectory({seg("AA", 0, 0.15), seg("B", 0.15, 0.22), seg("AA", 0.22, 0.37)});
    EXPECT_LT(at(tr, 0.185, kJaw), 0.1 * 0.4);
}

TEST(CoarticulationTest, StressScalesTheDeviationFromRestByItsFactor) {
    const Coarticulation model(table());
    const auto targets = model.scaledTargets(
        {seg("AA", 0, 1, 0), seg("AA", 1, 2, 1), seg("AA", 2, 3, 2), seg("AA", 3, 4)}, 1.0);
    const double rest = 0.02, deviation = 0.4 - rest;
    EXPECT_NEAR(targets[0][kJaw], rest + 0.8 * deviation, 1e-15);
    EXPECT_NEAR(targets[1][kJaw], rest + 1.2 * deviation, 1e-15);
    EXPECT_NEAR(targets[2][kJaw], rest + 1.0 * deviation, 1e-15);
    EXPECT_NEAR(targets[3][kJaw], 0.4, 1e-15);
}

TEST(CoarticulationTest, StressedAndUnstressedPeaksDifferByTheRatioOfTheirFactors) {
    const Coarticulation model(table());
    const auto peak = [&](int stress) {
        const auto tr = model.trajectory(
            {seg("sil", 0, 0.5), seg("AA", 0.5, 1.1, stress), seg("sil", 1.1, 1.6)});
        return at(tr, 0.8, kJaw) - 0.02;
    };
    EXPECT_NEAR(peak(1) / peak(0), 1.2 / 0.8, 1e-3);
}

TEST(CoarticulationTest, TheConditionScaleMultipliesTheStressFactor) {
    const Coarticulation model(table());
    const auto loud = model.scaledTargets({seg("AA", 0, 1, 1)}, 1.25);
    EXPECT_NEAR(loud[0][kJaw], 0.02 + 1.25 * 1.2 * 0.38, 1e-15);
    const auto silence = model.scaledTargets({seg("sil", 0, 1)}, 1.25);
    EXPECT_NEAR(silence[0][kJaw], 0.02, 1e-15);
}

TEST(CoarticulationTest, TheSameInputsGiveIdenticalTrajectories) {
    const Coarticulation a(table()), b(table());
    const std::vector<PhoneSegment> s{seg("sil", 0, 0.3),      seg("W", 0.3, 0.37),
                                      seg("AA", 0.37, 0.5, 1), seg("B", 0.5, 0.56),
                                      seg("AA", 0.56, 0.7, 0), seg("sil", 0.7, 1.0)};
    const auto x = a.trajectory(s), y = b.trajectory(s), z = a.trajectory(s);
    ASSERT_EQ(x.values.size(), y.values.size());
    for (std::size_t f = 0; f < x.values.size(); ++f) {
        EXPECT_EQ(x.values[f], y.values[f]) << f;
        EXPECT_EQ(x.values[f], z.values[f]) << f;
    }
}

TEST(CoarticulationTest, ALongSilenceStaysFiniteAtRest) {
    const Coarticulation model(table());
    const auto tr = model.trajectory(
        {seg("AA", 0, 0.2), seg("sil", 0.2, 200.2), seg("AA", 200.2, 200.4)}, {10.0, 1.0});
    for (const auto& v : tr.values) ASSERT_TRUE(std::isfinite(v[kJaw]));
    EXPECT_NEAR(at(tr, 100.2, kJaw), 0.02, 1e-12);
}

TEST(CoarticulationTest, AGapLabelledEmptyIsRest) {
    const Coarticulation model(table());
    EXPECT_EQ(model.find(""), &model.table().rest);
    EXPECT_EQ(model.find("sil"), &model.table().rest);
    EXPECT_EQ(model.find("ZZ"), nullptr);
}

TEST(CoarticulationTest, AnUnknownPhonemeIsRefusedNamingTheSegment) {
    const Coarticulation model(table());
    try {
        model.trajectory({seg("AA", 0, 0.2), seg("ZZ", 0.2, 0.3)});
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
        EXPECT_NE(std::string(e.what()).find("segment 2 \"ZZ\""), std::string::npos) << e.what();
    }
}

TEST(CoarticulationTest, OverlappingSegmentsAreRefused) {
    const Coarticulation model(table());
    EXPECT_THROW(model.trajectory({seg("AA", 0, 0.2), seg("W", 0.1, 0.3)}), schema::Error);
    EXPECT_THROW(model.trajectory({seg("AA", 0.2, 0.2)}), schema::Error);
}

TEST(CoarticulationTest, ANonPositiveAlphaIsRefusedNamingThePhonemeAndParameter) {
    VisemeTable t = table();
    t.phonemes["W"].dominance[kOrb].alpha = 0;
    try {
        Coarticulation model(t);
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_NE(std::string(e.what()).find("W ORB_ORIS"), std::string::npos) << e.what();
    }
}

TEST(CoarticulationTest, StressDigitsAreSplitFromArpabetLabels) {
    EXPECT_EQ(phoneSegment("AH1", 0, 1).label, "AH");
    EXPECT_EQ(phoneSegment("AH1", 0, 1).stress, 1);
    EXPECT_EQ(phoneSegment(" IY0 ", 0, 1).label, "IY");
    EXPECT_EQ(phoneSegment(" IY0 ", 0, 1).stress, 0);
    EXPECT_EQ(phoneSegment("B", 0, 1).stress, -1);
    EXPECT_EQ(phoneSegment("2", 0, 1).label, "2");
    EXPECT_EQ(phoneSegment("2", 0, 1).stress, -1);
}

}  // namespace
}  // namespace prosodb::fitting
