// tests/importers/c3d_reader_test.cpp: the C3D reader on the real files of ../shared/data, against
// their SOURCE.txt.
#include "importers/c3d_reader.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "tests/support/temp_dir.h"

namespace prosodb::importers {
namespace {

std::size_t invalidOf(const C3dData& d, const std::string& label) {
    const auto it = std::find(d.labels.begin(), d.labels.end(), label);
    if (it == d.labels.end()) return SIZE_MAX;
    const auto p = static_cast<std::size_t>(it - d.labels.begin());
    std::size_t n = 0;
    for (std::int64_t f = 0; f < d.frames; ++f)
        n += d.valid[static_cast<std::size_t>(f) * d.points() + p] == 0;
    return n;
}

void expectSample02(const C3dData& d, C3dProcessor processor, bool floatStorage) {
    EXPECT_EQ(d.processor, processor);
    EXPECT_EQ(d.floatStorage, floatStorage);
    EXPECT_NEAR(d.scale, 0.28118f, 1e-5f);  // SOURCE.txt rounds it to 0.28125.
    EXPECT_EQ(d.points(), 36u);
    EXPECT_EQ(d.frames, 89);
    EXPECT_DOUBLE_EQ(d.frameRate, 50.0);
    EXPECT_EQ(d.firstFrame, 1);
    EXPECT_EQ(d.units, "mm");
    EXPECT_EQ(d.invalidSamples(), 228u);
    EXPECT_EQ(d.labels.front(), "RFT1");
    ASSERT_EQ(d.analog.channels(), 16u);
    EXPECT_EQ(d.analog.samplesPerFrame, 4);
    EXPECT_DOUBLE_EQ(d.analog.rate, 200.0);
    EXPECT_FLOAT_EQ(d.analog.genScale, 0.5f);
}

TEST(C3dReaderTest, Sample02IntelIntegerHasTheListedCounts) {
    PROSODB_SHARED_FILE(file, "c3d/sample02_pc_int.c3d");
    expectSample02(readC3d(file), C3dProcessor::kIntel, false);
}

TEST(C3dReaderTest, Sample02DecFloatHasTheListedCounts) {
    PROSODB_SHARED_FILE(file, "c3d/sample02_dec_real.c3d");
    expectSample02(readC3d(file), C3dProcessor::kDec, true);
}

TEST(C3dReaderTest, Sample02MipsIntegerHasTheListedCounts) {
    PROSODB_SHARED_FILE(file, "c3d/sample02_sgi_int.c3d");
    expectSample02(readC3d(file), C3dProcessor::kMips, false);
}

TEST(C3dReaderTest, Sample02HeaderEventsAreTheNineListed) {
    PROSODB_SHARED_FILE(file, "c3d/sample02_pc_int.c3d");
    const C3dData d = readC3d(file);
    const std::vector<std::pair<std::string, double>> expected = {
        {"RHS", 0.38}, {"STRT", 0.68}, {"RMS", 0.72}, {"LHS", 0.84}, {"RTO", 0.92},
        {"LMS", 1.16}, {"STOP", 1.20}, {"LTO", 1.40}, {"EOF", 1.76}};
    ASSERT_EQ(d.headerEvents.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(d.headerEvents[i].label, expected[i].first);
        EXPECT_NEAR(d.headerEvents[i].timeSeconds, expected[i].second, 1e-5);
    }
}

TEST(C3dReaderTest, Sample02FirstAnalogRawSamplesAreTheListedOnes) {
    PROSODB_SHARED_FILE(file, "c3d/sample02_sgi_int.c3d");
    const C3dData d = readC3d(file);
    ASSERT_GE(d.analog.raw.size(), 4u);
    EXPECT_FLOAT_EQ(d.analog.raw[0], 2066.0f);
    EXPECT_FLOAT_EQ(d.analog.raw[1], 2027.0f);
    EXPECT_FLOAT_EQ(d.analog.raw[2], 2038.0f);
    EXPECT_FLOAT_EQ(d.analog.raw[3], 2092.0f);
}

TEST(C3dReaderTest, Sample02InThreeProcessorFormatsAgreesWithinOneScaleStep) {
    PROSODB_SHARED_FILE(pc, "c3d/sample02_pc_int.c3d");
    PROSODB_SHARED_FILE(dec, "c3d/sample02_dec_real.c3d");
    PROSODB_SHARED_FILE(sgi, "c3d/sample02_sgi_int.c3d");
    const C3dData a = readC3d(pc), b = readC3d(dec), c = readC3d(sgi);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    ASSERT_EQ(a.positions.size(), c.positions.size());
    EXPECT_EQ(a.valid, b.valid);
    EXPECT_EQ(a.valid, c.valid);
    float worstDec = 0, worstSgi = 0;
    for (std::size_t i = 0; i < a.positions.size(); ++i) {
        worstDec = std::max(worstDec, std::abs(a.positions[i] - b.positions[i]));
        worstSgi = std::max(worstSgi, std::abs(a.positions[i] - c.positions[i]));
    }
    EXPECT_LE(worstDec, a.scale);
    EXPECT_LE(worstSgi, a.scale);
}

TEST(C3dReaderTest, MotionAnalysisWalkHasTheListedCountsAndEvents) {
    PROSODB_SHARED_FILE(file, "c3d/motionanalysis_walk1.c3d");
    const C3dData d = readC3d(file);
    EXPECT_EQ(d.processor, C3dProcessor::kIntel);
    EXPECT_TRUE(d.floatStorage);
    EXPECT_NEAR(d.scale, 0.0751f, 1e-5f);
    EXPECT_EQ(d.points(), 49u);
    EXPECT_EQ(d.frames, 151);
    EXPECT_DOUBLE_EQ(d.frameRate, 60.0);
    EXPECT_EQ(d.invalidSamples(), 1208u);
    EXPECT_EQ(d.analog.channels(), 18u);
    EXPECT_EQ(d.analog.samplesPerFrame, 16);
    EXPECT_DOUBLE_EQ(d.analog.rate, 960.0);
    EXPECT_FALSE(d.analog.unsignedFormat);
    ASSERT_EQ(d.events.size(), 8u);
    for (const C3dEvent& e : d.events) {
        EXPECT_TRUE(e.context == "LHS" || e.context == "RHS" || e.context == "LTO" ||
                    e.context == "RTO")
            << e.context;
        EXPECT_GE(e.timeSeconds, 0.0);
    }
}

TEST(C3dReaderTest, ViconZerowireStartsAtFrame306AndCarriesResiduals) {
    PROSODB_SHARED_FILE(file, "c3d/vicon_zerowire.c3d");
    const C3dData d = readC3d(file);
    EXPECT_TRUE(d.floatStorage);
    EXPECT_NEAR(d.scale, 0.01f, 1e-7f);
    EXPECT_EQ(d.points(), 55u);
    EXPECT_EQ(d.frames, 306);
    EXPECT_EQ(d.firstFrame, 306);
    EXPECT_DOUBLE_EQ(d.frameRate, 100.0);
    EXPECT_EQ(d.invalidSamples(), 4655u);
    EXPECT_EQ(d.analog.channels(), 13u);
    EXPECT_EQ(d.analog.samplesPerFrame, 40);
    EXPECT_DOUBLE_EQ(d.analog.rate, 4000.0);
    // Word 4 holds integer-valued floats 0-253 (median 105), i.e. residuals of 0-2.53 mm.
    std::vector<float> residuals;
    for (std::size_t i = 0; i < d.valid.size(); ++i) {
        if (!d.valid[i]) continue;
        residuals.push_back(d.residuals[i]);
        EXPECT_EQ(d.cameraMasks[i], 0);
    }
    std::sort(residuals.begin(), residuals.end());
    EXPECT_NEAR(residuals[residuals.size() / 2], 1.05f, 1e-4f);
    EXPECT_NEAR(residuals.back(), 2.53f, 1e-4f);
}

TEST(C3dReaderTest, ViconZerowireHasTenFootEvents) {
    PROSODB_SHARED_FILE(file, "c3d/vicon_zerowire.c3d");
    const C3dData d = readC3d(file);
    ASSERT_EQ(d.events.size(), 10u);
    for (const C3dEvent& e : d.events)
        EXPECT_TRUE(e.label == "Foot Strike" || e.label == "Foot Off") << e.label;
}

TEST(C3dReaderTest, SimiBasketballReportsEverySampleMissing) {
    PROSODB_SHARED_FILE(file, "c3d/simi_basketball_allinvalid.c3d");
    const C3dData d = readC3d(file);
    EXPECT_TRUE(d.floatStorage);
    EXPECT_FLOAT_EQ(d.scale, 1.0f);
    EXPECT_EQ(d.points(), 22u);
    EXPECT_EQ(d.frames, 34);
    EXPECT_NEAR(d.frameRate, 25.0, 1e-5);
    EXPECT_EQ(d.analog.channels(), 0u);
    EXPECT_EQ(d.invalidSamples(), 22u * 34u);
}

TEST(C3dReaderTest, NaturalPointFacialSingHasTheListedMissingPerMarker) {
    PROSODB_SHARED_FILE(file, "face-mocap/naturalpoint_facial_sing.c3d");
    const C3dData d = readC3d(file);
    EXPECT_EQ(d.processor, C3dProcessor::kIntel);
    EXPECT_TRUE(d.floatStorage);
    EXPECT_FLOAT_EQ(d.scale, 1.0f);
    EXPECT_EQ(d.units, "mm");
    EXPECT_EQ(d.points(), 38u);
    EXPECT_EQ(d.frames, 3000);
    EXPECT_DOUBLE_EQ(d.frameRate, 100.0);
    EXPECT_EQ(d.analog.channels(), 0u);
    EXPECT_EQ(d.invalidSamples(), 3716u);
    const std::map<std::string, std::size_t> missing = {
        {"section3-1", 33},  {"section4-1", 42},  {"section4-2", 110},  {"section5-1", 254},
        {"section6-1", 257}, {"section13-2", 55}, {"Unlabeled1", 2965}, {"root-1", 0}};
    for (const auto& [label, count] : missing) EXPECT_EQ(invalidOf(d, label), count) << label;
}

}  // namespace
}  // namespace prosodb::importers
