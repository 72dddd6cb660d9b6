// tests/fitting/face_rig_test.cpp: the rig's forward model, its Jacobian and its validation.
#include "fitting/face_rig.h"

#include <cmath>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/fitting/test_rig.h"

namespace prosodb::fitting {
namespace {

RigParameters midParameters() {
    RigParameters k;
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = 0.1 + 0.04 * static_cast<double>(i);
    k[1] = 0.1;
    k[2] = -0.3;
    return k;
}

TEST(FaceRigTest, RestParametersLeaveMarkersAtRest) {
    const FaceRig rig(testing::makeTestRig());
    Eigen::VectorXd p;
    rig.evaluate(rig.rest(), p);
    for (std::size_t i = 0; i < rig.markerCount(); ++i)
        EXPECT_LT((p.segment<3>(static_cast<Eigen::Index>(3 * i)) -
                   toEigen(rig.definition().markers[i].rest))
                      .norm(),
                  1e-12);
}

TEST(FaceRigTest, EveryParameterMovesSomeMarkerByAtLeastAMillimetre) {
    const FaceRig rig(testing::makeTestRig());
    Eigen::VectorXd rest, moved;
    rig.evaluate(rig.rest(), rest);
    for (int j = 0; j < kRigParameters; ++j) {
        RigParameters k = rig.rest();
        k[static_cast<std::size_t>(j)] = rig.upperBound(j);
        rig.evaluate(k, moved);
        double largest = 0;
        for (std::size_t i = 0; i < rig.markerCount(); ++i)
            largest = std::max(largest,
                               (moved - rest).segment<3>(static_cast<Eigen::Index>(3 * i)).norm());
        EXPECT_GT(largest, 1.0) << rigParameterNames()[static_cast<std::size_t>(j)];
    }
}

TEST(FaceRigTest, FullJawOpeningRotatesAJawMarkerByFortyDegreesAboutTheHinge) {
    RigDefinition d = testing::makeTestRig();
    d.markers.push_back({"probe", {0, -60, 0}, 1.0});
    const FaceRig rig(d);
    RigParameters k = rig.rest();
    k[0] = 1.0;
    Eigen::VectorXd p;
    rig.evaluate(k, p);
    const Eigen::Vector3d before = toEigen(d.markers.back().rest) - toEigen(d.jaw.pivot);
    const Eigen::Vector3d after = p.tail<3>() - toEigen(d.jaw.pivot);
    const double angle =
        std::acos(before.dot(after) / (before.norm() * after.norm())) * 180.0 / std::acos(-1.0);
    EXPECT_NEAR(angle, 40.0, 1e-9);
    EXPECT_LT(p.tail<3>().y(), d.markers.back().rest.y);
}

TEST(FaceRigTest, AnalyticJacobianMatchesCentralDifferencesWithinOneMicrometrePerUnit) {
    const FaceRig rig(testing::makeTestRig());
    const RigParameters k = midParameters();
    Eigen::VectorXd p, plus, minus;
    Eigen::MatrixXd j;
    rig.evaluate(k, p, j);
    const double h = 1e-6;
    for (int c = 0; c < kRigParameters; ++c) {
        RigParameters a = k, b = k;
        a[static_cast<std::size_t>(c)] += h;
        b[static_cast<std::size_t>(c)] -= h;
        rig.evaluate(a, plus);
        rig.evaluate(b, minus);
        const Eigen::VectorXd numeric = (plus - minus) / (2 * h);
        EXPECT_LT((numeric - j.col(c)).cwiseAbs().maxCoeff(), 1e-3)
            << rigParameterNames()[static_cast<std::size_t>(c)];
    }
}

TEST(FaceRigTest, OrbicularisNarrowsTheOpeningMoreWhenTheJawIsOpen) {
    const FaceRig rig(testing::makeTestRig());
    auto aperture = [&](double jaw, double orb) {
        RigParameters k = rig.rest();
        k[0] = jaw;
        k[3] = orb;
        Eigen::VectorXd p;
        rig.evaluate(k, p);
        const std::size_t top = rig.findMarker("m0_3"), bottom = rig.findMarker("m0_9");
        return p[static_cast<Eigen::Index>(3 * top + 1)] -
               p[static_cast<Eigen::Index>(3 * bottom + 1)];
    };
    const double closedChange = aperture(0.0, 0.0) - aperture(0.0, 1.0);
    const double openChange = aperture(0.5, 0.0) - aperture(0.5, 1.0);
    EXPECT_GT(closedChange, 0.0);
    EXPECT_GT(openChange, closedChange + 1.0);
}

TEST(FaceRigTest, ClampHoldsEachParameterInItsBounds) {
    const FaceRig rig(testing::makeTestRig());
    RigParameters k;
    k.fill(5.0);
    k[1] = -3.0;
    const RigParameters c = rig.clamp(k);
    EXPECT_DOUBLE_EQ(c[0], 1.0);
    EXPECT_DOUBLE_EQ(c[1], -0.2);
}

TEST(FaceRigTest, AParameterNothingDrivesIsRefused) {
    RigDefinition d = testing::makeTestRig();
    std::erase_if(d.muscles, [](const RigLinearMuscle& m) { return m.name == "DEP_ORIS"; });
    EXPECT_THROW(FaceRig{d}, schema::Error);
}

TEST(FaceRigTest, InvertedBoundsAndDuplicateMarkersAreRefused) {
    RigDefinition d = testing::makeTestRig();
    d.lower[4] = 0.8;
    d.upper[4] = 0.2;
    EXPECT_THROW(FaceRig{d}, schema::Error);
    RigDefinition e = testing::makeTestRig();
    e.markers.push_back(e.markers.front());
    EXPECT_THROW(FaceRig{e}, schema::Error);
}

TEST(FaceRigTest, ParameterNamesFollowTheThesisOrder) {
    EXPECT_EQ(rigParameterNames()[0], "OPEN_JAW");
    EXPECT_EQ(rigParameterNames()[13], "DEP_ORIS");
    EXPECT_EQ(rigParameterNames()[18], "INCISIVE_INF");
    EXPECT_EQ(findRigParameter("MENTALIS"), 14);
    EXPECT_FALSE(findRigParameter("mentalis").has_value());
}

}  // namespace
}  // namespace prosodb::fitting
