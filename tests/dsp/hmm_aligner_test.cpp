// tests/dsp/hmm_aligner_test.cpp: known answers of the HMM aligner on a hand-made model of two
// phones and silence whose Gaussians are far apart, on features built frame by frame.
#include "dsp/hmm_aligner.h"

#include <cmath>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "schema/error.h"

namespace prosodb::dsp {
namespace {

// A PTM model of phones A (mean +10), B (mean -10) and SIL (mean 0), one dimension, unit
// variance, one density, three states per phone (self-loop and next at 0.5 each).
schema::AcousticModel tinyModel() {
    schema::AcousticModel m;
    m.phones = {"A", "B", "SIL"};
    m.filler = {false, false, true};
    m.silence = 2;
    m.emittingStates = 3;
    m.senones = m.ciSenones = 9;
    for (int p = 0; p < 3; ++p) {
        schema::ModelPhone phone;
        phone.base = p;
        phone.senoneSequence = p;
        phone.transitionMatrix = 0;
        m.modelPhones.push_back(phone);
        m.senoneSequences.push_back({3 * p, 3 * p + 1, 3 * p + 2});
        for (int s = 0; s < 3; ++s) m.senoneCodebook.push_back(p);
    }
    schema::TransitionMatrix t;
    t.states = 3;
    const float h = std::log(0.5f), none = -INFINITY;
    t.logProb = {h, h, none, none, none, h, h, none, none, none, h, h};
    m.transitions = {t};
    auto& g = m.gaussians;
    g.codebooks = 3;
    g.densities = 1;
    g.streamLengths = {1};
    g.means = {10.0f, -10.0f, 0.0f};
    g.halfPrecisions = {0.5f, 0.5f, 0.5f};
    const float norm = static_cast<float>(-0.5 * std::log(2.0 * M_PI));
    g.logNormalisers = {norm, norm, norm};
    m.logMixtureWeights.assign(9, 0.0f);
    return m;
}

// Frames of the given values, each repeated `count` times, 10 ms apart from 12.8125 ms.
FeatureMatrix frames(const std::vector<std::pair<float, int>>& runs) {
    FeatureMatrix f;
    f.dims = 1;
    f.step = 0.01;
    f.firstTime = 205.0 / 16000.0;
    for (const auto& [value, count] : runs)
        for (int i = 0; i < count; ++i) f.values.push_back(value);
    f.frames = static_cast<int>(f.values.size());
    return f;
}

// Frame f's window starts at f × 10 ms (frames centred 12.8125 ms into their 25.625 ms window).
double boundaryAt(int frame) {
    return 0.01 * frame;
}

TEST(HmmAlignerTest, PutsTheBoundaryAtThePlantedFrame) {
    const auto model = tinyModel();
    const auto f = frames({{0.0f, 4}, {10.0f, 20}, {-10.0f, 25}});
    const auto a = alignHmmFeatures(model, f, 0.5, {{{"A"}}, {{"B"}}});
    ASSERT_EQ(a.segments.size(), 3u);
    EXPECT_EQ(a.segments[0].phone, "SIL");
    EXPECT_EQ(a.segments[0].word, -1);
    EXPECT_DOUBLE_EQ(a.segments[0].start, 0.0);
    EXPECT_EQ(a.segments[1].phone, "A");
    EXPECT_EQ(a.segments[1].word, 0);
    EXPECT_NEAR(a.segments[1].start, boundaryAt(4), 1e-9);
    EXPECT_EQ(a.segments[2].phone, "B");
    EXPECT_EQ(a.segments[2].word, 1);
    EXPECT_NEAR(a.segments[2].start, boundaryAt(24), 1e-9);
    EXPECT_DOUBLE_EQ(a.segments[2].end, 0.5);
    EXPECT_EQ(a.frames, 49);
    EXPECT_TRUE(std::isfinite(a.logLikelihood));
}

TEST(HmmAlignerTest, TakesASilenceBetweenWordsOnlyWhereThereIsOne) {
    const auto model = tinyModel();
    const auto with = alignHmmFeatures(model, frames({{10.0f, 10}, {0.0f, 12}, {-10.0f, 10}}), 0.32,
                                       {{{"A"}}, {{"B"}}});
    ASSERT_EQ(with.segments.size(), 3u);
    EXPECT_EQ(with.segments[1].phone, "SIL");
    EXPECT_NEAR(with.segments[1].start, boundaryAt(10), 1e-9);
    EXPECT_NEAR(with.segments[2].start, boundaryAt(22), 1e-9);
    const auto without =
        alignHmmFeatures(model, frames({{10.0f, 10}, {-10.0f, 10}}), 0.2, {{{"A"}}, {{"B"}}});
    ASSERT_EQ(without.segments.size(), 2u);
    EXPECT_EQ(without.segments[0].phone, "A");
    EXPECT_EQ(without.segments[1].phone, "B");
    HmmAlignSettings noSilence;
    noSilence.optionalSilence = false;
    const auto forced = alignHmmFeatures(model, frames({{10.0f, 10}, {0.0f, 12}, {-10.0f, 10}}),
                                         0.32, {{{"A"}}, {{"B"}}}, noSilence);
    ASSERT_EQ(forced.segments.size(), 2u);
    EXPECT_EQ(forced.segments[1].phone, "B");
}

TEST(HmmAlignerTest, ASharpBoundaryIsMoreConfidentThanABlurredOne) {
    const auto model = tinyModel();
    const auto sharp =
        alignHmmFeatures(model, frames({{10.0f, 15}, {-10.0f, 15}}), 0.3, {{{"A", "B"}}});
    std::vector<std::pair<float, int>> ramp = {{10.0f, 10}};
    for (int i = 0; i < 10; ++i) ramp.push_back({10.0f - 2.0f * static_cast<float>(i), 1});
    ramp.push_back({-10.0f, 10});
    const auto blurred = alignHmmFeatures(model, frames(ramp), 0.3, {{{"A", "B"}}});
    ASSERT_EQ(sharp.segments.size(), 2u);
    ASSERT_EQ(blurred.segments.size(), 2u);
    EXPECT_GT(sharp.segments[1].startConfidence, 0.95);
    EXPECT_LT(blurred.segments[1].startConfidence, sharp.segments[1].startConfidence);
    EXPECT_GE(blurred.segments[1].startConfidence, 0.0);
    EXPECT_DOUBLE_EQ(sharp.segments[0].startConfidence, 1.0);
}

TEST(HmmAlignerTest, AnUnknownPhoneOrAnEmptyWordIsAnInvalidArgument) {
    const auto model = tinyModel();
    const auto f = frames({{10.0f, 20}});
    try {
        alignHmmFeatures(model, f, 0.2, {{{"A"}}, {{"ZH"}}});
        FAIL();
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
        EXPECT_NE(std::string(e.what()).find("ZH"), std::string::npos) << e.what();
    }
    EXPECT_THROW(alignHmmFeatures(model, f, 0.2, {{{}}}), schema::Error);
    EXPECT_THROW(alignHmmFeatures(model, f, 0.2, {}), schema::Error);
}

TEST(HmmAlignerTest, TooFewFramesForThePhonesIsAnInvalidArgument) {
    const auto model = tinyModel();
    try {
        alignHmmFeatures(model, frames({{10.0f, 5}}), 0.05, {{{"A", "B"}}});  // Needs 6.
        FAIL();
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
        EXPECT_NE(std::string(e.what()).find("fewer"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(alignHmmFeatures(model, frames({{10.0f, 6}}), 0.06, {{{"A", "B"}}}));
}

TEST(HmmAlignerTest, ASoundAtAnotherRateIsAnInvalidArgument) {
    auto model = tinyModel();
    const Sound sound(std::vector<double>(8000, 0.0), 8000.0);
    try {
        alignHmm(model, sound, {{{"A"}}});
        FAIL();
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
    }
}

TEST(HmmAlignerTest, ANarrowBeamStillFindsThePathByLiftingIt) {
    const auto model = tinyModel();
    HmmAlignSettings narrow;
    narrow.beam = 1e-3;
    const auto f = frames({{0.0f, 4}, {10.0f, 20}, {-10.0f, 25}});
    const auto a = alignHmmFeatures(model, f, 0.5, {{{"A"}}, {{"B"}}}, narrow);
    const auto b = alignHmmFeatures(model, f, 0.5, {{{"A"}}, {{"B"}}});
    ASSERT_EQ(a.segments.size(), b.segments.size());
    EXPECT_NEAR(a.logLikelihood, b.logLikelihood, 1e-6);
}

TEST(HmmAlignerTest, FeaturesThatNoPathCanScoreDoNotConverge) {
    const auto model = tinyModel();
    auto f = frames({{10.0f, 10}, {-10.0f, 10}});
    for (int t = 8; t < 12; ++t) f.row(t)[0] = std::numeric_limits<float>::quiet_NaN();
    try {
        alignHmmFeatures(model, f, 0.2, {{{"A"}}, {{"B"}}});
        FAIL();
    } catch (const AlignmentDoesNotConverge& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
        EXPECT_NE(std::string(e.what()).find("does not converge"), std::string::npos) << e.what();
    }
}

TEST(HmmAlignerTest, EveryFrameCarriesASenoneOfItsSegmentsPhone) {
    const auto model = tinyModel();
    const auto f = frames({{0.0f, 4}, {10.0f, 20}, {-10.0f, 25}});
    const auto a = alignHmmFeatures(model, f, 0.5, {{{"A"}}, {{"B"}}});
    ASSERT_EQ(a.frameSenones.size(), 49u);
    // tinyModel's senones of phone p are 3p, 3p + 1, 3p + 2, in state order.
    const std::map<std::string, int> phone = {{"A", 0}, {"B", 1}, {"SIL", 2}};
    for (const auto& seg : a.segments) {
        int previous = -1;
        for (int t = static_cast<int>(std::lround(seg.start / 0.01));
             t < static_cast<int>(std::lround(seg.end / 0.01)) && t < 49; ++t) {
            const int s = a.frameSenones[static_cast<std::size_t>(t)];
            EXPECT_EQ(s / 3, phone.at(seg.phone)) << "frame " << t;
            EXPECT_GE(s, previous) << "frame " << t;  // Left to right.
            previous = s;
        }
    }
}

// A speaker 3 units below the model: adapting to the utterance recovers the shift (a one-row
// MLLR transform), which raises the path's likelihood by about 200 frames × 3² / 2 nats.
TEST(HmmAlignerTest, AdaptingToTheUtteranceRaisesItsPathLikelihood) {
    const auto model = tinyModel();
    const auto f = frames({{-3.0f, 30}, {7.0f, 70}, {-13.0f, 70}, {-3.0f, 30}});
    HmmAlignSettings none;
    none.adaptationPasses = 0;
    HmmAlignSettings adapted;
    adapted.adaptationPasses = 1;
    const auto a = alignHmmFeatures(model, f, 2.0, {{{"A"}}, {{"B"}}}, none);
    const auto b = alignHmmFeatures(model, f, 2.0, {{{"A"}}, {{"B"}}}, adapted);
    EXPECT_GT(b.logLikelihood, a.logLikelihood + 800.0);
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (std::size_t i = 0; i < a.segments.size(); ++i)
        EXPECT_NEAR(a.segments[i].start, b.segments[i].start, 1e-9) << i;
}

TEST(HmmAlignerTest, ASpeakersUtterancesShareOneAdaptation) {
    const auto model = tinyModel();
    const auto one = frames({{-3.0f, 30}, {7.0f, 40}, {-13.0f, 40}, {-3.0f, 10}});
    const auto two = frames({{-3.0f, 10}, {-13.0f, 40}, {7.0f, 40}, {-3.0f, 30}});
    HmmAlignSettings settings;
    settings.adaptation.minTransformFrames = 150;  // Neither utterance alone has enough.
    const std::vector<SpeakerUtterance> utterances = {{&one, 1.2, {{{"A"}}, {{"B"}}}},
                                                      {&two, 1.2, {{{"B"}}, {{"A"}}}}};
    int skipped = -1;
    const SpeakerAdaptation speaker = adaptHmmSpeaker(model, utterances, settings, &skipped);
    EXPECT_EQ(skipped, 0);
    EXPECT_EQ(speaker.frames, 240);
    ASSERT_EQ(speaker.means.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_NEAR(speaker.means[i], model.gaussians.means[i] - 3.0f, 0.05) << i;
    const auto alone = alignHmmFeatures(model, one, 1.2, utterances[0].words, settings);
    const auto together =
        alignHmmFeatures(model, one, 1.2, utterances[0].words, settings, &speaker);
    EXPECT_GT(together.logLikelihood, alone.logLikelihood + 300.0);
}

TEST(HmmAlignerTest, SpeakerAlignmentNeedsOneWordListPerSound) {
    const auto model = tinyModel();
    const std::vector<Sound> sounds = {Sound(std::vector<double>(16000, 0.0), 16000.0)};
    EXPECT_THROW(alignHmmSpeaker(model, sounds, {}), schema::Error);
}

TEST(HmmAlignerTest, AnUtteranceThatCannotBeAlignedIsLeftOutOfTheSpeakersAdaptation) {
    const auto model = tinyModel();
    const auto good = frames({{-3.0f, 30}, {7.0f, 70}, {-13.0f, 70}, {-3.0f, 30}});
    const auto tooShort = frames({{7.0f, 4}});
    const std::vector<SpeakerUtterance> utterances = {{&good, 2.0, {{{"A"}}, {{"B"}}}},
                                                      {&tooShort, 0.04, {{{"A"}}, {{"B"}}}}};
    int skipped = -1;
    const SpeakerAdaptation speaker = adaptHmmSpeaker(model, utterances, {}, &skipped);
    EXPECT_EQ(skipped, 1);
    EXPECT_EQ(speaker.frames, 200);
}

}  // namespace
}  // namespace prosodb::dsp
