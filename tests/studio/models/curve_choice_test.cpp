// tests/studio/models/curve_choice_test.cpp: which tracks become curves, in which order and colour,
// and which a choice of patterns picks.
#include "app/studio/models/curve_choice.h"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "app/studio/models/time_axis.h"
#include "app/studio/views/layers/track_layer.h"
#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

schema::Track track(const std::string& name,
                    int columns = 1,
                    const std::string& algorithm = "",
                    const std::string& unit = "") {
    schema::Track t;
    t.name = name;
    t.columns = columns;
    t.algorithm = algorithm;
    t.unit = unit;
    t.frameRate = 100.0;
    t.values.assign(static_cast<std::size_t>(10 * columns), 1.0);
    return t;
}

// A bundle's tracks in the store's arbitrary order: SSFF formants, parameters, measures, F0.
std::vector<schema::Track> bundleTracks() {
    return {track("fm", 2, "ssff-import", "Hz"),
            track("param:L_RIS", 1, "rig-fit-lm"),
            track("fit:error_mm", 1, "rig-fit-lm", "mm"),
            track("take1.lip_aperture", 1, "mocap-distance", "mm"),
            track("intensity", 1, "praat", "dB"),
            track("param:OPEN_JAW", 1, "rig-fit-lm"),
            track("take1.jaw_opening", 1, "mocap-distance", "mm"),
            track("f0", 1, "praat-ac", "Hz")};
}

std::vector<std::string> labels(const std::vector<CurveSpec>& curves) {
    std::vector<std::string> out;
    for (const CurveSpec& c : curves) out.push_back(c.label);
    return out;
}

TEST(CurveChoiceTest, CurvesComeAcousticThenMeasuresThenParametersInRigOrderThenOthers) {
    EXPECT_EQ(labels(availableCurves(bundleTracks())),
              (std::vector<std::string>{"f0", "intensity", "take1.jaw_opening",
                                        "take1.lip_aperture", "param:OPEN_JAW", "param:L_RIS",
                                        "fit:error_mm", "fm[0]", "fm[1]"}));
}

TEST(CurveChoiceTest, KindsFollowNameAndAlgorithm) {
    const auto curves = availableCurves(bundleTracks());
    EXPECT_EQ(curves[0].kind, CurveKind::kAcoustic);
    EXPECT_EQ(curves[2].kind, CurveKind::kMeasure);
    EXPECT_EQ(curves[4].kind, CurveKind::kParameter);
    EXPECT_EQ(curves[6].kind, CurveKind::kParameter);
    EXPECT_EQ(curves[7].kind, CurveKind::kOther);
    EXPECT_EQ(curves[8].column, 1);
}

TEST(CurveChoiceTest, OnlyF0TreatsZeroAsAGap) {
    const auto curves = availableCurves(bundleTracks());
    EXPECT_EQ(curves[0].gap, 0.0);
    for (std::size_t i = 1; i < curves.size(); ++i)
        EXPECT_TRUE(std::isnan(curves[i].gap)) << curves[i].label;
}

TEST(CurveChoiceTest, CurvesOfOneKindGetDistinctColours) {
    const auto curves = availableCurves(bundleTracks());
    EXPECT_NE(curves[2].colour, curves[3].colour);
    EXPECT_NE(curves[4].colour, curves[5].colour);
    EXPECT_NE(curves[0].colour, curves[1].colour);
}

TEST(CurveChoiceTest, TracksWithoutFramesAreLeftOut) {
    std::vector<schema::Track> tracks = bundleTracks();
    tracks[0].values.clear();
    const auto curves = availableCurves(tracks);
    EXPECT_EQ(curves.size(), 7u);
    EXPECT_EQ(curves.back().label, "fit:error_mm");
}

TEST(CurveChoiceTest, NoPatternsChooseF0AndIntensity) {
    EXPECT_EQ(labels(chooseCurves(availableCurves(bundleTracks()), {})),
              (std::vector<std::string>{"f0", "intensity"}));
}

TEST(CurveChoiceTest, WildcardsChooseParametersAndMeasures) {
    const auto chosen =
        chooseCurves(availableCurves(bundleTracks()), {"param:*", "*.lip_aperture"});
    EXPECT_EQ(labels(chosen),
              (std::vector<std::string>{"take1.lip_aperture", "param:OPEN_JAW", "param:L_RIS"}));
}

TEST(CurveChoiceTest, PatternsMatchWholeLabels) {
    EXPECT_TRUE(curvePatternMatches("f0", "f0"));
    EXPECT_FALSE(curvePatternMatches("f0", "f0x"));
    EXPECT_FALSE(curvePatternMatches("f", "f0"));
    EXPECT_TRUE(curvePatternMatches("*", "anything"));
    EXPECT_TRUE(curvePatternMatches("fm[*]", "fm[1]"));
    EXPECT_TRUE(curvePatternMatches("*a*a*", "banana"));
    EXPECT_FALSE(curvePatternMatches("*a*x", "banana"));
    EXPECT_FALSE(curvePatternMatches("PARAM:*", "param:OPEN_JAW"));
}

TEST(CurveChoiceTest, LayersDrawTheChosenColumnsInTheirColours) {
    testing::ensureQtApp();
    const std::vector<schema::Track> tracks = bundleTracks();
    const auto chosen = chooseCurves(availableCurves(tracks), {"fm[1]", "param:OPEN_JAW"});
    TimeAxis axis;
    std::vector<std::unique_ptr<TrackLayer>> layers;
    for (TrackLayer* layer : makeCurveLayers(&axis, tracks, chosen)) layers.emplace_back(layer);
    ASSERT_EQ(layers.size(), 2u);
    EXPECT_EQ(layers[0]->track().name, "param:OPEN_JAW");
    EXPECT_EQ(layers[1]->track().name, "fm");
}

TEST(CurveChoiceTest, CurveOfAVanishedTrackIsSkipped) {
    testing::ensureQtApp();
    const auto chosen = chooseCurves(availableCurves(bundleTracks()), {"f0", "param:*"});
    std::vector<schema::Track> tracks{track("f0", 1, "praat-ac", "Hz")};
    TimeAxis axis;
    std::vector<std::unique_ptr<TrackLayer>> layers;
    for (TrackLayer* layer : makeCurveLayers(&axis, tracks, chosen)) layers.emplace_back(layer);
    ASSERT_EQ(layers.size(), 1u);
    EXPECT_EQ(layers[0]->track().name, "f0");
}

}  // namespace
}  // namespace prosodb::studio
