// tests/app/analysis/track_extraction_test.cpp: track names resolved per bundle and emuR's
// get_trackdata rules, on synthetic tracks of known values and on the ae database's SSFF tracks
// (frames read off the files by hand).
#include "app/analysis/track_extraction.h"

#include <cmath>
#include <optional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/pipeline/take_measures.h"
#include "db/fit_store.h"
#include "db/rig_store.h"
#include "db/take_store.h"
#include "fitting/marker_measure.h"
#include "tests/app/analysis/track_corpus.h"
#include "tests/db/eql/ae_fixture.h"
#include "tests/support/cli_runner.h"

namespace prosodb {
namespace {

using analysis::ExtractionOptions;
using analysis::TrackData;
using schema::ErrorKind;

// One 1 s bundle at 20 kHz. Phone segments (emuR times: start (s − 0.5)/20 ms, end (s + d +
// 0.5)/20):
//   b [0, 9.975] ms, a [99.975, 199.975], e [199.975, 249.975], s [299.975, 300.975];
// Tone H at 150.5 ms. Tracks: "ramp" at 200 Hz from 2.5 ms whose two columns are +t and −t
// (t in ms), so a frame's value is its own time; "edge" at 200 Hz from −0.025 ms holding k,
// whose frames 40 and 50 fall exactly on e's boundaries; "f0" at 100 Hz from 0 holding
// 100 + k with frames 12 and 13 unvoiced (0 Hz). A raw take and a head-aligned take (100 Hz,
// 50 ms after the audio starts) with markers sk:ULIP (y = 100 + f raw, f aligned) and sk:LLIP
// (y = 100 − f raw, −f aligned), ULIP unseen at frame 7; a fit of the aligned take with
// OPEN_JAW = 0.01 f and no markers at frame 5; lip_aperture stored from the aligned take.
class TrackExtractionTest : public ::testing::Test {
protected:
    void SetUp() override {
        db::CreateOptions create;
        create.hierarchy = testing::phoneToneHierarchy();
        corpus.emplace(db::Corpus::create(dir / "t.prosodb", create));
        schema::Session session;
        session.name = "s1";
        const schema::RowId sessionId = corpus->sessions().addSession(session);
        bundleId = testing::addPhoneBundle(
            *corpus, sessionId, "b1", 20000,
            {{"b", 0, 199}, {"a", 2000, 1999}, {"e", 4000, 999}, {"s", 6000, 19}}, {{"H", 3010}});
        std::vector<double> ramp, edge, f0;
        for (int k = 0; k < 200; ++k) {
            const double t = 2.5 + 5.0 * k;
            ramp.push_back(t);
            ramp.push_back(-t);
            edge.push_back(k);
        }
        for (int k = 0; k < 100; ++k) f0.push_back(k == 12 || k == 13 ? 0.0 : 100.0 + k);
        testing::putTrack(*corpus, bundleId, "ramp", 0.0025, 200, ramp, 2, "ms");
        testing::putTrack(*corpus, bundleId, "edge", -0.000025, 200, edge);
        testing::putTrack(*corpus, bundleId, "f0", 0.0, 100, f0, 1, "Hz");
        addTakesAndFit();
        engine.emplace(dir / "t.prosodb");
        source.emplace(*corpus);
    }

    void addTakesAndFit() {
        const int frames = 50;
        schema::MocapTake raw;
        raw.bundleId = bundleId;
        raw.name = "raw";
        raw.frameRate = 100;
        raw.audioOffset = 0.05;
        raw.frames = frames;
        raw.markerNames = {"sk:ULIP", "sk:LLIP"};
        for (int f = 0; f < frames; ++f) {
            for (float y : {100.0f + static_cast<float>(f), 100.0f - static_cast<float>(f)}) {
                raw.positions.insert(raw.positions.end(), {0.0f, y, 0.0f});
            }
            raw.valid.push_back(f == 7 ? 0 : 1);
            raw.valid.push_back(1);
        }
        raw.id = corpus->takes().add(raw);
        schema::MocapTake aligned = raw;
        aligned.name = "aligned";
        aligned.derivation = "head-aligned";
        aligned.sourceTakeId = raw.id;
        for (std::size_t i = 1; i < aligned.positions.size(); i += 3)
            aligned.positions[i] -= 100.0f;
        aligned.id = corpus->takes().add(aligned);

        schema::Rig rig;
        rig.name = "r";
        rig.json = "{}";
        rig.sha256 = std::string(64, 'b');
        schema::Fit fit;
        fit.takeId = aligned.id;
        fit.rigId = corpus->rigs().add(rig);
        fit.method = "lm";
        fit.frames = frames;
        for (int f = 0; f < frames; ++f) {
            for (int j = 0; j < 19; ++j) fit.values.push_back(j == 0 ? 0.01 * f : 0.0);
            fit.errors.push_back(0.1);
            fit.outcomes.push_back(f == 5 ? 2 : 0);
        }
        corpus->fits().add(fit);
        pipeline::storeTakeMeasures(*corpus, aligned.id,
                                    {fitting::parseMarkerMeasure("lip_aperture=sk:ULIP,sk:LLIP")});
    }

    TrackData extract(const std::string& eql,
                      const std::string& track,
                      const ExtractionOptions& options = {}) {
        return analysis::extractTrack(*source, engine->query(eql), track, options);
    }

    static ExtractionOptions cut(double at, int npoints = 1) {
        ExtractionOptions o;
        o.cut = at;
        o.npoints = npoints;
        return o;
    }
    static ExtractionOptions normalise(int n, double context = 0.0) {
        ExtractionOptions o;
        o.normalise = n;
        o.contextSeconds = context;
        return o;
    }

    ErrorKind failure(const std::string& eql,
                      const std::string& track,
                      const ExtractionOptions& options = {}) {
        try {
            extract(eql, track, options);
        } catch (const schema::Error& e) {
            lastError = e.what();
            return e.kind();
        }
        ADD_FAILURE() << track << " did not fail";
        return ErrorKind::kIo;
    }

    testing::TempDir dir;
    std::optional<db::Corpus> corpus;
    std::optional<db::eql::QueryEngine> engine;
    std::optional<analysis::TrackSource> source;
    schema::RowId bundleId = 0;
    std::string lastError;
};

TEST_F(TrackExtractionTest, FramesAreThoseWithinTheSegmentAsEmuRSelectsThem) {
    // 99.975 ≤ 2.5 + 5k ≤ 199.975: k = 20 (102.5 ms) … 39 (197.5 ms).
    const TrackData d = extract("Phone == a", "ramp:0");
    ASSERT_EQ(d.frames(), 20u);
    EXPECT_EQ(d.columns, 1);
    EXPECT_DOUBLE_EQ(d.timesOrig.front(), 102.5);
    EXPECT_DOUBLE_EQ(d.timesOrig.back(), 197.5);
    for (std::size_t f = 0; f < d.frames(); ++f) {
        EXPECT_EQ(d.row[f], 0u);
        EXPECT_NEAR(d.at(f, 0), d.timesOrig[f], 1e-9);
    }
}

TEST_F(TrackExtractionTest, FramesExactlyOnBothBoundariesAreInside) {
    const TrackData d = extract("Phone == e", "edge");
    ASSERT_EQ(d.frames(), 11u);  // frames 40 … 50
    EXPECT_EQ(d.at(0, 0), 40.0);
    EXPECT_EQ(d.at(10, 0), 50.0);
}

TEST_F(TrackExtractionTest, TimesRelAndNormAreMeasuredFromTheFirstFrame) {
    const TrackData d = extract("Phone == a", "ramp");
    ASSERT_EQ(d.frames(), 20u);
    EXPECT_EQ(d.columns, 2);
    EXPECT_DOUBLE_EQ(d.timesRel[0], 0.0);
    EXPECT_DOUBLE_EQ(d.timesRel[19], 95.0);
    EXPECT_DOUBLE_EQ(d.timesNorm[19], 1.0);
    EXPECT_NEAR(d.timesNorm[1], 5.0 / 95.0, 1e-12);
    EXPECT_NEAR(d.at(3, 1), -d.timesOrig[3], 1e-9);
}

TEST_F(TrackExtractionTest, ContextWidensTheSegmentOnBothSides) {
    ExtractionOptions o;
    o.contextSeconds = 0.01;
    const TrackData d = extract("Phone == a", "ramp:0", o);  // [89.975, 209.975]: k = 18 … 41
    ASSERT_EQ(d.frames(), 24u);
    EXPECT_DOUBLE_EQ(d.timesOrig.front(), 92.5);
    EXPECT_DOUBLE_EQ(d.timesOrig.back(), 207.5);
}

TEST_F(TrackExtractionTest, CutTakesTheFrameNearestTheCutTime) {
    // Midpoint 149.975 ms: 147.5 is 2.475 ms away, 152.5 is 2.525 ms away.
    const TrackData d = extract("Phone == a", "ramp:0", cut(0.5));
    ASSERT_EQ(d.frames(), 1u);
    EXPECT_DOUBLE_EQ(d.timesOrig[0], 147.5);
    EXPECT_DOUBLE_EQ(d.timesRel[0], 0.0);
    EXPECT_TRUE(std::isnan(d.timesNorm[0]));  // emuR: 0 / 0
}

TEST_F(TrackExtractionTest, OddNpointsAreCentredOnTheCutFrame) {
    const TrackData d = extract("Phone == a", "ramp:0", cut(0.5, 3));
    ASSERT_EQ(d.frames(), 3u);
    EXPECT_DOUBLE_EQ(d.timesOrig[0], 142.5);
    EXPECT_DOUBLE_EQ(d.timesOrig[1], 147.5);
    EXPECT_DOUBLE_EQ(d.timesOrig[2], 152.5);
}

TEST_F(TrackExtractionTest, EvenNpointsHaveOneFrameMoreAfterTheCut) {
    const TrackData d = extract("Phone == a", "ramp:0", cut(0.5, 4));
    ASSERT_EQ(d.frames(), 4u);
    EXPECT_DOUBLE_EQ(d.timesOrig.front(), 142.5);
    EXPECT_DOUBLE_EQ(d.timesOrig.back(), 157.5);
}

TEST_F(TrackExtractionTest, NpointsBeforeTheTrackStartsAreMissingNotInvented) {
    // b is [0, 9.975] ms; its start is nearest frame 0 (2.5 ms); 5 points reach k = −2 and −1.
    const TrackData d = extract("Phone == b", "ramp:0", cut(0.0, 5));
    ASSERT_EQ(d.frames(), 5u);
    EXPECT_DOUBLE_EQ(d.timesOrig[0], -7.5);
    EXPECT_TRUE(std::isnan(d.at(0, 0)));
    EXPECT_TRUE(std::isnan(d.at(1, 0)));
    EXPECT_DOUBLE_EQ(d.at(2, 0), 2.5);
    EXPECT_DOUBLE_EQ(d.at(4, 0), 12.5);
}

TEST_F(TrackExtractionTest, NormalisedPointsAreLinearlyInterpolatedAtEvenlySpacedTimes) {
    const TrackData d = extract("Phone == a", "ramp", normalise(5));
    ASSERT_EQ(d.frames(), 5u);
    for (int i = 0; i < 5; ++i) {
        const double t = 99.975 + 25.0 * i;  // between frames, so interpolated
        EXPECT_NEAR(d.timesOrig[i], t, 1e-9);
        EXPECT_NEAR(d.timesNorm[i], i / 4.0, 1e-12);
        EXPECT_NEAR(d.at(i, 0), t, 1e-9);
        EXPECT_NEAR(d.at(i, 1), -t, 1e-9);
    }
}

TEST_F(TrackExtractionTest, NormalisedPointsWithContextSpanTheWidenedSegment) {
    const TrackData d = extract("Phone == a", "ramp:0", normalise(3, 0.02));
    ASSERT_EQ(d.frames(), 3u);
    EXPECT_NEAR(d.at(0, 0), 79.975, 1e-9);
    EXPECT_NEAR(d.at(2, 0), 219.975, 1e-9);
    EXPECT_NEAR(d.timesRel[2], 140.0, 1e-9);
}

TEST_F(TrackExtractionTest, F1AndB2NameColumnsOfFmAndBwWithAbsentFormantsMissing) {
    // fm and bw at 200 Hz from 2.5 ms as prosodb analyse --formants stores them: F1 = 500 + k,
    // F2 = 1500 + k except frame 22 (112.5 ms), which lacks F2 (0 Hz, as emuR writes it).
    std::vector<double> fm, bw;
    for (int k = 0; k < 200; ++k) {
        fm.insert(fm.end(), {500.0 + k, k == 22 ? 0.0 : 1500.0 + k});
        bw.insert(bw.end(), {50.0 + k, k == 22 ? 0.0 : 80.0 + k});
    }
    testing::putTrack(*corpus, bundleId, "fm", 0.0025, 200, fm, 2, "Hz");
    testing::putTrack(*corpus, bundleId, "bw", 0.0025, 200, bw, 2, "Hz");
    analysis::TrackSource fresh(*corpus);
    const TrackData f1 = analysis::extractTrack(fresh, engine->query("Phone == a"), "F1");
    ASSERT_EQ(f1.frames(), 20u);  // frames 20 … 39, as for "ramp"
    EXPECT_EQ(f1.columns, 1);
    EXPECT_EQ(f1.at(0, 0), 520.0);
    const TrackData b2 = analysis::extractTrack(fresh, engine->query("Phone == a"), "B2");
    EXPECT_EQ(b2.at(0, 0), 100.0);
    EXPECT_TRUE(std::isnan(b2.at(2, 0)));
    const TrackData f2 = analysis::extractTrack(fresh, engine->query("Phone == a"), "fm:1");
    EXPECT_TRUE(std::isnan(f2.at(2, 0)));
    EXPECT_TRUE(fresh.existsInCorpus("F3"));  // a column check comes when it is read
    EXPECT_FALSE(fresh.existsInCorpus("F0x"));
}

TEST_F(TrackExtractionTest, AFormantBeyondTheStoredColumnsIsRefused) {
    testing::putTrack(*corpus, bundleId, "fm", 0.0025, 200, std::vector<double>(400, 500.0), 2,
                      "Hz");
    analysis::TrackSource fresh(*corpus);
    EXPECT_THROW(analysis::extractTrack(fresh, engine->query("Phone == a"), "F3"), schema::Error);
}

TEST_F(TrackExtractionTest, UnvoicedF0FramesAreMissing) {
    const TrackData d = extract("Phone == a", "f0");  // frames 10 … 19 at 100 … 190 ms
    ASSERT_EQ(d.frames(), 10u);
    EXPECT_EQ(d.at(0, 0), 110.0);
    EXPECT_TRUE(std::isnan(d.at(2, 0)));
    EXPECT_TRUE(std::isnan(d.at(3, 0)));
    EXPECT_EQ(d.at(4, 0), 114.0);
}

TEST_F(TrackExtractionTest, InterpolationNextToAnUnvoicedFrameIsMissing) {
    // Points every 10 ms from 99.975 ms: 0 and 1 lie between voiced frames, 2–4 touch frame 12
    // or 13.
    const TrackData d = extract("Phone == a", "f0", normalise(11));
    ASSERT_EQ(d.frames(), 11u);
    EXPECT_NEAR(d.at(0, 0), 109.0 + 0.9975, 1e-9);
    EXPECT_NEAR(d.at(1, 0), 110.0 + 0.9975, 1e-9);
    EXPECT_TRUE(std::isnan(d.at(2, 0)));
    EXPECT_TRUE(std::isnan(d.at(3, 0)));
    EXPECT_TRUE(std::isnan(d.at(4, 0)));
    EXPECT_NEAR(d.at(5, 0), 114.0 + 0.9975, 1e-9);
}

TEST_F(TrackExtractionTest, AnEventTakesTheFrameNearestItsTime) {
    const TrackData d = extract("Tone == H", "ramp:0");  // 150.5 ms: 152.5 is nearer than 147.5
    ASSERT_EQ(d.frames(), 1u);
    EXPECT_DOUBLE_EQ(d.timesOrig[0], 152.5);
}

TEST_F(TrackExtractionTest, AnEventCannotBeTimeNormalised) {
    EXPECT_EQ(failure("Tone == H", "ramp:0", normalise(5)), ErrorKind::kInvalidArgument);
    EXPECT_NE(lastError.find("EVENT"), std::string::npos) << lastError;
}

TEST_F(TrackExtractionTest, ASegmentShorterThanAFrameStepGivesNoFrameAndIsReported) {
    const TrackData d = extract("Phone == s", "ramp:0");
    EXPECT_EQ(d.frames(), 0u);
    ASSERT_EQ(d.emptyRows.size(), 1u);
    EXPECT_EQ(d.emptyRows[0], 0u);
}

TEST_F(TrackExtractionTest, BadOptionsAreRefused) {
    EXPECT_EQ(failure("Phone == a", "ramp:0", cut(1.5)), ErrorKind::kInvalidArgument);
    EXPECT_EQ(failure("Phone == a", "ramp:0", normalise(1)), ErrorKind::kInvalidArgument);
    EXPECT_EQ(failure("Phone == a", "ramp:0", normalise(5, -1.0)), ErrorKind::kInvalidArgument);
    ExtractionOptions npointsWithoutCut;
    npointsWithoutCut.npoints = 3;
    EXPECT_EQ(failure("Phone == a", "ramp:0", npointsWithoutCut), ErrorKind::kInvalidArgument);
}

TEST_F(TrackExtractionTest, AMissingTrackNamesTheBundle) {
    EXPECT_EQ(failure("Phone == a", "intensity"), ErrorKind::kNotFound);
    EXPECT_NE(lastError.find("bundle s1/b1"), std::string::npos) << lastError;
    EXPECT_NE(lastError.find("intensity"), std::string::npos) << lastError;
}

TEST_F(TrackExtractionTest, AColumnBeyondTheTrackIsRefused) {
    EXPECT_EQ(failure("Phone == a", "ramp:2"), ErrorKind::kInvalidArgument);
    EXPECT_NE(lastError.find("column"), std::string::npos) << lastError;
}

TEST_F(TrackExtractionTest, FittedParametersComeOnTheAudioClockWithUnsolvedFramesMissing) {
    // Take frames at 50 + 10 f ms: f = 5 … 14 lie in [99.975, 199.975]; frame 5 had no markers.
    const TrackData d = extract("Phone == a", "param:OPEN_JAW");
    ASSERT_EQ(d.frames(), 10u);
    EXPECT_DOUBLE_EQ(d.timesOrig[0], 100.0);
    EXPECT_TRUE(std::isnan(d.at(0, 0)));
    EXPECT_NEAR(d.at(1, 0), 0.06, 1e-12);
    EXPECT_NEAR(d.at(9, 0), 0.14, 1e-12);
}

TEST_F(TrackExtractionTest, AFitCanBeChosenByMethodAndAnAbsentOneIsNamed) {
    EXPECT_EQ(extract("Phone == a", "param:OPEN_JAW@lm").frames(), 10u);
    EXPECT_EQ(failure("Phone == a", "param:OPEN_JAW@grid"), ErrorKind::kNotFound);
    EXPECT_NE(lastError.find("grid"), std::string::npos) << lastError;
}

TEST_F(TrackExtractionTest, AnUnknownParameterIsRefused) {
    EXPECT_EQ(failure("Phone == a", "param:OPEN_MOUTH"), ErrorKind::kInvalidArgument);
}

TEST_F(TrackExtractionTest, MarkersComeFromTheHeadAlignedTakeUnlessOneIsNamed) {
    const TrackData aligned = extract("Phone == a", "marker:sk:ULIP:y");
    ASSERT_EQ(aligned.frames(), 10u);
    EXPECT_DOUBLE_EQ(aligned.at(0, 0), 5.0);
    EXPECT_TRUE(std::isnan(aligned.at(2, 0)));  // frame 7, unseen
    const TrackData raw = extract("Phone == a", "marker:sk:ULIP:y@raw");
    EXPECT_DOUBLE_EQ(raw.at(0, 0), 105.0);
    EXPECT_EQ(failure("Phone == a", "marker:sk:NOSE:y"), ErrorKind::kNotFound);
    EXPECT_EQ(failure("Phone == a", "marker:sk:ULIP"), ErrorKind::kInvalidArgument);
}

TEST_F(TrackExtractionTest, AMeasureAliasFindsTheStoredMeasureTrack) {
    const TrackData d = extract("Phone == a", "aperture");  // |f − (−f)| = 2 f mm
    ASSERT_EQ(d.frames(), 10u);
    EXPECT_DOUBLE_EQ(d.at(0, 0), 10.0);
    EXPECT_TRUE(std::isnan(d.at(2, 0)));
    EXPECT_DOUBLE_EQ(d.at(9, 0), 28.0);
}

// --- the ae database: frames and values read off msajc003.fms / .dft by hand (SSFF header:
// Record_Freq 200, Start_Time 0.0025; records of rms, gain, fm[4], bw[4] as little-endian doubles).

class TrackExtractionAeTest : public EqlAeFixture {
protected:
    void SetUp() override {
        EqlAeFixture::SetUp();
        if (IsSkipped()) return;
        corpus.emplace(db::Corpus::open(s_corpus, db::OpenMode::kReadOnly));
        source.emplace(*corpus);
    }
    std::optional<db::Corpus> corpus;
    std::optional<analysis::TrackSource> source;
};

TEST_F(TrackExtractionAeTest, FormantFramesOfTheFirstNAreThoseEmuRSelects) {
    // n of msajc003 is [1031.925, 1195.925] ms: frames k = 206 (1032.5 ms) … 238 (1192.5 ms).
    const TrackData d = analysis::extractTrack(*source, q("Phonetic == n"), "fm");
    ASSERT_EQ(d.columns, 4);
    std::size_t first = 0;
    while (first < d.frames() && d.row[first] == 0) ++first;
    ASSERT_EQ(first, 33u);
    EXPECT_DOUBLE_EQ(d.timesOrig[0], 1032.5);
    EXPECT_DOUBLE_EQ(d.timesOrig[32], 1192.5);
    EXPECT_EQ(d.at(0, 0), 396.0);
    EXPECT_EQ(d.at(0, 1), 1744.0);
    EXPECT_EQ(d.at(0, 2), 2430.0);
    EXPECT_EQ(d.at(0, 3), 3540.0);
    EXPECT_EQ(d.at(32, 0), 255.0);
    EXPECT_EQ(d.at(32, 3), 3699.0);
}

TEST_F(TrackExtractionAeTest, TheMidpointOfTheFirstNIsFrame222) {
    // Midpoint 1113.925 ms: frame 222 (1112.5 ms) is 1.425 ms away, frame 223 3.575 ms.
    ExtractionOptions o;
    o.cut = 0.5;
    const db::eql::ResultList rows = q("Phonetic == n", {"", "msajc003", std::nullopt, true});
    const TrackData d = analysis::extractTrack(*source, rows, "fm:1", o);
    ASSERT_EQ(d.frames(), rows.size());
    EXPECT_DOUBLE_EQ(d.timesOrig[0], 1112.5);
    EXPECT_EQ(d.at(0, 0), 1170.0);
}

TEST_F(TrackExtractionAeTest, TheSpectrumKeepsAll257Bins) {
    const db::eql::ResultList rows = q("Phonetic == n", {"", "msajc003", std::nullopt, true});
    const TrackData d = analysis::extractTrack(*source, rows, "dft");
    ASSERT_EQ(d.columns, 257);
    EXPECT_FLOAT_EQ(static_cast<float>(d.at(0, 0)), 35.49445343017578f);
    EXPECT_FLOAT_EQ(static_cast<float>(d.at(0, 256)), 6.957881450653076f);
}

TEST_F(TrackExtractionAeTest, CsvHasEmuRsTrackdataColumns) {
    const auto r = testing::runCli({"tracks", s_corpus.string(), "Phonetic == n", "--track", "fm",
                                    "--bundle", "msajc003", "--format", "csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string header =
        "sl_rowIdx,labels,start,end,session,bundle,start_item_id,end_item_id,level,attribute,start_"
        "item_seq_idx,"
        "end_item_seq_idx,type,sample_start,sample_end,sample_rate,times_orig,times_rel,times_norm,"
        "T1,T2,T3,T4\n";
    ASSERT_EQ(r.out.substr(0, header.size()), header);
    EXPECT_EQ(r.out.substr(header.size(), r.out.find('\n', header.size()) + 1 - header.size()),
              "1,n,1031.925,1195.925,0000,msajc003,158,158,Phonetic,Phonetic,12,12,SEGMENT,20639,"
              "23918,20000,"
              "1032.5,0,0,396,1744,2430,3540\n");
}

TEST_F(TrackExtractionAeTest, JsonGivesOneObjectPerFrame) {
    const auto r = testing::runCli({"tracks", s_corpus.string(), "Phonetic == n", "--track", "fm:0",
                                    "--bundle", "msajc003", "--cut", "0.5", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto frames = nlohmann::ordered_json::parse(r.out);
    ASSERT_EQ(frames.size(), 2u);  // msajc003 has two n
    EXPECT_EQ(frames[0].begin().key(), "sl_rowIdx");
    EXPECT_EQ(frames[0]["times_orig"], 1112.5);
    EXPECT_EQ(frames[0]["T1"], 263.0);
    EXPECT_TRUE(frames[0]["times_norm"].is_null());
}

TEST_F(TrackExtractionAeTest, AnUnknownTrackExitsOneNamingTheBundle) {
    const auto r = testing::runCli({"tracks", s_corpus.string(), "Phonetic == n", "--track", "f0"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("prosodb: error: bundle 0000/msajc003"), std::string::npos) << r.err;
}

TEST_F(TrackExtractionAeTest, CutWithNormaliseIsAUsageError) {
    const auto r = testing::runCli({"tracks", s_corpus.string(), "Phonetic == n", "--track", "fm",
                                    "--cut", "0.5", "--normalise", "5"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
}

}  // namespace
}  // namespace prosodb
