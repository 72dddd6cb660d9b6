// tests/app/pipeline/analyse_test.cpp: `prosodb analyse` through the pipeline (tracks stored with
// their settings, re-runs, replacement, failures leaving the corpus unchanged) and `prosodb pitch`
// / `prosodb intensity` through the program.
#include "app/pipeline/analyse.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/pipeline/import_audio.h"
#include "db/corpus.h"
#include "db/session_store.h"
#include "db/track_store.h"
#include "schema/error.h"
#include "tests/support/cli_runner.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"
#include "tests/support/voice.h"
#include "tests/support/vowel_synth.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class AnalyseTest : public ::testing::Test {
protected:
    void SetUp() override {
        corpusPath = dir / "c.prosodb";
        db::Corpus::create(corpusPath);
    }
    fs::path voice(const std::string& name, double f0, int rate = 16000) {
        const auto v =
            testing::synthVoice({{0.1, 0, 0}, {0.8, f0, f0, 1.0}, {0.1, 0, 0}}, rate, 30.0);
        const auto path = dir / name;
        testing::writeAudio(path, std::vector<float>(v.samples.begin(), v.samples.end()), rate, 1);
        return path;
    }
    void import(const std::vector<fs::path>& files, bool embed = false) {
        db::Corpus c = db::Corpus::open(corpusPath);
        pipeline::AudioImportOptions options;
        options.embed = embed;
        pipeline::importAudio(c, files, options);
    }
    // The median of a stored f0 track's voiced frames.
    static double voicedMedian(const schema::Track& t) {
        std::vector<double> v;
        for (double f : t.values)
            if (f > 0) v.push_back(f);
        if (v.empty()) return 0.0;
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    }

    // 1 s of /a/ with resonators at 730, 1090, 2440, 3400 and 4400 Hz.
    fs::path vowel(const std::string& name) {
        const auto v = testing::synthVowels(
            {{1.0, 120, 110, {{730, 80}, {1090, 90}, {2440, 120}, {3400, 200}, {4400, 250}}, {}}},
            16000, 30.0);
        const auto path = dir / name;
        testing::writeAudio(path, std::vector<float>(v.begin(), v.end()), 16000, 1);
        return path;
    }
    // The median of column k of a stored formant track over the frames that have it.
    static double columnMedian(const schema::Track& t, int k) {
        std::vector<double> v;
        for (std::int64_t f = 0; f < t.frames(); ++f) {
            const double x = t.values[static_cast<std::size_t>(f * t.columns + k)];
            if (std::isfinite(x)) v.push_back(x);
        }
        if (v.empty()) return 0.0;
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    }

    testing::TempDir dir;
    fs::path corpusPath;
};

TEST_F(AnalyseTest, FormantsAreStoredAsFmAndBwWithOneColumnPerFormant) {
    import({vowel("a.wav")});
    db::Corpus c = db::Corpus::open(corpusPath);
    pipeline::AnalyseOptions options;
    options.f0 = options.intensity = false;
    options.formants = true;
    const auto report = pipeline::analyseCorpus(c, options);
    EXPECT_EQ(report.written, 2u);
    const auto b = c.sessions().findBundle("0000", "a");
    ASSERT_TRUE(b);
    EXPECT_FALSE(c.tracks().find(b->id, "f0"));
    const auto fm = c.tracks().find(b->id, "fm");
    const auto bw = c.tracks().find(b->id, "bw");
    ASSERT_TRUE(fm && bw);
    EXPECT_EQ(fm->algorithm, "praat-burg");
    EXPECT_EQ(fm->columns, 5);
    EXPECT_EQ(bw->columns, 5);
    EXPECT_EQ(fm->unit, "Hz");
    EXPECT_DOUBLE_EQ(fm->frameRate, 160.0);  // 1 / 6.25 ms
    EXPECT_EQ(fm->frames(), 152);
    EXPECT_EQ(json::parse(fm->settings)["formant_ceiling"], 5500.0);
    EXPECT_NEAR(columnMedian(*fm, 0), 730.0, 40.0);
    EXPECT_NEAR(columnMedian(*fm, 1), 1090.0, 60.0);
    EXPECT_GT(columnMedian(*bw, 0), 0.0);
}

TEST_F(AnalyseTest, FormantsWithTheSameSettingsAreUpToDateAndOtherCeilingsReplaceThem) {
    import({vowel("a.wav")});
    db::Corpus c = db::Corpus::open(corpusPath);
    pipeline::AnalyseOptions options;
    options.f0 = options.intensity = false;
    options.formants = true;
    pipeline::analyseCorpus(c, options);
    const auto again = pipeline::analyseCorpus(c, options);
    EXPECT_EQ(again.written, 0u);
    EXPECT_EQ(again.unchanged, 2u);
    options.formantSettings.ceiling = 5000.0;
    options.formantSettings.maxFormants = 5.5;
    EXPECT_EQ(pipeline::analyseCorpus(c, options).written, 2u);
    const auto fm = c.tracks().find(c.sessions().findBundle("0000", "a")->id, "fm");
    EXPECT_EQ(fm->columns, 6);
    EXPECT_EQ(json::parse(fm->settings)["formant_ceiling"], 5000.0);
}

TEST_F(AnalyseTest, AnImportedFmTrackIsReplacedOnlyWhenAllowed) {
    import({vowel("a.wav")});
    db::Corpus c = db::Corpus::open(corpusPath);
    schema::Track imported;
    imported.bundleId = c.sessions().findBundle("0000", "a")->id;
    imported.name = "fm";
    imported.columns = 4;
    imported.frameRate = 200;
    imported.algorithm = "ssff-import";
    imported.values.assign(400, 500.0);
    c.tracks().put(imported);
    pipeline::AnalyseOptions options;
    options.f0 = options.intensity = false;
    options.formants = true;
    try {
        pipeline::analyseCorpus(c, options);
        ADD_FAILURE() << "the imported fm was replaced";
    } catch (const schema::Error& e) {
        EXPECT_NE(std::string(e.what()).find("ssff-import"), std::string::npos) << e.what();
    }
    EXPECT_EQ(c.tracks().find(imported.bundleId, "fm")->algorithm, "ssff-import");
    EXPECT_FALSE(c.tracks().find(imported.bundleId, "bw"));
    options.replaceOtherFormants = true;
    EXPECT_EQ(pipeline::analyseCorpus(c, options).written, 2u);
    EXPECT_EQ(c.tracks().find(imported.bundleId, "fm")->algorithm, "praat-burg");
}

TEST_F(AnalyseTest, BadFormantSettingsAreRejectedBeforeAnythingIsStored) {
    import({vowel("a.wav")});
    db::Corpus c = db::Corpus::open(corpusPath);
    pipeline::AnalyseOptions options;
    options.formants = true;
    options.formantSettings.windowLength = -1.0;
    EXPECT_THROW(pipeline::analyseCorpus(c, options), schema::Error);
    EXPECT_TRUE(c.tracks().list().empty());
}

TEST_F(AnalyseTest, AnalyseCommandWithFormantsOnlyStoresFmAndBw) {
    import({vowel("a.wav")});
    const auto r = testing::runCli({"analyse", corpusPath.string(), "--formants",
                                    "--formant-ceiling", "5000", "--max-formants", "4"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("2 tracks written"), std::string::npos) << r.err;
    db::Corpus c = db::Corpus::open(corpusPath);
    const auto b = c.sessions().findBundle("0000", "a");
    EXPECT_FALSE(c.tracks().find(b->id, "f0"));
    EXPECT_EQ(c.tracks().find(b->id, "fm")->columns, 4);
}

TEST_F(AnalyseTest, StoresF0AndIntensityWithTheirAlgorithmAndSettings) {
    import({voice("a.wav", 120), voice("b.wav", 210)});
    db::Corpus c = db::Corpus::open(corpusPath);
    const auto report = pipeline::analyseCorpus(c, {});
    EXPECT_EQ(report.bundles, 2u);
    EXPECT_EQ(report.written, 4u);
    const auto b = c.sessions().findBundle("0000", "b");
    ASSERT_TRUE(b);
    const auto f0 = c.tracks().find(b->id, "f0");
    ASSERT_TRUE(f0);
    EXPECT_EQ(f0->algorithm, "praat-ac");
    EXPECT_EQ(f0->unit, "Hz");
    EXPECT_DOUBLE_EQ(f0->frameRate, 100.0);
    EXPECT_EQ(json::parse(f0->settings)["pitch_floor"], 75.0);
    EXPECT_NEAR(voicedMedian(*f0), 210.0, 1.0);
    const auto intensity = c.tracks().find(b->id, "intensity");
    ASSERT_TRUE(intensity);
    EXPECT_EQ(intensity->algorithm, "praat-intensity");
    EXPECT_DOUBLE_EQ(intensity->frameRate, 125.0);
}

TEST_F(AnalyseTest, RerunningWithTheSameSettingsWritesNothing) {
    import({voice("a.wav", 120)});
    db::Corpus c = db::Corpus::open(corpusPath);
    pipeline::analyseCorpus(c, {});
    const auto again = pipeline::analyseCorpus(c, {});
    EXPECT_EQ(again.written, 0u);
    EXPECT_EQ(again.unchanged, 2u);
}

TEST_F(AnalyseTest, OtherSettingsReplaceTheTrack) {
    import({voice("a.wav", 120)});
    db::Corpus c = db::Corpus::open(corpusPath);
    pipeline::analyseCorpus(c, {});
    pipeline::AnalyseOptions options;
    options.intensity = false;
    options.pitch.timeStep = 0.005;
    const auto report = pipeline::analyseCorpus(c, options);
    EXPECT_EQ(report.written, 1u);
    const auto f0 = c.tracks().find(c.sessions().findBundle("0000", "a")->id, "f0");
    EXPECT_DOUBLE_EQ(f0->frameRate, 200.0);
}

TEST_F(AnalyseTest, EmbeddedMediaIsAnalysedLikeAFile) {
    import({voice("e.wav", 150)}, true);
    db::Corpus c = db::Corpus::open(corpusPath);
    pipeline::analyseCorpus(c, {});
    EXPECT_NEAR(voicedMedian(*c.tracks().find(c.sessions().findBundle("0000", "e")->id, "f0")),
                150.0, 1.0);
}

TEST_F(AnalyseTest, TheBundlePatternSelectsBundles) {
    import({voice("a.wav", 120), voice("b.wav", 210)});
    db::Corpus c = db::Corpus::open(corpusPath);
    pipeline::AnalyseOptions options;
    options.bundlePattern = "/b$";
    EXPECT_EQ(pipeline::analyseCorpus(c, options).bundles, 1u);
    EXPECT_FALSE(c.tracks().find(c.sessions().findBundle("0000", "a")->id, "f0"));
}

TEST_F(AnalyseTest, SeveralJobsStoreTheSameTracksAsOne) {
    import({voice("a.wav", 120), voice("b.wav", 210), voice("c.wav", 95, 44100)});
    db::Corpus c = db::Corpus::open(corpusPath);
    pipeline::AnalyseOptions one;
    pipeline::analyseCorpus(c, one);
    std::vector<std::vector<double>> before;
    for (const auto& b : c.sessions().bundles())
        before.push_back(c.tracks().find(b.id, "f0")->values);
    pipeline::AnalyseOptions three = one;
    three.jobs = 3;
    three.pitch.timeStep = 0.01;  // other settings, so the tracks are recomputed
    pipeline::analyseCorpus(c, three);
    std::size_t i = 0;
    for (const auto& b : c.sessions().bundles())
        EXPECT_EQ(c.tracks().find(b.id, "f0")->values, before[i++]);
}

TEST_F(AnalyseTest, WhatProgressThrowsWithSeveralJobsStopsTheWorkersAndStoresNothing) {
    import({voice("a.wav", 120), voice("b.wav", 210), voice("c.wav", 95)});
    db::Corpus c = db::Corpus::open(corpusPath);
    pipeline::AnalyseOptions options;
    options.jobs = 2;
    struct Stop {};
    EXPECT_THROW(
        pipeline::analyseCorpus(c, options,
                                [](std::size_t, std::size_t, const std::string&) { throw Stop{}; }),
        Stop);
    EXPECT_TRUE(c.tracks().list().empty());
}

TEST_F(AnalyseTest, MissingMediaFailsAndLeavesTheCorpusUnchanged) {
    const auto a = voice("a.wav", 120), b = voice("b.wav", 210);
    import({a, b});
    fs::remove(b);
    db::Corpus c = db::Corpus::open(corpusPath);
    EXPECT_THROW(pipeline::analyseCorpus(c, {}), schema::Error);
    EXPECT_TRUE(c.tracks().list().empty());
}

TEST_F(AnalyseTest, ABadBundlePatternIsRejected) {
    db::Corpus c = db::Corpus::open(corpusPath);
    pipeline::AnalyseOptions options;
    options.bundlePattern = "(";
    EXPECT_THROW(pipeline::analyseCorpus(c, options), schema::Error);
}

TEST_F(AnalyseTest, PitchCommandPrintsPraatsFrameTimesAndF0AsCsv) {
    const auto r = testing::runCli({"pitch", voice("a.wav", 120).string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // 1.0 s at 16 kHz, 75 Hz floor: 97 frames from 0.02 s, 10 ms apart.
    EXPECT_EQ(r.out.rfind("time,f0\n0.020000000,", 0), 0u) << r.out.substr(0, 60);
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 98);
}

TEST_F(AnalyseTest, IntensityCommandPrintsJsonWithTheSettings) {
    const auto r = testing::runCli(
        {"intensity", voice("a.wav", 120).string(), "--format", "json", "--minimum-pitch", "200"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json out = json::parse(r.out);
    EXPECT_EQ(out["settings"]["minimum_pitch"], 200.0);
    EXPECT_DOUBLE_EQ(out["time_step"].get<double>(), 0.004);
    EXPECT_EQ(out["time"].size(), out["intensity"].size());
}

TEST_F(AnalyseTest, PitchCommandRejectsAnUnknownMethodAsBadUsage) {
    const auto r = testing::runCli({"pitch", voice("a.wav", 120).string(), "--method", "yin"});
    EXPECT_EQ(r.exitCode, 2);
}

TEST_F(AnalyseTest, AnalyseCommandTwiceReportsTheTracksUpToDate) {
    import({voice("a.wav", 120)});
    ASSERT_EQ(testing::runCli({"analyse", corpusPath.string()}).exitCode, 0);
    const auto r = testing::runCli({"analyse", corpusPath.string(), "--jobs", "2"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.err.find("0 tracks written, 2 already up to date"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace prosodb

namespace prosodb {
namespace {

// Two speakers, m (male) and f (female, as "Female"), and one without metadata, a vowel each.
class SpeakerSettingsTest : public AnalyseTest {
protected:
    void SetUp() override {
        AnalyseTest::SetUp();
        db::Corpus c = db::Corpus::open(corpusPath);
        for (const char* speaker : {"m", "f", "x"}) {
            pipeline::AudioImportOptions options;
            options.session = std::string("s_") + speaker;
            options.speaker = speaker;
            pipeline::importAudio(c, {vowel(std::string(speaker) + ".wav")}, options);
        }
        const std::vector<schema::Speaker> metadata{{0, "m", R"({"sex":"m","age":40})"},
                                                    {0, "f", R"({"sex":"Female"})"}};
        c.sessions().setSpeakerMetadata(metadata, false);
    }
    json settingsOf(db::Corpus& c, const std::string& speaker, const std::string& track) {
        const auto b = c.sessions().findBundle("s_" + speaker, speaker);
        return json::parse(c.tracks().find(b->id, track)->settings);
    }
};

TEST_F(SpeakerSettingsTest, EachSpeakerGetsPraatsCeilingAndPitchRangeForItsSex) {
    db::Corpus c = db::Corpus::open(corpusPath);
    pipeline::AnalyseOptions options;
    options.intensity = false;
    options.formants = true;
    const auto report = pipeline::analyseCorpus(c, options);
    EXPECT_EQ(settingsOf(c, "m", "fm")["formant_ceiling"], 5000.0);
    EXPECT_EQ(settingsOf(c, "f", "fm")["formant_ceiling"], 5500.0);
    EXPECT_EQ(settingsOf(c, "x", "fm")["formant_ceiling"], 5500.0);  // The option's default.
    EXPECT_EQ(settingsOf(c, "m", "f0")["pitch_floor"], 75.0);
    EXPECT_EQ(settingsOf(c, "m", "f0")["pitch_ceiling"], 300.0);
    EXPECT_EQ(settingsOf(c, "f", "f0")["pitch_floor"], 100.0);
    EXPECT_EQ(settingsOf(c, "f", "f0")["pitch_ceiling"], 500.0);
    ASSERT_EQ(report.speakers.size(), 3u);
    EXPECT_EQ(report.speakers[0].speaker, "f");
    EXPECT_EQ(report.speakers[0].sex, pipeline::SpeakerSex::kFemale);
    EXPECT_EQ(report.speakers[2].from, "options (sex unknown)");
}

TEST_F(SpeakerSettingsTest, OptionsGivenWinOverTheSpeakersSex) {
    db::Corpus c = db::Corpus::open(corpusPath);
    pipeline::AnalyseOptions options;
    options.intensity = false;
    options.formants = true;
    options.formantSettings.ceiling = 6000.0;
    options.formantCeilingGiven = true;
    pipeline::analyseCorpus(c, options);
    EXPECT_EQ(settingsOf(c, "m", "fm")["formant_ceiling"], 6000.0);
    EXPECT_EQ(settingsOf(c, "m", "f0")["pitch_ceiling"], 300.0);  // Not given: from the sex.
    options.speakerSettings = false;
    options.formantCeilingGiven = false;
    pipeline::analyseCorpus(c, options);
    EXPECT_EQ(settingsOf(c, "m", "f0")["pitch_ceiling"], 600.0);
}

TEST(SpeakerSex, MetadataSpellingsAreRecognisedAndOthersAreUnknown) {
    EXPECT_EQ(pipeline::speakerSex(R"({"sex":"M"})"), pipeline::SpeakerSex::kMale);
    EXPECT_EQ(pipeline::speakerSex(R"({"gender":"woman"})"), pipeline::SpeakerSex::kFemale);
    EXPECT_EQ(pipeline::speakerSex(R"({"sex":"d"})"), pipeline::SpeakerSex::kUnknown);
    EXPECT_EQ(pipeline::speakerSex("not json"), pipeline::SpeakerSex::kUnknown);
    EXPECT_FALSE(pipeline::speakerDefaults(pipeline::SpeakerSex::kUnknown));
    EXPECT_EQ(pipeline::speakerDefaults(pipeline::SpeakerSex::kMale)->formantCeiling, 5000.0);
}

TEST_F(SpeakerSettingsTest, TheCommandSaysWhichSettingsEachSpeakerGot) {
    const auto r = testing::runCli({"analyse", corpusPath.string(), "--formants"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("speaker m (1 bundle), formant ceiling 5000 Hz (formant ceiling from "
                         "sex m"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("speaker x (1 bundle), formant ceiling 5500 Hz (options (sex unknown))"),
              std::string::npos)
        << r.err;
}

}  // namespace
}  // namespace prosodb
