// tests/dsp/speaker_adaptation_test.cpp: known answers of the speaker adaptation: frames drawn
// from a model's Gaussians and moved by a known affine map give back that map in the adapted
// means; MAP's weighted mean; the likelihood rises; the error paths.
#include "dsp/speaker_adaptation.h"

#include <array>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "schema/error.h"

namespace prosodb::dsp {
namespace {

// Two CI phones, A (speech) and SIL (filler), three senones each, one codebook each of four
// 2-D unit-variance Gaussians 8 apart, equal weights.
schema::AcousticModel adaptModel() {
    schema::AcousticModel m;
    m.phones = {"A", "SIL"};
    m.filler = {false, true};
    m.silence = 1;
    m.senones = m.ciSenones = 6;
    for (int p = 0; p < 2; ++p) {
        schema::ModelPhone phone;
        phone.base = p;
        phone.senoneSequence = p;
        m.modelPhones.push_back(phone);
        m.senoneSequences.push_back({3 * p, 3 * p + 1, 3 * p + 2});
        for (int s = 0; s < 3; ++s) m.senoneCodebook.push_back(p);
    }
    auto& g = m.gaussians;
    g.codebooks = 2;
    g.densities = 4;
    g.streamLengths = {2};
    g.means = {-4, -4, 4, -4, -4, 4, 4, 4,   // A
               -2, 0,  6, 0,  -2, 8, 6, 8};  // SIL
    g.halfPrecisions.assign(16, 0.5f);
    g.logNormalisers.assign(8, static_cast<float>(-std::log(2.0 * M_PI)));
    m.logMixtureWeights.assign(6 * 4, static_cast<float>(std::log(0.25)));
    return m;
}

struct Affine {
    std::array<double, 4> a;  // Row-major 2 × 2.
    std::array<double, 2> b;
    std::array<double, 2> apply(double x, double y) const {
        return {a[0] * x + a[1] * y + b[0], a[2] * x + a[3] * y + b[1]};
    }
};

// `speech` frames of senones 0-2 then `silence` of senones 3-5, each from a random Gaussian of
// its codebook with unit noise, moved by the class's map.
AdaptationFrames drawFrames(const schema::AcousticModel& m,
                            FeatureMatrix& features,
                            int speech,
                            int silence,
                            const Affine& speechMap,
                            const Affine& silenceMap) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> density(0, 3), state(0, 2);
    std::normal_distribution<double> noise(0.0, 1.0);
    AdaptationFrames out;
    features = {};
    features.dims = 2;
    features.step = 0.01;
    for (int t = 0; t < speech + silence; ++t) {
        const int cb = t < speech ? 0 : 1;
        const int d = density(rng);
        const float* mean = m.gaussians.means.data() + (cb * 4 + d) * 2;
        const double x = mean[0] + noise(rng), y = mean[1] + noise(rng);
        const auto moved = (cb == 0 ? speechMap : silenceMap).apply(x, y);
        features.values.push_back(static_cast<float>(moved[0]));
        features.values.push_back(static_cast<float>(moved[1]));
        out.senones.push_back(3 * cb + state(rng));
    }
    features.frames = speech + silence;
    out.features = &features;
    return out;
}

// The largest distance of an adapted mean from the map of the model's mean.
double worstMeanError(const schema::AcousticModel& m,
                      const SpeakerAdaptation& adapted,
                      const Affine& speechMap,
                      const Affine& silenceMap) {
    double worst = 0.0;
    for (int k = 0; k < 8; ++k) {
        const auto expected = (k < 4 ? speechMap : silenceMap)
                                  .apply(m.gaussians.means[k * 2], m.gaussians.means[k * 2 + 1]);
        worst = std::max({worst, std::fabs(adapted.means[k * 2] - expected[0]),
                          std::fabs(adapted.means[k * 2 + 1] - expected[1])});
    }
    return worst;
}

const Affine kSpeechMap{{1.15, 0.2, -0.1, 0.9}, {0.8, -0.5}};
const Affine kSilenceMap{{1.0, 0.0, 0.0, 1.0}, {1.5, 1.0}};

TEST(SpeakerAdaptationTest, MllrRecoversAKnownAffineMapOfTheFeaturesPerClass) {
    const auto m = adaptModel();
    FeatureMatrix f;
    const std::vector<AdaptationFrames> data = {
        drawFrames(m, f, 3000, 1000, kSpeechMap, kSilenceMap)};
    // The first estimate's posteriors come from the unadapted means; two more passes (EM) use
    // the adapted ones.
    SpeakerAdaptation adapted = adaptSpeaker(m, data);
    for (int pass = 0; pass < 2; ++pass) adapted = adaptSpeaker(m, data, {}, &adapted);
    ASSERT_EQ(adapted.means.size(), m.gaussians.means.size());
    EXPECT_EQ(adapted.frames, 4000);
    // 3000 and 1000 unit-variance frames: the map's standard error is a few hundredths.
    EXPECT_LT(worstMeanError(m, adapted, kSpeechMap, kSilenceMap), 0.12);
}

TEST(SpeakerAdaptationTest, OneSharedTransformWhenTheSilenceHasTooFewFrames) {
    const auto m = adaptModel();
    FeatureMatrix f;
    const std::vector<AdaptationFrames> data = {drawFrames(m, f, 3000, 50, kSpeechMap, kSpeechMap)};
    AdaptationSettings settings;
    settings.minTransformFrames = 100;
    SpeakerAdaptation adapted = adaptSpeaker(m, data, settings);
    for (int pass = 0; pass < 2; ++pass) adapted = adaptSpeaker(m, data, settings, &adapted);
    // The silence's Gaussians follow the speech's map although 50 frames alone could not fix it.
    EXPECT_LT(worstMeanError(m, adapted, kSpeechMap, kSpeechMap), 0.12);
}

TEST(SpeakerAdaptationTest, AdaptationRaisesTheLikelihoodOfTheDataItCameFrom) {
    const auto m = adaptModel();
    FeatureMatrix f;
    const std::vector<AdaptationFrames> data = {
        drawFrames(m, f, 1000, 300, kSpeechMap, kSilenceMap)};
    const double before = alignedLogLikelihood(m, data);
    const SpeakerAdaptation adapted = adaptSpeaker(m, data);
    const double after = alignedLogLikelihood(m, data, &adapted);
    EXPECT_GT(after, before + 0.1);
}

TEST(SpeakerAdaptationTest, MapMovesAMeanToTheRelevanceWeightedAverage) {
    auto m = adaptModel();
    m.gaussians.densities = 1;  // One Gaussian per codebook: every posterior is 1.
    m.gaussians.means = {0, 0, 10, 10};
    m.gaussians.halfPrecisions.assign(4, 0.5f);
    m.gaussians.logNormalisers.assign(2, static_cast<float>(-std::log(2.0 * M_PI)));
    m.logMixtureWeights.assign(6, 0.0f);
    FeatureMatrix f;
    f.dims = 2;
    f.frames = 10;
    f.step = 0.01;
    f.values.assign(20, 1.0f);  // Ten frames at (1, 1) of senone 0.
    const std::vector<AdaptationFrames> data = {{&f, std::vector<int>(10, 0)}};
    AdaptationSettings settings;
    settings.mllr = false;
    settings.mapRelevance = 15.0;
    const SpeakerAdaptation adapted = adaptSpeaker(m, data, settings);
    // (15 × 0 + 10 × 1) / (15 + 10) = 0.4; SIL saw no frames and keeps its mean.
    EXPECT_NEAR(adapted.means[0], 0.4, 1e-6);
    EXPECT_NEAR(adapted.means[1], 0.4, 1e-6);
    EXPECT_FLOAT_EQ(adapted.means[2], 10.0f);
}

TEST(SpeakerAdaptationTest, NoFramesLeaveTheModelsMeans) {
    const auto m = adaptModel();
    const SpeakerAdaptation adapted = adaptSpeaker(m, {});
    EXPECT_TRUE(adapted.means.empty());
    EXPECT_EQ(adapted.frames, 0);
}

TEST(SpeakerAdaptationTest, MismatchedFramesAreRefused) {
    const auto m = adaptModel();
    FeatureMatrix f;
    f.dims = 2;
    f.frames = 3;
    f.values.assign(6, 0.0f);
    EXPECT_THROW(adaptSpeaker(m, {{&f, {0, 1}}}), schema::Error);     // Two senones, 3 frames.
    EXPECT_THROW(adaptSpeaker(m, {{&f, {0, 1, 6}}}), schema::Error);  // No senone 6.
    EXPECT_THROW(adaptSpeaker(m, {{nullptr, {}}}), schema::Error);    // No features.
    FeatureMatrix wide = f;
    wide.dims = 3;
    wide.frames = 2;
    EXPECT_THROW(adaptSpeaker(m, {{&wide, {0, 1}}}), schema::Error);  // 3 dimensions, not 2.
    AdaptationSettings bad;
    bad.mapRelevance = -1.0;
    EXPECT_THROW(adaptSpeaker(m, {{&f, {0, 1, 2}}}, bad), schema::Error);
}

}  // namespace
}  // namespace prosodb::dsp
