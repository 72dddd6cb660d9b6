// tests/app/pipeline/synth_mocap_test.cpp: synthetic motion capture from phoneme timings, end to
// end through import, align and fit.
#include "app/pipeline/synth_mocap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/pipeline/fit_take.h"
#include "app/pipeline/import_textgrid.h"
#include "app/pipeline/phone_labels.h"
#include "app/pipeline/rig_lookup.h"
#include "db/corpus.h"
#include "db/take_store.h"
#include "db/track_store.h"
#include "fitting/head_alignment.h"
#include "fitting/noise_estimate.h"
#include "fitting/rigid_tracker.h"
#include "importers/c3d_reader.h"
#include "importers/params_csv.h"
#include "schema/error.h"
#include "tests/support/cli_runner.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;
using testing::runCli;

const fs::path kGrid = fs::path(PROSODB_FIXTURES) / "about_become.TextGrid";

const fitting::FaceRig& rig() {
    static const fitting::FaceRig r(pipeline::loadRig("default"));
    return r;
}

const fitting::Coarticulation& model() {
    static const fitting::Coarticulation m(pipeline::loadVisemeTargets("default"));
    return m;
}

// A take without noise, head motion or dropouts: the virtual markers as rendered.
pipeline::SynthMocap clean(const std::string& condition = "normal") {
    pipeline::SynthMocapOptions o;
    o.noiseMm = 0;
    o.dropoutRate = 0;
    o.headRotationDeg = 0;
    o.headTranslationMm = 0;
    o.condition = condition;
    return pipeline::synthesiseMocap(rig(), model(), pipeline::readPhoneLabels(kGrid).segments, o);
}

// Distance (mm) between two markers of the take at time t (seconds).
double distance(const schema::MocapTake& take,
                const std::string& a,
                const std::string& b,
                double t) {
    const auto f = static_cast<std::size_t>(std::lround((t - take.audioOffset) * take.frameRate));
    const auto index = [&](const std::string& name) {
        return static_cast<std::size_t>(
            std::find(take.markerNames.begin(), take.markerNames.end(), name) -
            take.markerNames.begin());
    };
    const float* p = take.positions.data() + (f * take.markerCount() + index(a)) * 3;
    const float* q = take.positions.data() + (f * take.markerCount() + index(b)) * 3;
    return std::sqrt(std::pow(p[0] - q[0], 2) + std::pow(p[1] - q[1], 2) +
                     std::pow(p[2] - q[2], 2));
}

TEST(SynthMocapTest, TheDefaultTargetsCoverTheCmuPhonemeSet) {
    for (const char* p :
         {"AA", "AE", "AH", "AO", "AW", "AY", "B",  "CH", "D", "DH", "EH", "ER", "EY",
          "F",  "G",  "HH", "IH", "IY", "JH", "K",  "L",  "M", "N",  "NG", "OW", "OY",
          "P",  "R",  "S",  "SH", "T",  "TH", "UH", "UW", "V", "W",  "Y",  "Z",  "ZH"})
        EXPECT_NE(model().find(p), nullptr) << p;
}

TEST(SynthMocapTest, BilabialsCloseTheLipsInTheRenderedMarkers) {
    const pipeline::SynthMocap s = clean();
    const double rest = distance(s.take, "sk:MUL", "sk:MLL", 0.1);
    // The B of "about" (0.58-0.66 s), and the B (1.30-1.37) and M (1.66-1.76) of "become".
    for (double t : {0.62, 1.335, 1.71})
        EXPECT_LT(std::abs(distance(s.take, "sk:MUL", "sk:MLL", t) - rest), 1.5) << t;
    // The open vowels between them part the lips by far more.
    EXPECT_GT(distance(s.take, "sk:MUL", "sk:MLL", 0.76) - rest, 8.0);
    EXPECT_GT(distance(s.take, "sk:MUL", "sk:MLL", 1.59) - rest, 6.0);
}

TEST(SynthMocapTest, StressedAhOpensTheJawMoreThanUnstressedAh) {
    const schema::ParamTrajectory t = clean().truth;
    const auto jaw = [&](double time) {
        return t.values[static_cast<std::size_t>(std::lround(time * 120))][0];
    };
    EXPECT_GT(jaw(1.59), 1.3 * jaw(0.54));  // AH1 of "become" against AH0 of "about".
}

TEST(SynthMocapTest, LoudSpeechMovesTheJawMoreAndSoftSpeechLess) {
    const auto peak = [](const pipeline::SynthMocap& s) {
        double p = 0;
        for (const auto& v : s.truth.values) p = std::max(p, v[0]);
        return p;
    };
    const double normal = peak(clean()), loud = peak(clean("loud")), soft = peak(clean("soft"));
    EXPECT_NEAR(loud / normal, 1.25, 0.02);
    EXPECT_NEAR(soft / normal, 0.75, 0.02);
}

TEST(SynthMocapTest, TheSameSeedGivesTheSameTakeAndAnotherSeedAnother) {
    const auto segments = pipeline::readPhoneLabels(kGrid).segments;
    pipeline::SynthMocapOptions o;
    const auto a = pipeline::synthesiseMocap(rig(), model(), segments, o);
    const auto b = pipeline::synthesiseMocap(rig(), model(), segments, o);
    o.seed = 2;
    const auto c = pipeline::synthesiseMocap(rig(), model(), segments, o);
    EXPECT_EQ(a.take.positions, b.take.positions);
    EXPECT_EQ(a.take.valid, b.take.valid);
    EXPECT_NE(a.take.positions, c.take.positions);
}

TEST(SynthMocapTest, TheReferenceObjectStaysStillToWithinItsNoise) {
    pipeline::SynthMocapOptions o;
    o.noiseMm = 0.1;
    const auto s =
        pipeline::synthesiseMocap(rig(), model(), pipeline::readPhoneLabels(kGrid).segments, o);
    ASSERT_EQ(s.objectMarkers.size(), 4u);
    const double first = distance(s.take, "obj:A", "obj:B", 0.0);
    EXPECT_NEAR(first, 45.0, 0.6);
    EXPECT_NEAR(distance(s.take, "obj:A", "obj:B", 2.0), first, 0.8);
    EXPECT_GT(s.neutralFrames, 30);
    EXPECT_LT(s.neutralFrames, 61);
}

TEST(SynthMocapTest, TheBundlesPhonemeLevelGivesTheTextGridsSegments) {
    testing::TempDir dir;
    db::CreateOptions create;
    create.hierarchy = schema::HierarchyDef{};
    create.hierarchy.levels = {schema::LevelDef{
        "Phoneme", schema::LevelType::kSegment, {schema::AttributeDef{"Phoneme", {}, {}}}}};
    db::Corpus corpus = db::Corpus::create(dir / "c.prosodb", create);
    fs::copy_file(kGrid, dir / "about_become.TextGrid");
    testing::writeAudio(dir / "about_become.wav", testing::sine(200, 16000, 16000 * 22 / 10), 16000,
                        1);
    pipeline::TextGridImportOptions options;
    options.tierMap = {"phones=Phoneme"};
    options.createLevels = true;  // The words tier gets a level of its own.
    pipeline::importTextGrids(corpus, {dir / "about_become.TextGrid"}, options);
    const auto fromBundle = pipeline::readBundlePhones(corpus, "", "about_become");
    const auto fromGrid = pipeline::readPhoneLabels(kGrid);
    ASSERT_EQ(fromBundle.segments.size(), fromGrid.segments.size());
    for (std::size_t i = 0; i < fromGrid.segments.size(); ++i) {
        const std::string expected =
            fromGrid.segments[i].label == "sil" ? "" : fromGrid.segments[i].label;
        EXPECT_EQ(fromBundle.segments[i].label == "sil" ? "" : fromBundle.segments[i].label,
                  expected)
            << i;
        EXPECT_EQ(fromBundle.segments[i].stress, fromGrid.segments[i].stress) << i;
        EXPECT_NEAR(fromBundle.segments[i].start, fromGrid.segments[i].start, 1.0 / 16000) << i;
        EXPECT_NEAR(fromBundle.segments[i].end, fromGrid.segments[i].end, 1.0 / 16000) << i;
    }
}

TEST(SynthMocapTest, AnUnknownPhonemeIsRefusedNamingTheTierAndInterval) {
    testing::TempDir dir;
    std::ifstream in(kGrid);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("\"AW1\""), 5, "\"QQ1\"");
    std::ofstream(dir / "bad.TextGrid") << text;
    try {
        pipeline::checkPhoneLabels(pipeline::readPhoneLabels(dir / "bad.TextGrid"), model());
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_NE(std::string(e.what()).find("tier \"phones\" interval 4"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("\"QQ\""), std::string::npos) << e.what();
    }
}

TEST(SynthMocapTest, TheThesisLabFileGivesArpabetSegmentsWithPausesAsRest) {
    const auto labels = pipeline::readPhoneLabels(fs::path(PROSODB_FIXTURES) / "a01.lab");
    ASSERT_GE(labels.segments.size(), 47u);
    EXPECT_EQ(labels.segments[0].label, "M");  // "m", 2.137369-2.234768 s.
    EXPECT_DOUBLE_EQ(labels.segments[0].start, 2.137369);
    EXPECT_DOUBLE_EQ(labels.segments[0].end, 2.234768);
    EXPECT_EQ(labels.segments[1].label, "EH");  // Radio vowels carry no stress of their own.
    EXPECT_EQ(labels.segments[1].stress, -1);
    EXPECT_EQ(labels.segments[4].label, "");  // "pau".
    EXPECT_NE(labels.origins[0].find("a01.lab:5"), std::string::npos) << labels.origins[0];
    EXPECT_NO_THROW(pipeline::checkPhoneLabels(labels, model()));
}

TEST(SynthMocapTest, ALabFileWhoseTimesGoBackwardsFailsNamingTheLine) {
    testing::TempDir dir;
    std::ofstream(dir / "bad.lab")
        << "signal bad\nnfields 1\n#\n\t0.5\t125\tH#\n\t0.6\t125\tb\n\t0.55\t125\taa\n";
    try {
        pipeline::readPhoneLabels(dir / "bad.lab");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_NE(std::string(e.what()).find("bad.lab:6"), std::string::npos) << e.what();
    }
}

class SynthMocapCliTest : public ::testing::Test {
protected:
    testing::TempDir dir;
};

TEST_F(SynthMocapCliTest, TheWrittenTakeIsMarkedSyntheticAndSaysSo) {
    const auto c3d = dir / "take.c3d";
    const auto r = runCli({"synth-mocap", kGrid.string(), "--rig", "default", "-o", c3d.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("SYNTHETIC"), std::string::npos) << r.err;
    const importers::C3dData data = importers::readC3d(c3d);
    const auto note = pipeline::syntheticNote(data);
    ASSERT_TRUE(note.has_value());
    EXPECT_NE(note->find("prosodb synth-mocap"), std::string::npos) << *note;
    EXPECT_EQ(data.points(), 79u);  // 75 rig markers and the 4-marker reference object.
    EXPECT_DOUBLE_EQ(data.frameRate, 120.0);
    EXPECT_EQ(data.frames, 265);
}

TEST_F(SynthMocapCliTest, AMalformedTextGridFailsNamingTheFileAndLine) {
    const auto bad = dir / "bad.TextGrid";
    std::ofstream(bad)
        << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0\nxmax = 1\ntiers? "
           "<exists>\n"
           "size = 1\nitem []:\n    item [1]:\n        class = \"IntervalTier\"\n        name = "
           "\"phones\"\n"
           "        xmin = 0\n        xmax = 1\n        intervals: size = 1\n        intervals "
           "[1]:\n"
           "            xmin = 0.8\n            xmax = 0.2\n            text = \"AA1\"\n";
    const auto r = runCli({"synth-mocap", bad.string(), "-o", (dir / "x.c3d").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find(bad.string() + ":1"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.c3d"));
}

TEST_F(SynthMocapCliTest, NoLabelsAndNoBundleIsBadUsage) {
    const auto r = runCli({"synth-mocap", "-o", (dir / "x.c3d").string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;
}

TEST_F(SynthMocapCliTest, AnUnknownConditionIsRefusedListingTheKnownOnes) {
    const auto r = runCli(
        {"synth-mocap", kGrid.string(), "-o", (dir / "x.c3d").string(), "--condition", "shouted"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("loud"), std::string::npos) << r.err;
}

// The whole chain a user runs: synthesise, import, align on the jig with the object's noise,
// fit; the RMS error (parameter units) of each fitted parameter track against the truth.
std::array<double, fitting::kRigParameters> recover(const fs::path& dir, const std::string& noise) {
    std::array<double, fitting::kRigParameters> rms{};
    const std::string corpus = (dir / "c.prosodb").string();
    EXPECT_EQ(runCli({"init", corpus}).exitCode, 0);
    testing::writeAudio(dir / "talk.wav", testing::sine(200, 16000, 16000 * 22 / 10), 16000, 1);
    EXPECT_EQ(runCli({"import", "audio", corpus, (dir / "talk.wav").string()}).exitCode, 0);
    const auto c3d = dir / "take.c3d", truthCsv = dir / "truth.csv";
    const auto s = runCli({"synth-mocap", kGrid.string(), "-o", c3d.string(), "--truth",
                           truthCsv.string(), "--noise", noise, "--seed", "3", "--format", "json"});
    EXPECT_EQ(s.exitCode, 0) << s.err;
    const auto summary = nlohmann::json::parse(s.out);
    EXPECT_EQ(runCli({"import", "mocap", corpus, c3d.string(), "--bundle", "talk"}).exitCode, 0);
    const auto a = runCli({"align", corpus, "--take", "1", "--neutral-end",
                           std::to_string(summary["neutral_frames"].get<int>()), "--noise-object",
                           "obj:A,obj:B,obj:C,obj:D"});
    EXPECT_EQ(a.exitCode, 0) << a.err;
    const auto f = runCli({"fit", corpus, "--take", "2"});
    EXPECT_EQ(f.exitCode, 0) << f.err;

    const schema::ParamTrajectory truth = importers::readParamsCsv(truthCsv);
    db::Corpus c = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
    const schema::RowId bundle = c.takes().get(2).bundleId;
    const auto& names = fitting::rigParameterNames();
    for (std::size_t j = 0; j < names.size(); ++j) {
        const auto track = c.tracks().find(bundle, "param:" + names[j]);
        EXPECT_TRUE(track.has_value()) << names[j];
        if (!track || track->values.size() != truth.values.size()) return {};
        double sum = 0;
        for (std::size_t r = 0; r < truth.values.size(); ++r)
            sum += std::pow(track->values[r] - truth.values[r][j], 2);
        rms[j] = std::sqrt(sum / static_cast<double>(truth.values.size()));
    }
    return rms;
}

// Measured on this take fitted in memory (seed 3, head pose refitted): OPEN_JAW 0.0014, ORB_ORIS
// 0.034, the largest MENTALIS 0.091; the errors scale with the noise (a tenth of it gives a
// tenth of them), so the fit is noise-limited.
TEST_F(SynthMocapCliTest, ImportAlignAndFitRecoverTheTruthAtAFifthOfAMillimetreOfNoise) {
    const auto rms = recover(dir.path(), "0.2");
    for (std::size_t j = 0; j < rms.size(); ++j) {
        const double bound = j == 0 ? 0.01 : (j == 3 ? 0.08 : 0.15);
        EXPECT_LT(rms[j], bound) << fitting::rigParameterNames()[j];
        EXPECT_GT(rms[j], 0.0) << fitting::rigParameterNames()[j];
    }
}

// The demo's path: a synthesised take (head motion, 0.2 mm noise, dropouts, the still object)
// aligned on the jig with the object's noise, the rig calibrated on its neutral stretch. The
// object is not part of the face, so the calibrated rig leaves it out, and the frame error
// meets the noise floor.
TEST(SynthMocapFitTest, ACalibratedFitOfAnAlignedTakeLeavesTheObjectOutAndMeetsTheNoiseFloor) {
    pipeline::SynthMocapOptions o;
    o.seed = 3;
    const auto s =
        pipeline::synthesiseMocap(rig(), model(), pipeline::readPhoneLabels(kGrid).segments, o);
    fitting::RigidTrackOptions track;
    track.neutralEnd = s.neutralFrames;
    const auto head = fitting::trackRigid(
        s.take, fitting::markerIndices(s.take, fitting::defaultHeadReference()), track);
    const auto noise = fitting::estimateNoise(
        fitting::trackRigid(s.take, fitting::markerIndices(s.take, s.objectMarkers), track));
    schema::MocapTake aligned = fitting::applyHeadTrack(s.take, head);
    aligned.settings =
        nlohmann::json{{"noise_object", s.objectMarkers}, {"noise_mm", {{"rms", noise.rms}}}}
            .dump();
    pipeline::FitOptions options;
    options.calibrate = true;
    options.calibrateEnd = s.neutralFrames;
    const pipeline::TakeFitResult r = pipeline::fitMocapTake(aligned, rig().definition(), options);
    EXPECT_EQ(r.rig.markers.size(), rig().markerCount());
    for (const auto& v : r.rig.markers) EXPECT_NE(v.name.rfind("obj:", 0), 0u) << v.name;
    ASSERT_TRUE(r.noiseFloorMm);
    double sum = 0;
    for (std::int64_t f = 0; f < r.fit.frames; ++f) sum += r.fit.error(f, 1);
    EXPECT_NEAR(sum / static_cast<double>(r.fit.frames) / *r.noiseFloorMm, 1.0, 0.1);
}

TEST_F(SynthMocapCliTest, ImportAlignAndFitRecoverTheTruthAtAFiftiethOfAMillimetreOfNoise) {
    const auto rms = recover(dir.path(), "0.02");
    for (std::size_t j = 0; j < rms.size(); ++j) {
        const double bound = j == 0 ? 0.001 : (j == 3 ? 0.008 : 0.015);
        EXPECT_LT(rms[j], bound) << fitting::rigParameterNames()[j];
    }
}

}  // namespace
}  // namespace prosodb
