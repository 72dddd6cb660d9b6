// tests/app/analysis/vowel_space_test.cpp: vowel tokens, group statistics and ellipses on known
// answers, and the grouping and normalisation options on two constructed speakers.
#include "app/analysis/vowel_space.h"

#include <cmath>
#include <numbers>
#include <optional>

#include <gtest/gtest.h>

#include "db/eql/query_engine.h"
#include "schema/error.h"
#include "tests/app/analysis/track_corpus.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

using analysis::VowelGroup;
using analysis::VowelToken;

TEST(VowelSpace, GroupStatisticsAreMeansSdsAndCovariancesOfTheTokens) {
    const std::vector<VowelToken> tokens{
        {0, "a", 700, 1200}, {1, "a", 800, 1400}, {2, "i", 300, 2300}, {3, "a", 900, 1300}};
    const std::vector<VowelGroup> groups = analysis::groupStatistics(tokens);
    ASSERT_EQ(groups.size(), 2u);
    EXPECT_EQ(groups[0].label, "a");
    EXPECT_EQ(groups[0].n, 3u);
    EXPECT_DOUBLE_EQ(groups[0].meanF1, 800);
    EXPECT_DOUBLE_EQ(groups[0].meanF2, 1300);
    EXPECT_NEAR(groups[0].sdF1, 100, 1e-9);
    EXPECT_NEAR(groups[0].sdF2, 100, 1e-9);
    EXPECT_NEAR(groups[0].covariance, (-100.0 * -100 + 0 + 100 * 0) / 2, 1e-9);
    EXPECT_EQ(groups[1].n, 1u);
    EXPECT_TRUE(std::isnan(groups[1].sdF1));
}

TEST(VowelSpace, TheSdEllipseHasAxesOfKSdsAlongTheCovariancesEigenvectors) {
    VowelGroup g;
    g.n = 10;
    g.meanF1 = 500;
    g.meanF2 = 1500;
    g.sdF1 = 1;
    g.sdF2 = 3;
    g.covariance = 0;
    const auto e = analysis::sdEllipse(g);
    EXPECT_DOUBLE_EQ(e.centreF2, 1500);
    EXPECT_NEAR(e.semiAxis1, 6, 1e-12);
    EXPECT_NEAR(e.semiAxis2, 2, 1e-12);
    EXPECT_NEAR(e.angle, 0, 1e-12);
    // Perfectly correlated with equal sds: one axis along the diagonal, the other empty.
    g.sdF1 = g.sdF2 = 1;
    g.covariance = 1;
    const auto d = analysis::sdEllipse(g);
    EXPECT_NEAR(d.semiAxis1, 2 * std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(d.semiAxis2, 0, 1e-6);
    EXPECT_NEAR(d.angle, std::numbers::pi / 4, 1e-12);
    const auto c = analysis::confidenceEllipse(g);
    EXPECT_NEAR(c.semiAxis1, std::sqrt(2 * 5.991464547107979 / 10), 1e-9);
}

TEST(VowelSpace, PhonemeGroupingStripsTheStressDigit) {
    using analysis::VowelGrouping;
    EXPECT_EQ(analysis::vowelGroupLabel(VowelGrouping::kPhoneme, "AH0"), "AH");
    EXPECT_EQ(analysis::vowelGroupLabel(VowelGrouping::kPhonemeStress, "AH0"), "AH0");
    EXPECT_EQ(analysis::vowelGroupLabel(VowelGrouping::kPhoneme, "i:"), "i:");
    EXPECT_EQ(analysis::vowelGroupLabel(VowelGrouping::kPhoneme, "2"), "2");
}

// Speakers a (normal) and b (loud, 1.2 × a's formants), one bundle each with segments i1, a1
// and u0 over which the fm frames hold the vowel's F1 and F2; F2 rises by 10 Hz a frame in a1.
class VowelCorpusTest : public ::testing::Test {
protected:
    void SetUp() override {
        db::CreateOptions create;
        create.hierarchy = testing::phoneToneHierarchy();
        corpus.emplace(db::Corpus::create(dir / "v.prosodb", create));
        for (const auto& [speaker, factor] : {std::pair{"a", 1.0}, std::pair{"b", 1.2}}) {
            schema::Session session;
            session.name = std::string("s") + speaker;
            session.speakerName = speaker;
            session.condition = factor == 1.0 ? "normal" : "loud";
            const schema::RowId sessionId = corpus->sessions().addSession(session);
            const schema::RowId bundle = testing::addPhoneBundle(
                *corpus, sessionId, "b", 20000,
                {{"i1", 2000, 2000}, {"a1", 8000, 2000}, {"u0", 14000, 2000}});
            std::vector<double> fm;
            for (int k = 0; k < 100; ++k) {
                const int vowel = k < 33 ? 0 : k < 66 ? 1 : 2;
                fm.push_back(factor * kF1[vowel]);
                fm.push_back(factor * (kF2[vowel] + (vowel == 1 ? 10.0 * (k - 45) : 0.0)));
            }
            testing::putTrack(*corpus, bundle, "fm", 0.0, 100, fm, 2, "Hz");
        }
        source.emplace(*corpus);
        engine.emplace(dir / "v.prosodb");
    }

    analysis::VowelSpace measure(const std::string& query, const analysis::VowelOptions& o) {
        const db::eql::ResultList rows = engine->query(query);
        return analysis::measureVowels(*corpus, *source, rows, o);
    }

    static constexpr double kF1[3] = {300, 750, 320};
    static constexpr double kF2[3] = {2300, 1300, 800};
    testing::TempDir dir;
    std::optional<db::Corpus> corpus;
    std::optional<analysis::TrackSource> source;
    std::optional<db::eql::QueryEngine> engine;
};

TEST_F(VowelCorpusTest, MidpointsGiveTheVowelsFormantsInHz) {
    analysis::VowelOptions o;
    o.grouping = analysis::VowelGrouping::kPhoneme;
    const auto space = measure("Phone =~ .*", o);
    EXPECT_EQ(space.unit, "Hz");
    ASSERT_EQ(space.tokens.size(), 6u);
    ASSERT_EQ(space.groups.size(), 3u);
    EXPECT_EQ(space.groups[0].label, "a");
    EXPECT_EQ(space.groups[0].n, 2u);
    EXPECT_NEAR(space.groups[0].meanF1, 1.1 * 750, 1e-9);
    // a1 is [399.975, 500.025] ms: its midpoint 450 ms is frame 45, where F2 is 1300.
    EXPECT_NEAR(space.groups[0].meanF2, 1.1 * 1300, 1e-6);
    EXPECT_NEAR(space.groups[0].sdF1, 150 / std::sqrt(2.0), 1e-9);
    EXPECT_EQ(space.groups[1].label, "i");
    EXPECT_TRUE(space.missed.empty());
}

TEST_F(VowelCorpusTest, MeansAverageTheSegmentsFrames) {
    analysis::VowelOptions o;
    o.at = analysis::VowelMeasure::kMean;
    o.grouping = analysis::VowelGrouping::kSpeaker;
    const auto space = measure("Phone == a1", o);
    ASSERT_EQ(space.groups.size(), 2u);
    EXPECT_EQ(space.groups[0].label, "a");
    // Frames 40..50 of a1: F2 1300 + 10 (k − 45), averaging to 1300.
    EXPECT_NEAR(space.groups[0].meanF2, 1300, 1e-9);
    EXPECT_NEAR(space.groups[1].meanF2, 1.2 * 1300, 1e-9);
}

TEST_F(VowelCorpusTest, LobanovPutsBothSpeakersVowelsInOnePlace) {
    analysis::VowelOptions o;
    o.grouping = analysis::VowelGrouping::kCondition;
    o.normalisation = analysis::Normalisation::kLobanov;
    const auto space = measure("Phone == i1", o);
    EXPECT_EQ(space.unit, "z");
    ASSERT_EQ(space.groups.size(), 2u);
    EXPECT_EQ(space.groups[0].label, "loud");
    EXPECT_NEAR(space.groups[0].meanF1, space.groups[1].meanF1, 1e-9);
    EXPECT_NEAR(space.groups[0].meanF2, space.groups[1].meanF2, 1e-9);
    EXPECT_LT(space.groups[0].meanF1, 0);  // i's F1 is below the speaker's mean.
    EXPECT_GT(space.groups[0].meanF2, 0);
}

TEST_F(VowelCorpusTest, BarkScaleConvertsEachToken) {
    analysis::VowelOptions o;
    o.normalisation = analysis::Normalisation::kBark;
    const auto space = measure("Phone == u0", o);
    ASSERT_EQ(space.tokens.size(), 2u);
    EXPECT_NEAR(space.tokens[0].f2, analysis::barkFromHz(800), 1e-9);
}

TEST_F(VowelCorpusTest, F0NormalisationsAreRefused) {
    analysis::VowelOptions o;
    o.normalisation = analysis::Normalisation::kSemitones;
    EXPECT_THROW(measure("Phone == u0", o), schema::Error);
}

}  // namespace
}  // namespace prosodb
