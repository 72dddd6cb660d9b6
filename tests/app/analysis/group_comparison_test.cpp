// tests/app/analysis/group_comparison_test.cpp: group comparison on a corpus with a known
// difference between two groups, and its CLI layouts.
#include "app/analysis/group_comparison.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "schema/error.h"
#include "tests/app/analysis/track_corpus.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

using analysis::Comparison;
using analysis::ComparisonOptions;

// Eight bundles, each with one Phone segment [99.975, 299.975] ms (200 ms) labelled a or b and
// an f0 track (100 Hz) that is constant over the bundle: a at 100, 102, 104, 106 Hz, b at
// 110, 112, 114, 116 Hz. By hand: each group has sd √(20/3) = 2.5820; a − b = −10 Hz;
// Welch t = −10 / √(2 · (20/3) / 4) = −5.4772, df = 6 (equal n and variances: 2 (n − 1));
// Cohen's d = −10 / √(20/3) = −3.8730.
class CompareTest : public ::testing::Test {
protected:
    void SetUp() override {
        path = dir / "c.prosodb";
        testing::buildF0GroupCorpus(path);
    }

    Comparison compare(const std::string& first,
                       const std::string& second,
                       const ComparisonOptions& options = {}) {
        return analysis::compareGroups(path, {{"", first}, {"", second}}, options);
    }

    static const analysis::MeasureComparison& measure(const Comparison& c,
                                                      const std::string& name) {
        for (const auto& m : c.measures) {
            if (m.name == name) return m;
        }
        throw std::runtime_error("no measure " + name);
    }

    testing::TempDir dir;
    std::filesystem::path path;
};

TEST_F(CompareTest, AKnownDifferenceIsFoundWithItsSignAndSize) {
    const Comparison c = compare("Phone == a", "Phone == b");
    const auto& m = measure(c, "f0:mean");
    EXPECT_EQ(m.unit, "Hz");
    ASSERT_EQ(m.groups.size(), 2u);
    EXPECT_EQ(m.groups[0].n, 4u);
    EXPECT_DOUBLE_EQ(m.groups[0].mean, 103.0);
    EXPECT_DOUBLE_EQ(m.groups[1].mean, 113.0);
    EXPECT_NEAR(m.groups[0].sd, std::sqrt(20.0 / 3.0), 1e-9);
    ASSERT_EQ(m.pairs.size(), 1u);
    EXPECT_NEAR(m.pairs[0].welch.t, -10.0 / std::sqrt(10.0 / 3.0), 1e-9);
    EXPECT_NEAR(m.pairs[0].welch.df, 6.0, 1e-9);
    EXPECT_LT(m.pairs[0].welch.p, 0.01);
    EXPECT_NEAR(m.pairs[0].cohensD, -10.0 / std::sqrt(20.0 / 3.0), 1e-9);
}

TEST_F(CompareTest, IdenticalGroupsShowNoEffect) {
    const Comparison c = compare("Phone == a", "Phone == a");
    const auto& m = measure(c, "f0:mean");
    EXPECT_EQ(m.pairs[0].welch.t, 0.0);
    EXPECT_DOUBLE_EQ(m.pairs[0].welch.p, 1.0);
    EXPECT_EQ(m.pairs[0].cohensD, 0.0);
}

TEST_F(CompareTest, GroupsReportTheirSizeAndDuration) {
    const Comparison c = compare("Phone == a", "Phone == b");
    ASSERT_EQ(c.groups.size(), 2u);
    EXPECT_EQ(c.groups[0].label, "Phone == a");
    EXPECT_EQ(c.groups[0].n, 4u);
    EXPECT_NEAR(c.groups[1].durationMs.mean, 200.0, 1e-9);
    EXPECT_NEAR(c.groups[1].durationMs.sd, 0.0, 1e-9);
    // Equal durations in both groups: no variance, no difference.
    const auto& d = measure(c, "duration");
    EXPECT_EQ(d.pairs[0].welch.status, fitting::TestStatus::kZeroVariance);
    EXPECT_EQ(d.pairs[0].welch.p, 1.0);
}

TEST_F(CompareTest, CurvesGiveTheMeanAndSdAtEachNormalisedPoint) {
    ComparisonOptions o;
    o.points = 5;
    const Comparison c = compare("Phone == a", "Phone == b", o);
    ASSERT_EQ(c.curves.size(), 1u);  // f0, the corpus's only default track
    const auto& curve = c.curves[0];
    EXPECT_EQ(curve.track, "f0");
    ASSERT_EQ(curve.x.size(), 5u);
    EXPECT_DOUBLE_EQ(curve.x[4], 1.0);
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(curve.groups[0][i].n, 4u);
        EXPECT_NEAR(curve.groups[0][i].mean, 103.0, 1e-9);
        EXPECT_NEAR(curve.groups[1][i].mean, 113.0, 1e-9);
        EXPECT_NEAR(curve.groups[1][i].sd, std::sqrt(20.0 / 3.0), 1e-9);
    }
}

TEST_F(CompareTest, DefaultMeasuresAreThoseTheCorpusHas) {
    const Comparison c = compare("Phone == a", "Phone == b");
    std::vector<std::string> names;
    for (const auto& m : c.measures) names.push_back(m.name);
    EXPECT_EQ(names, (std::vector<std::string>{"duration", "f0:mean", "f0:peak"}));
}

TEST_F(CompareTest, AskedMeasuresAndStatisticsAreComputedPerHit) {
    ComparisonOptions o;
    o.measures = {"f0:min", "f0:mid", "f0:extreme"};
    const Comparison c = compare("Phone == a", "Phone == b", o);
    ASSERT_EQ(c.measures.size(), 3u);
    for (const auto& m : c.measures) EXPECT_DOUBLE_EQ(m.groups[1].mean, 113.0) << m.name;
}

TEST_F(CompareTest, AnUnknownStatisticIsRefused) {
    ComparisonOptions o;
    o.measures = {"f0:median"};
    EXPECT_THROW(compare("Phone == a", "Phone == b", o), schema::Error);
}

TEST_F(CompareTest, AQueryErrorNamesItsGroup) {
    try {
        compare("Phone == a", "Phonee == b");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_NE(std::string(e.what()).find("group 'Phonee == b'"), std::string::npos) << e.what();
    }
}

TEST_F(CompareTest, OneGroupIsNotAComparison) {
    EXPECT_THROW(analysis::compareGroups(path, {{"", "Phone == a"}}), schema::Error);
}

TEST_F(CompareTest, CsvIsOneTidyTableWithASectionColumn) {
    const auto r = testing::runCli({"compare", path.string(), "Phone == a", "Phone == b", "--label",
                                    "A", "--label", "B", "--measure", "f0:mean", "--points", "3",
                                    "--format", "csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
              "section,name,unit,group,group_b,point,times_norm,n,mean,sd,t,df,p,cohens_d,"
              "speaker_normalisation,synthetic");
    EXPECT_NE(r.out.find("\ngroup,Phone == a,ms,A,,,,4,"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nmeasure,f0:mean,Hz,B,,,,4,113,"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\ntest,f0:mean,Hz,A,B,,,,,,-5.47722557505"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\ncurve,f0,Hz,A,,3,1,4,103,"), std::string::npos) << r.out;
}

TEST_F(CompareTest, JsonHoldsGroupsCurvesAndMeasuresForAChart) {
    const auto r = testing::runCli({"compare", path.string(), "Phone == a", "Phone == b",
                                    "--points", "4", "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["points"], 4);
    ASSERT_EQ(j["groups"].size(), 2u);
    EXPECT_EQ(j["groups"][1]["n"], 4);
    ASSERT_EQ(j["curves"].size(), 1u);
    EXPECT_EQ(j["curves"][0]["times_norm"].size(), 4u);
    EXPECT_EQ(j["curves"][0]["groups"][0]["mean"][0], 103.0);
    const auto& f0 = j["measures"][1];
    EXPECT_EQ(f0["name"], "f0:mean");
    EXPECT_NEAR(f0["tests"][0]["cohens_d"].get<double>(), -3.872983346, 1e-8);
    EXPECT_EQ(f0["tests"][0]["status"], "ok");
    // Zero variance gives no df: null, not a number.
    EXPECT_TRUE(j["measures"][0]["tests"][0]["df"].is_null());
}

TEST_F(CompareTest, TheTableNamesEveryMeasureAndTest) {
    const auto r = testing::runCli({"compare", path.string(), "Phone == a", "Phone == b"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("cohens_d"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("-5.477"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("curve f0 (Hz)"), std::string::npos) << r.out;
}

// The CLI draws with app/charts when it was built with Qt; without it --plot is a plain error.
TEST_F(CompareTest, PlotWritesAPngAndAnSvgOrSaysItCannot) {
    for (const std::string name : {"plot.png", "plot.svg"}) {
        const std::filesystem::path file = dir / name;
        const auto r = testing::runCli(
            {"compare", path.string(), "Phone == a", "Phone == b", "--plot", file.string()});
        if (r.exitCode == 1 &&
            r.err.find("built without the charts library") != std::string::npos) {
            GTEST_SKIP() << "this prosodb has no charts library (Qt): " << r.err;
        }
        ASSERT_EQ(r.exitCode, 0) << r.err;
        ASSERT_TRUE(std::filesystem::exists(file));
        std::ifstream in(file, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
        if (name == "plot.png") {
            EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
        } else {
            EXPECT_NE(bytes.find("<svg"), std::string::npos);
            EXPECT_NE(bytes.find("Phone == a"), std::string::npos);  // the legend
        }
    }
}

TEST_F(CompareTest, OneQueryIsAUsageError) {
    EXPECT_EQ(testing::runCli({"compare", path.string(), "Phone == a"}).exitCode, 2);
}

TEST_F(CompareTest, LabelsMustMatchTheQueries) {
    EXPECT_EQ(
        testing::runCli({"compare", path.string(), "Phone == a", "Phone == b", "--label", "A"})
            .exitCode,
        2);
}

}  // namespace
}  // namespace prosodb
