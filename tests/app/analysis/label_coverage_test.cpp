// tests/app/analysis/label_coverage_test.cpp: a corpus's own phoneme labels counted for coverage.
#include "app/analysis/label_coverage.h"

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/app/analysis/track_corpus.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

TEST(LabelCoverage, PhonemesCountWithAndWithoutTheirStress) {
    const analysis::PhonemeCoverage c =
        analysis::labelCoverage({"AH0", "ah1", "AH", "B", "b", "AH1"});
    const auto ah = static_cast<std::size_t>(*importers::arpabetIndex("AH"));
    const auto b = static_cast<std::size_t>(*importers::arpabetIndex("B"));
    EXPECT_EQ(c.tokens, 6u);
    EXPECT_EQ(c.found, 6u);
    EXPECT_EQ(c.phonemes[ah], 4u);
    EXPECT_EQ(c.phonemes[b], 2u);
    EXPECT_EQ(c.vowelStress[ah][0], 1u);
    EXPECT_EQ(c.vowelStress[ah][1], 2u);
    EXPECT_EQ(c.vowelStress[ah][2], 0u);
}

TEST(LabelCoverage, OtherLabelsAreListedOnceAndEmptyOnesSkipped) {
    const analysis::PhonemeCoverage c =
        analysis::labelCoverage({"pau", "AH7", "B1", "", "pau", "T"});
    EXPECT_EQ(c.tokens, 5u);
    EXPECT_EQ(c.found, 1u);
    EXPECT_EQ(c.outOfDictionary, (std::vector<std::string>{"pau", "AH7", "B1"}));
    EXPECT_EQ(c.missingPhonemes().size(), 38u);
}

TEST(LabelCoverage, ACorpusLevelIsCountedThroughItsLabels) {
    testing::TempDir dir;
    const auto path = dir / "c.prosodb";
    {
        schema::RowId s = 0;
        db::Corpus corpus = testing::createPhoneToneCorpus(path, s);
        testing::addPhoneBundle(
            corpus, s, "x", 10000,
            {{"AA1", 0, 999}, {"pau", 1000, 999}, {"AA1", 2000, 999}, {"Z", 3000, 999}});
    }
    const analysis::PhonemeCoverage c = analysis::corpusPhonemeCoverage(path, "Phone");
    EXPECT_EQ(c.tokens, 4u);
    EXPECT_EQ(c.vowelStress[0][1], 2u);
    EXPECT_EQ(c.outOfDictionary, std::vector<std::string>{"pau"});
    EXPECT_THROW(analysis::corpusPhonemeCoverage(path, "Phoneme"), schema::Error);
}

}  // namespace
}  // namespace prosodb
