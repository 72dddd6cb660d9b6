// tests/app/analysis/speaker_normalisation_test.cpp: the normalisation formulas on known answers,
// and two constructed speakers whose formants differ by a factor of 1.2 coming out the same.
#include "app/analysis/speaker_normalisation.h"

#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "tests/app/analysis/track_corpus.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

using analysis::Normalisation;

TEST(SpeakerNormalisation, BarkFollowsTraunmuellersFormulaWithBothCorrections) {
    EXPECT_NEAR(analysis::barkFromHz(1000.0), 26.81 * 1000 / 2960 - 0.53, 1e-12);
    const double low = 26.81 * 100 / 2060 - 0.53;  // 0.77 Bark, below 2: corrected upwards.
    EXPECT_NEAR(analysis::barkFromHz(100.0), low + 0.15 * (2 - low), 1e-12);
    const double high = 26.81 * 15000 / 16960 - 0.53;  // 23.2 Bark, above 20.1.
    EXPECT_NEAR(analysis::barkFromHz(15000.0), high + 0.22 * (high - 20.1), 1e-12);
    EXPECT_TRUE(std::isnan(analysis::barkFromHz(NAN)));
}

TEST(SpeakerNormalisation, ColumnStatisticsSkipMissingValues) {
    const std::vector<double> v{1, NAN, 2, 3, 4};
    const auto s = analysis::columnStatistics(v);
    EXPECT_EQ(s.n, 4u);
    EXPECT_DOUBLE_EQ(s.mean, 2.5);
    EXPECT_NEAR(s.sd, std::sqrt(5.0 / 3.0), 1e-12);
    EXPECT_DOUBLE_EQ(s.median, 2.5);
    EXPECT_NEAR(s.meanLog, std::log(24.0) / 4, 1e-12);
    const std::vector<double> odd{5, 1, 3};
    EXPECT_DOUBLE_EQ(analysis::columnStatistics(odd).median, 3.0);
}

TEST(SpeakerNormalisation, ValuesAreNormalisedByTheirFormulas) {
    analysis::ColumnStatistics s;
    s.n = 10;
    s.mean = 500;
    s.sd = 100;
    s.meanLog = std::log(400.0);
    s.median = 200;
    EXPECT_DOUBLE_EQ(analysis::normaliseValue(Normalisation::kLobanov, s, 650), 1.5);
    EXPECT_DOUBLE_EQ(analysis::normaliseValue(Normalisation::kZScore, s, 400), -1.0);
    EXPECT_NEAR(analysis::normaliseValue(Normalisation::kNearey, s, 800), std::log(2.0), 1e-12);
    EXPECT_NEAR(analysis::normaliseValue(Normalisation::kSemitones, s, 400), 12.0, 1e-12);
    EXPECT_DOUBLE_EQ(analysis::normaliseValue(Normalisation::kNone, s, 400), 400);
    s.sd = 0;
    EXPECT_TRUE(std::isnan(analysis::normaliseValue(Normalisation::kLobanov, s, 650)));
}

TEST(SpeakerNormalisation, NamesParseAndUnknownNamesDoNot) {
    EXPECT_EQ(analysis::parseNormalisation("lobanov"), Normalisation::kLobanov);
    EXPECT_EQ(analysis::parseNormalisation("st"), Normalisation::kSemitones);
    EXPECT_EQ(analysis::parseNormalisation("zscore"), Normalisation::kZScore);
    EXPECT_FALSE(analysis::parseNormalisation("lobanof"));
    EXPECT_STREQ(analysis::normalisationName(Normalisation::kNearey), "nearey");
    EXPECT_EQ(analysis::normalisedUnit(Normalisation::kNone, "Hz"), "Hz");
    EXPECT_EQ(analysis::normalisedUnit(Normalisation::kBark, "Hz"), "Bark");
}

// Speaker "a" and speaker "b" (1.2 times a's formants, 1.5 times a's F0), one bundle each, of
// three vowels i, a, u whose fm frames hold the vowel's F1 and F2 over a third of the bundle.
class TwoSpeakersTest : public ::testing::Test {
protected:
    void SetUp() override {
        db::CreateOptions create;
        create.hierarchy = testing::phoneToneHierarchy();
        corpus.emplace(db::Corpus::create(dir.path() / "t.prosodb", create));
        for (const auto& [speaker, factor] : {std::pair{"a", 1.0}, std::pair{"b", 1.2}}) {
            schema::Session session;
            session.name = std::string("s") + speaker;
            session.speakerName = speaker;
            session.condition = speaker == std::string("a") ? "normal" : "loud";
            const schema::RowId sessionId = corpus->sessions().addSession(session);
            const schema::RowId bundle = testing::addPhoneBundle(
                *corpus, sessionId, "b", 20000,
                {{"i1", 2000, 2000}, {"a1", 8000, 2000}, {"u0", 14000, 2000}});
            bundles.push_back(bundle);
            std::vector<double> fm, f0;
            for (int k = 0; k < 100; ++k) {
                const int vowel = k < 33 ? 0 : k < 66 ? 1 : 2;
                fm.push_back(factor * kF1[vowel]);
                fm.push_back(factor * kF2[vowel]);
                f0.push_back(k % 10 == 0 ? 0.0 : (factor == 1.0 ? 1.0 : 1.5) * (100.0 + k));
            }
            testing::putTrack(*corpus, bundle, "fm", 0.0, 100, fm, 2, "Hz");
            testing::putTrack(*corpus, bundle, "f0", 0.0, 100, f0, 1, "Hz");
        }
        source.emplace(*corpus);
    }

    static constexpr double kF1[3] = {300, 750, 320};
    static constexpr double kF2[3] = {2300, 1300, 800};
    testing::TempDir dir;
    std::optional<db::Corpus> corpus;
    std::optional<analysis::TrackSource> source;
    std::vector<schema::RowId> bundles;
};

TEST_F(TwoSpeakersTest, LobanovAndNeareyMakeSpeakersThatDifferByAFactorTheSame) {
    for (Normalisation n : {Normalisation::kLobanov, Normalisation::kNearey}) {
        analysis::SpeakerNormaliser normaliser(*corpus, *source, "fm", n);
        EXPECT_EQ(normaliser.speakerOf(bundles[0]), "a");
        EXPECT_EQ(normaliser.speakerOf(bundles[1]), "b");
        for (int vowel = 0; vowel < 3; ++vowel)
            for (int c = 0; c < 2; ++c) {
                const double hz = c == 0 ? kF1[vowel] : kF2[vowel];
                const double a = normaliser.apply(bundles[0], c, hz);
                const double b = normaliser.apply(bundles[1], c, 1.2 * hz);
                EXPECT_NEAR(a, b, 1e-9) << analysis::normalisationName(n) << " vowel " << vowel;
                // Without normalisation they differ by 20 %.
                EXPECT_GT(std::abs(1.2 * hz - hz), 50.0);
            }
    }
}

TEST_F(TwoSpeakersTest, LobanovGivesZScoresOverAllTheSpeakersFrames) {
    analysis::SpeakerNormaliser normaliser(*corpus, *source, "fm", Normalisation::kLobanov);
    // Speaker a's F1 frames: 33 × 300, 33 × 750, 34 × 320.
    std::vector<double> f1;
    for (int k = 0; k < 100; ++k) f1.push_back(k < 33 ? 300 : k < 66 ? 750 : 320);
    const auto s = analysis::columnStatistics(f1);
    EXPECT_NEAR(normaliser.apply(bundles[0], 0, 750), (750 - s.mean) / s.sd, 1e-12);
    EXPECT_NEAR(normaliser.statistics("a")[0].mean, s.mean, 1e-9);
}

TEST_F(TwoSpeakersTest, SemitonesAreReTheSpeakersMedianOfVoicedFrames) {
    analysis::SpeakerNormaliser normaliser(*corpus, *source, "f0", Normalisation::kSemitones);
    // Voiced frames 100 + k for k not a multiple of 10: median 150 for a, 1.5 × that for b.
    EXPECT_NEAR(normaliser.apply(bundles[0], 0, 150.0), 0.0, 1e-9);
    EXPECT_NEAR(normaliser.apply(bundles[1], 0, 2 * 1.5 * 150.0), 12.0, 1e-9);
}

TEST_F(TwoSpeakersTest, NormalisingExtractedFramesChangesTheirUnit) {
    db::eql::ResultList rows;
    db::eql::ResultRow row;
    row.bundleId = bundles[1];
    row.type = "SEGMENT";
    row.startMs = 100;
    row.endMs = 200;
    rows.push_back(row);
    analysis::TrackData data = analysis::extractTrack(*source, rows, "fm", {});
    ASSERT_GT(data.frames(), 0u);
    analysis::SpeakerNormaliser normaliser(*corpus, *source, "fm", Normalisation::kBark);
    normaliser.apply(data, rows);
    EXPECT_EQ(data.unit, "Bark");
    EXPECT_NEAR(data.at(0, 0), analysis::barkFromHz(360.0), 1e-9);
}

}  // namespace
}  // namespace prosodb
