// tests/app/cli/dsp_options_test.cpp: Praat's pitch and intensity parameters from the command line:
// defaults per method, names, ranges.
#include "app/cli/dsp_options.h"

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include "schema/error.h"

namespace prosodb::cli {
namespace {

// The options after parsing `args` (in command-line order) for a command with the pitch options.
PitchOptions parsedPitch(std::vector<std::string> args) {
    CLI::App app("test");
    PitchOptions options;
    addPitchOptions(app, options);
    std::reverse(args.begin(), args.end());
    app.parse(args);
    return options;
}

TEST(DspOptionsTest, UnsetPitchOptionsTakePraatsDefaultsOfTheMethod) {
    const dsp::PitchSettings raw = parsedPitch({}).settings();
    EXPECT_EQ(raw.method, dsp::PitchMethod::kRawAc);
    EXPECT_DOUBLE_EQ(raw.pitchFloor, 75.0);
    EXPECT_DOUBLE_EQ(raw.pitchCeiling, 600.0);
    const dsp::PitchSettings filtered = parsedPitch({"--method", "filtered-ac"}).settings();
    EXPECT_EQ(filtered.method, dsp::PitchMethod::kFilteredAc);
    EXPECT_EQ(filtered.pitchFloor, dsp::PitchSettings::filteredAcDefaults().pitchFloor);
}

TEST(DspOptionsTest, PitchOptionsHavePraatsNames) {
    const dsp::PitchSettings s = parsedPitch({"--pitch-floor", "50", "--pitch-ceiling", "400",
                                              "--time-step", "0.005", "--max-candidates", "10"})
                                     .settings();
    EXPECT_DOUBLE_EQ(s.pitchFloor, 50.0);
    EXPECT_DOUBLE_EQ(s.pitchCeiling, 400.0);
    EXPECT_DOUBLE_EQ(s.timeStep, 0.005);
    EXPECT_EQ(s.maxCandidates, 10);
}

TEST(DspOptionsTest, AnUnknownPitchMethodIsAUsageError) {
    EXPECT_THROW(parsedPitch({"--method", "cepstral"}), CLI::ParseError);
}

TEST(DspOptionsTest, APitchValueOutOfRangeIsAnInvalidArgument) {
    try {
        parsedPitch({"--pitch-floor", "-5"}).settings();
        FAIL() << "a negative pitch floor was accepted";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kInvalidArgument);
    } catch (const CLI::ParseError&) {
        SUCCEED() << "rejected while parsing";
    }
}

TEST(DspOptionsTest, AnalyseNamesItsIntensityOptionsWithAPrefix) {
    CLI::App app("test");
    IntensityOptions options;
    addIntensityOptions(app, options, "intensity-");
    app.parse(std::vector<std::string>{"--intensity-keep-mean", "80", "--intensity-minimum-pitch"});
    EXPECT_DOUBLE_EQ(options.settings().minimumPitch, 80.0);
    EXPECT_TRUE(options.keepMean);
}

}  // namespace
}  // namespace prosodb::cli
