// tests/studio/models/face_frame_test.cpp: the face at a time, checked against the stored take, the
// stored fit and the rig.
#include "app/studio/models/face_frame.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "app/analysis/fitted_rig.h"
#include "db/corpus.h"
#include "db/fit_store.h"
#include "db/take_store.h"
#include "tests/studio/face_corpus.h"

namespace prosodb::studio {
namespace {

class FaceFrameTest : public ::testing::Test {
protected:
    void SetUp() override {
        corpus = std::make_unique<db::Corpus>(
            db::Corpus::open(testing::faceCorpus().file, db::OpenMode::kReadOnly));
        frames = FaceFrames::load(*corpus, testing::faceCorpus().talk);
        take = corpus->takes().get(testing::faceCorpus().alignedTake);
        fit = corpus->fits().get(testing::faceCorpus().fitId);
    }

    // The time of frame f on the bundle's clock, shifted by `fraction` of a frame.
    double timeOf(std::int64_t f, double fraction = 0.0) const {
        return take.audioOffset + (static_cast<double>(f) + fraction) / take.frameRate;
    }

    std::size_t takeIndex(const std::string& name) const {
        return static_cast<std::size_t>(
            std::find(take.markerNames.begin(), take.markerNames.end(), name) -
            take.markerNames.begin());
    }

    std::unique_ptr<db::Corpus> corpus;
    FaceFrames frames;
    schema::MocapTake take;
    schema::Fit fit;
};

TEST_F(FaceFrameTest, ABundleWithAFitShowsTheFittedTakeAndItsFit) {
    EXPECT_TRUE(frames.hasTake());
    EXPECT_TRUE(frames.hasFit());
    EXPECT_TRUE(frames.status().empty()) << frames.status();
    EXPECT_EQ(frames.frames(), take.frames);
    EXPECT_DOUBLE_EQ(frames.frameRate(), 30.0);
    EXPECT_NE(frames.takeDescription().find(take.name), std::string::npos)
        << frames.takeDescription();
    EXPECT_NE(frames.fitDescription().find("lm"), std::string::npos) << frames.fitDescription();
    EXPECT_EQ(frames.markerNames().size(),
              75u);  // The rig's markers; the take's 4 object markers are not the face.
}

TEST_F(FaceFrameTest, TheMarkersAtATimeAreTheStoredFramesWithinHalfAFrame) {
    // Without a fit the take's markers are shown as stored (with one, see the head-pose test).
    const FaceFrames shown = FaceFrames::load(*corpus, testing::faceCorpus().aligned);
    const schema::MocapTake stored = corpus->takes().get(testing::faceCorpus().unfittedTake);
    const std::int64_t f = stored.frames / 2;
    for (double fraction : {-0.45, 0.0, 0.45}) {
        const FaceFrame frame =
            shown.at(stored.audioOffset + (static_cast<double>(f) + fraction) / stored.frameRate);
        ASSERT_EQ(frame.frame, f) << fraction;
        EXPECT_NEAR(frame.time, stored.audioOffset + static_cast<double>(f) / stored.frameRate,
                    1e-12);
        for (std::size_t m = 0; m < shown.markerNames().size(); ++m) {
            const auto k = static_cast<std::size_t>(std::find(stored.markerNames.begin(),
                                                              stored.markerNames.end(),
                                                              shown.markerNames()[m]) -
                                                    stored.markerNames.begin());
            ASSERT_LT(k, stored.markerCount()) << shown.markerNames()[m];
            const std::size_t sample = static_cast<std::size_t>(f) * stored.markerCount() + k;
            ASSERT_EQ(frame.measuredValid[m], stored.valid[sample]) << shown.markerNames()[m];
            for (std::size_t a = 0; a < 3; ++a)
                EXPECT_EQ(frame.measured[m][a],
                          static_cast<double>(stored.positions[sample * 3 + a]))
                    << shown.markerNames()[m];
        }
    }
}

TEST_F(FaceFrameTest, TheVirtualMarkersAreTheRigsRenderingOfThatFramesParameters) {
    const analysis::FittedRig rig = analysis::loadFittedRig(*corpus, fit.rigId);
    for (std::int64_t f : {std::int64_t{0}, take.frames / 3, take.frames - 1}) {
        fitting::RigParameters k{};
        for (int j = 0; j < fitting::kRigParameters; ++j)
            k[static_cast<std::size_t>(j)] = fit.values[static_cast<std::size_t>(f * 19 + j)];
        Eigen::VectorXd expected;
        rig.rig.evaluate(k, expected);
        const FaceFrame frame = frames.frame(f);
        ASSERT_TRUE(frame.hasFitted()) << f;
        ASSERT_EQ(frame.fitted.size(), rig.rig.markerCount());
        ASSERT_TRUE(frame.parameters.has_value());
        EXPECT_EQ(*frame.parameters, k) << f;
        for (std::size_t m = 0; m < frame.fitted.size(); ++m) {
            for (std::size_t a = 0; a < 3; ++a)
                EXPECT_EQ(frame.fitted[m][a], expected[static_cast<Eigen::Index>(3 * m + a)]) << f;
        }
    }
}

TEST_F(FaceFrameTest, WithTheHeadPoseRefitTheMarkersAreShownAsTheSolverMatchedThem) {
    // lm fitted a head-pose correction per frame; the measured markers come back with it undone,
    // so the error drawn is the solver's, and they are no longer the take's stored positions.
    EXPECT_TRUE(frames.headPoseCorrected());
    double moved = 0.0;
    for (std::int64_t f = 0; f < take.frames; f += 5) {
        const FaceFrame frame = frames.frame(f);
        const double stored = fit.errors[static_cast<std::size_t>(f * fit.stages + fit.stages - 1)];
        EXPECT_DOUBLE_EQ(frame.storedErrorMm, stored) << f;
        EXPECT_NEAR(frame.rmsErrorMm, stored, 1e-6) << f;
        const std::size_t sample =
            static_cast<std::size_t>(f) * take.markerCount() + takeIndex(frames.markerNames()[0]);
        moved = std::max(moved, std::abs(frame.measured[0][0] -
                                         static_cast<double>(take.positions[sample * 3])));
    }
    EXPECT_GT(moved, 1e-3);
}

TEST_F(FaceFrameTest, AMarkerUnseenInAFrameIsMarkedSoAndLeftOutOfTheError) {
    // The synthesiser's dropouts are left as gaps by align (no --fill-gaps).
    std::int64_t frame = -1;
    std::size_t marker = 0;
    for (std::size_t m = 0; m < frames.markerNames().size() && frame < 0; ++m) {
        const std::size_t k = takeIndex(frames.markerNames()[m]);
        for (std::int64_t f = 0; f < take.frames; ++f) {
            if (!take.valid[static_cast<std::size_t>(f) * take.markerCount() + k]) {
                frame = f;
                marker = m;
                break;
            }
        }
    }
    ASSERT_GE(frame, 0) << "the synthetic take has no dropout";
    const FaceFrame shown = frames.frame(frame);
    EXPECT_EQ(shown.measuredValid[marker], 0);
    EXPECT_NE(shown.maxErrorMarker, marker);
    const auto seen =
        std::count(shown.measuredValid.begin(), shown.measuredValid.end(), std::uint8_t{1});
    EXPECT_LT(seen, static_cast<long>(shown.measured.size()));
}

TEST_F(FaceFrameTest, MovingTheTimeChangesTheFrameAndTheLips) {
    // Rest at 0.15 s, the open AA at 0.48 s.
    const FaceFrame rest = frames.at(0.15);
    const FaceFrame open = frames.at(0.48);
    ASSERT_TRUE(rest.valid());
    ASSERT_TRUE(open.valid());
    EXPECT_EQ(rest.frame, *frames.frameAt(0.15));
    EXPECT_GT(open.frame, rest.frame);
    const auto mll = static_cast<std::size_t>(
        std::find(frames.markerNames().begin(), frames.markerNames().end(), "sk:MLL") -
        frames.markerNames().begin());
    // The jaw drops the lower lip by millimetres in the vowel.
    EXPECT_LT(open.fitted[mll][1], rest.fitted[mll][1] - 3.0);
}

TEST_F(FaceFrameTest, TimesBeyondHalfAFrameOutsideTheTakeHaveNoFrame) {
    EXPECT_EQ(frames.frameAt(timeOf(0, -0.4)), 0);
    EXPECT_EQ(frames.frameAt(timeOf(take.frames - 1, 0.4)), take.frames - 1);
    EXPECT_FALSE(frames.frameAt(timeOf(0, -0.6)).has_value());
    EXPECT_FALSE(frames.frameAt(timeOf(take.frames - 1, 0.6)).has_value());
    EXPECT_FALSE(frames.at(timeOf(take.frames + 10)).valid());
    EXPECT_FALSE(frames.frame(take.frames).valid());
}

TEST_F(FaceFrameTest, TheMouthOutlineIsTheTwelveLipMarkersInOrder) {
    ASSERT_EQ(frames.mouthOutline().size(), 12u);
    for (std::size_t i = 0; i < 12; ++i)
        EXPECT_EQ(frames.markerNames()[frames.mouthOutline()[i]], mouthOutlineMarkers()[i]);
    // Around the mouth: the upper lip's markers above the corners, the lower lip's below.
    const FaceFrame rest = frames.at(0.1);
    const auto y = [&](std::size_t i) { return rest.fitted[frames.mouthOutline()[i]][1]; };
    for (std::size_t i = 1; i < 6; ++i) EXPECT_GT(y(i), y(0)) << mouthOutlineMarkers()[i];
    for (std::size_t i = 7; i < 12; ++i) EXPECT_LT(y(i), y(0)) << mouthOutlineMarkers()[i];
}

TEST_F(FaceFrameTest, TheBoxesHoldTheFaceAndTheMouthWithinIt) {
    const FaceBox& face = frames.faceBox();
    const FaceBox& mouth = frames.mouthBox();
    for (std::size_t a = 0; a < 3; ++a) {
        EXPECT_LT(face.low[a], face.high[a]);
        EXPECT_LT(mouth.high[a] - mouth.low[a], face.high[a] - face.low[a]);
    }
    const FaceFrame open = frames.at(0.48);
    for (std::size_t i : frames.mouthOutline()) {
        if (!open.measuredValid[i]) continue;
        for (std::size_t a = 0; a < 3; ++a) {
            EXPECT_GE(open.measured[i][a], mouth.low[a] + 10.0 - 1e-9);
            EXPECT_LE(open.measured[i][a], mouth.high[a] - 10.0 + 1e-9);
        }
    }
}

TEST_F(FaceFrameTest, ABundleWithoutAFitShowsItsHeadAlignedTakeAlone) {
    const FaceFrames alone = FaceFrames::load(*corpus, testing::faceCorpus().aligned);
    EXPECT_TRUE(alone.hasTake());
    EXPECT_FALSE(alone.hasFit());
    EXPECT_NE(alone.status().find("no fit"), std::string::npos) << alone.status();
    EXPECT_NE(alone.takeDescription().find("head-aligned"), std::string::npos)
        << alone.takeDescription();
    EXPECT_EQ(alone.markerNames().size(), 79u);  // The take's own markers, object included.
    const FaceFrame frame = alone.at(0.48);
    ASSERT_TRUE(frame.valid());
    EXPECT_FALSE(frame.hasFitted());
    EXPECT_TRUE(std::isnan(frame.rmsErrorMm));
    EXPECT_EQ(alone.mouthOutline().size(), 12u);
}

TEST_F(FaceFrameTest, ABundleWithoutATakeSaysSo) {
    const FaceFrames none = FaceFrames::load(*corpus, testing::faceCorpus().silent);
    EXPECT_FALSE(none.hasTake());
    EXPECT_FALSE(none.hasFit());
    EXPECT_NE(none.status().find("no motion capture"), std::string::npos) << none.status();
    EXPECT_FALSE(none.at(0.1).valid());
    EXPECT_FALSE(FaceFrames().hasTake());
}

}  // namespace
}  // namespace prosodb::studio
