// tests/importers/c3d_writer_test.cpp: C3D written by us reads back as written, in every processor
// format.
#include "importers/c3d_writer.h"

#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "importers/c3d_reader.h"
#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb::importers {
namespace {

// A small take with a gap, analog channels and events.
C3dData synthetic(std::int64_t frames, std::int64_t firstFrame = 1) {
    C3dData d;
    d.frameRate = 120.0;
    d.firstFrame = firstFrame;
    d.frames = frames;
    d.scale = 0.01f;
    d.labels = {"jig1:LOH", "sk:ULIP", "sk:LLIP"};
    d.descriptions = {"head", "upper lip", ""};
    const std::size_t n = static_cast<std::size_t>(frames) * 3;
    d.positions.resize(n * 3);
    d.valid.assign(n, 1);
    d.residuals.assign(n, 0.5f);
    d.cameraMasks.assign(n, 5);
    for (std::size_t i = 0; i < n * 3; ++i)
        d.positions[i] = static_cast<float>(100.0 * std::sin(0.01 * static_cast<double>(i)));
    for (std::size_t f = 3; f < 7 && f < static_cast<std::size_t>(frames); ++f) {
        d.valid[f * 3 + 1] = 0;
        d.residuals[f * 3 + 1] = -1.0f;
        d.cameraMasks[f * 3 + 1] = 0;
        for (int k = 0; k < 3; ++k)
            d.positions[(f * 3 + 1) * 3 + static_cast<std::size_t>(k)] = 0.0f;
    }
    d.analog.labels = {"Mic", "EGG"};
    d.analog.units = {"V", "V"};
    d.analog.scale = {0.5f, 0.25f};
    d.analog.offset = {10.0f, -3.0f};
    d.analog.genScale = 2.0f;
    d.analog.samplesPerFrame = 2;
    d.analog.rate = 240.0;
    d.analog.raw.resize(static_cast<std::size_t>(frames) * 4);
    for (std::size_t i = 0; i < d.analog.raw.size(); ++i)
        d.analog.raw[i] = static_cast<float>(static_cast<int>(i % 2000) - 1000);
    d.events = {{"Start", "General", 0.25}, {"Stop", "General", 75.5}};
    d.headerEvents = {{"ONE", "", 0.1}, {"TWO", "", 0.2}};
    return d;
}

void expectSame(const C3dData& a, const C3dData& b, float tolerance) {
    EXPECT_EQ(a.labels, b.labels);
    EXPECT_EQ(a.frames, b.frames);
    EXPECT_EQ(a.firstFrame, b.firstFrame);
    EXPECT_NEAR(a.frameRate, b.frameRate, 1e-4);
    EXPECT_EQ(a.units, b.units);
    ASSERT_EQ(a.valid, b.valid);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    float worst = 0;
    for (std::size_t i = 0; i < a.positions.size(); ++i)
        worst = std::max(worst, std::abs(a.positions[i] - b.positions[i]));
    EXPECT_LE(worst, tolerance);
    ASSERT_EQ(a.analog.channels(), b.analog.channels());
    EXPECT_EQ(a.analog.labels, b.analog.labels);
    EXPECT_EQ(a.analog.samplesPerFrame, b.analog.samplesPerFrame);
    EXPECT_EQ(a.analog.raw, b.analog.raw);
    EXPECT_EQ(a.analog.offset, b.analog.offset);
    EXPECT_EQ(a.analog.scale, b.analog.scale);
    ASSERT_EQ(a.events.size(), b.events.size());
    for (std::size_t i = 0; i < a.events.size(); ++i) {
        EXPECT_EQ(a.events[i].label, b.events[i].label);
        EXPECT_EQ(a.events[i].context, b.events[i].context);
        EXPECT_NEAR(a.events[i].timeSeconds, b.events[i].timeSeconds, 1e-4);
    }
    ASSERT_EQ(a.headerEvents.size(), b.headerEvents.size());
    for (std::size_t i = 0; i < a.headerEvents.size(); ++i)
        EXPECT_EQ(a.headerEvents[i].label, b.headerEvents[i].label);
}

C3dData roundTrip(const C3dData& d, C3dProcessor processor, bool floatStorage) {
    const auto bytes = encodeC3d(d, {processor, floatStorage, 0.0f});
    return readC3dBytes(bytes, "written");
}

TEST(C3dWriterTest, FloatStorageReadsBackExactlyInAllThreeProcessorFormats) {
    const C3dData d = synthetic(50);
    for (C3dProcessor p : {C3dProcessor::kIntel, C3dProcessor::kDec, C3dProcessor::kMips}) {
        SCOPED_TRACE(c3dProcessorName(p));
        const C3dData back = roundTrip(d, p, true);
        EXPECT_EQ(back.processor, p);
        EXPECT_TRUE(back.floatStorage);
        expectSame(d, back, 0.0f);
        EXPECT_EQ(back.residuals, d.residuals);
        EXPECT_EQ(back.cameraMasks, d.cameraMasks);
    }
}

TEST(C3dWriterTest, IntegerStorageReadsBackWithinHalfAScaleStep) {
    const C3dData d = synthetic(50);
    for (C3dProcessor p : {C3dProcessor::kIntel, C3dProcessor::kDec, C3dProcessor::kMips}) {
        SCOPED_TRACE(c3dProcessorName(p));
        const C3dData back = roundTrip(d, p, false);
        EXPECT_FALSE(back.floatStorage);
        expectSame(d, back, 0.5f * 0.01f + 1e-5f);
    }
}

TEST(C3dWriterTest, MoreThan65535FramesAndALateFirstFrameSurviveThroughTrialAndLongFrames) {
    const C3dData d = synthetic(70000, 100000);
    const C3dData back = roundTrip(d, C3dProcessor::kIntel, true);
    EXPECT_EQ(back.frames, 70000);
    EXPECT_EQ(back.firstFrame, 100000);
    EXPECT_EQ(back.valid, d.valid);
}

TEST(C3dWriterTest, RealFilesReadBackThroughEveryFormat) {
    for (const char* name :
         {"c3d/sample02_pc_int.c3d", "c3d/sample02_dec_real.c3d", "c3d/motionanalysis_walk1.c3d",
          "c3d/vicon_zerowire.c3d", "c3d/simi_basketball_allinvalid.c3d"}) {
        PROSODB_SHARED_FILE(file, name);
        SCOPED_TRACE(name);
        const C3dData d = readC3d(file);
        for (C3dProcessor p : {C3dProcessor::kIntel, C3dProcessor::kDec, C3dProcessor::kMips}) {
            const C3dData back = roundTrip(d, p, d.floatStorage);
            expectSame(d, back, 0.0f);
            EXPECT_EQ(back.invalidSamples(), d.invalidSamples());
        }
    }
}

TEST(C3dWriterTest, MoreThan255LabelsGoOnInLabels2AndReadBackInOrder) {
    C3dData d;
    d.frameRate = 100.0;
    d.frames = 2;
    for (int i = 0; i < 300; ++i) d.labels.push_back(fmt::format("m{}", i));
    d.positions.assign(2 * 300 * 3, 1.0f);
    d.valid.assign(2 * 300, 1);
    const C3dData back = readC3dBytes(encodeC3d(d), "labels2");
    EXPECT_EQ(back.labels, d.labels);
}

TEST(C3dWriterTest, WrittenFileOnDiskIsReadByTheReader) {
    testing::TempDir dir;
    const C3dData d = synthetic(20);
    writeC3d(dir / "take.c3d", d, {C3dProcessor::kMips, false, 0.0f});
    EXPECT_TRUE(looksLikeC3d(dir / "take.c3d"));
    const C3dData back = readC3d(dir / "take.c3d");
    EXPECT_EQ(back.processor, C3dProcessor::kMips);
    expectSame(d, back, 0.006f);
}

TEST(C3dWriterTest, CoordinateBeyondSixteenBitsIsRefusedInIntegerStorage) {
    C3dData d = synthetic(5);
    d.positions[0] = 1000.0f;  // 100000 steps of 0.01.
    EXPECT_THROW(encodeC3d(d, {C3dProcessor::kIntel, false, 0.01f}), schema::Error);
}

TEST(C3dWriterTest, ArraysThatDisagreeWithTheCountsAreRefused) {
    C3dData d = synthetic(5);
    d.valid.pop_back();
    EXPECT_THROW(encodeC3d(d), schema::Error);
}

}  // namespace
}  // namespace prosodb::importers
