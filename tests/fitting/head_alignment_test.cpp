// tests/fitting/head_alignment_test.cpp: head-motion removal and noise estimates on a synthetic
// take with known truth.
#include "fitting/head_alignment.h"

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "fitting/noise_estimate.h"
#include "fitting/rigid_tracker.h"
#include "schema/error.h"
#include "tests/support/mocap_synth.h"

namespace prosodb::fitting {
namespace {

// RMS per axis of (aligned − truth) over the valid face markers. The reference pose is
// the median of noisy frames, so the head frame it defines may sit a constant fraction of
// the noise away from the truth's; each marker's mean error is removed with `centred`.
double faceError(const testing::SyntheticTake& s,
                 const schema::MocapTake& aligned,
                 bool centred = false) {
    const std::size_t m = aligned.markerCount();
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t j = 7; j < 7 + s.face.size(); ++j) {
        for (std::size_t k = 0; k < 3; ++k) {
            std::vector<double> e;
            for (std::size_t f = 0; f < static_cast<std::size_t>(aligned.frames); ++f) {
                if (aligned.valid[f * m + j])
                    e.push_back(aligned.positions[(f * m + j) * 3 + k] -
                                s.headFixed[(f * m + j) * 3 + k]);
            }
            double mean = 0;
            for (double v : e) mean += v;
            mean = centred ? mean / static_cast<double>(e.size()) : 0.0;
            for (double v : e) sum += (v - mean) * (v - mean);
            n += e.size();
        }
    }
    return std::sqrt(sum / static_cast<double>(n));
}

schema::MocapTake align(const testing::SyntheticTake& s, RigidTrackOptions options = {}) {
    const RigidTrack track =
        trackRigid(s.take, markerIndices(s.take, defaultHeadReference()), options);
    return applyHeadTrack(s.take, track);
}

TEST(HeadAlignmentTest, NoiseFreeTakeIsRecoveredToAMicrometre) {
    testing::SyntheticTakeOptions o;
    o.noiseMm = 0.0;
    const auto s = testing::makeSyntheticTake(o);
    EXPECT_LT(faceError(s, align(s)), 1e-3);
}

TEST(HeadAlignmentTest, NoisyTakeIsRecoveredToWithinTheNoise) {
    testing::SyntheticTakeOptions o;
    o.noiseMm = 0.2;
    const auto s = testing::makeSyntheticTake(o);
    // A face marker's error is its own noise plus the jig fit's: σ²/n in translation and, at
    // its lever arm p from the jig centroid, [p]x C [p]x^T with C = σ² (Σ |q|² I − q qᵀ)⁻¹.
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < 7; ++j)
        centroid +=
            Eigen::Vector3d(s.headFixed[j * 3], s.headFixed[j * 3 + 1], s.headFixed[j * 3 + 2]);
    centroid /= 7.0;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (std::size_t j = 0; j < 7; ++j) {
        const Eigen::Vector3d q =
            Eigen::Vector3d(s.headFixed[j * 3], s.headFixed[j * 3 + 1], s.headFixed[j * 3 + 2]) -
            centroid;
        inertia += q.squaredNorm() * Eigen::Matrix3d::Identity() - q * q.transpose();
    }
    const double var = o.noiseMm * o.noiseMm;
    const Eigen::Matrix3d c = var * inertia.inverse();
    double predicted = 0;
    for (std::size_t j = 7; j < 7 + s.face.size(); ++j) {
        const Eigen::Vector3d p =
            Eigen::Vector3d(s.headFixed[j * 3], s.headFixed[j * 3 + 1], s.headFixed[j * 3 + 2]) -
            centroid;
        Eigen::Matrix3d cross;
        cross << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
        predicted += var + var / 7.0 + (cross * c * cross.transpose()).trace() / 3.0;
    }
    predicted = std::sqrt(predicted / static_cast<double>(s.face.size()));
    EXPECT_NEAR(faceError(s, align(s), true), predicted, 0.1 * predicted);
}

TEST(HeadAlignmentTest, ResidualPerFrameIsNearTheNoiseOfTheJig) {
    testing::SyntheticTakeOptions o;
    o.noiseMm = 0.2;
    const auto s = testing::makeSyntheticTake(o);
    const schema::MocapTake aligned = align(s);
    ASSERT_EQ(aligned.residuals.size(), static_cast<std::size_t>(o.frames));
    ASSERT_EQ(aligned.transforms.size(), static_cast<std::size_t>(o.frames) * 12);
    double mean = 0;
    for (float r : aligned.residuals) mean += r;
    mean /= static_cast<double>(o.frames);
    // RMS 3-D distance of 7 markers after a 6-dof fit: σ √(3 (7 − 2) / 7).
    EXPECT_NEAR(mean, o.noiseMm * std::sqrt(15.0 / 7.0), 0.15 * o.noiseMm * std::sqrt(15.0 / 7.0));
}

TEST(HeadAlignmentTest, DisplacedJigMarkerIsRejectedAsAnOutlier) {
    testing::SyntheticTakeOptions o;
    o.noiseMm = 0.1;
    auto s = testing::makeSyntheticTake(o);
    const std::size_t m = s.take.markerCount();
    for (std::size_t f = 100; f <= 150; ++f) s.take.positions[(f * m + 2) * 3 + 1] += 10.0f;
    const RigidTrack track = trackRigid(s.take, markerIndices(s.take, defaultHeadReference()));
    EXPECT_GE(track.rejected, 51);
    for (std::size_t f = 100; f <= 150; ++f) EXPECT_EQ(track.used[f * 7 + 2], 0) << f;
    const auto clean = testing::makeSyntheticTake(o);
    EXPECT_LT(faceError(s, applyHeadTrack(s.take, track), true),
              1.1 * faceError(clean, align(clean), true));
}

TEST(HeadAlignmentTest, FrameWithFewerThanThreeJigMarkersIsUnsolvedAndLeftMissing) {
    auto s = testing::makeSyntheticTake();
    const std::size_t m = s.take.markerCount();
    for (std::size_t j = 0; j < 5; ++j) s.take.valid[500 * m + j] = 0;
    const RigidTrack track = trackRigid(s.take, markerIndices(s.take, defaultHeadReference()));
    EXPECT_EQ(track.solved[500], 0);
    EXPECT_TRUE(std::isnan(track.residuals[500]));
    const schema::MocapTake aligned = applyHeadTrack(s.take, track);
    EXPECT_EQ(aligned.valid[500 * m + 8], 0);
    EXPECT_EQ(aligned.valid[501 * m + 8], 1);
}

TEST(HeadAlignmentTest, UnknownReferenceMarkerIsNamedInTheError) {
    const auto s = testing::makeSyntheticTake();
    try {
        markerIndices(s.take, {"jig1:LOH", "nose", "jig1:RMH"});
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kNotFound);
        EXPECT_NE(e.message().find("nose"), std::string::npos);
    }
}

TEST(NoiseEstimateTest, RigidObjectGivesTheNoiseWithinTenPercent) {
    testing::SyntheticTakeOptions o;
    o.noiseMm = 0.15;
    const auto s = testing::makeSyntheticTake(o);
    const NoiseEstimate noise = estimateNoise(trackRigid(s.take, markerIndices(s.take, s.object)));
    for (double axis : {noise.x, noise.y, noise.z, noise.rms})
        EXPECT_NEAR(axis, o.noiseMm, 0.1 * o.noiseMm);
}

TEST(NoiseEstimateTest, HeadReferenceResidualGivesTheNoiseWithinTenPercent) {
    testing::SyntheticTakeOptions o;
    o.noiseMm = 0.3;
    const auto s = testing::makeSyntheticTake(o);
    const NoiseEstimate noise =
        estimateNoise(trackRigid(s.take, markerIndices(s.take, defaultHeadReference())));
    EXPECT_NEAR(noise.rms, o.noiseMm, 0.1 * o.noiseMm);
    EXPECT_EQ(noise.frames, o.frames);
}

}  // namespace
}  // namespace prosodb::fitting
