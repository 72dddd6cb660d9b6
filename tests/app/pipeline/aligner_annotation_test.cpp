// tests/app/pipeline/aligner_annotation_test.cpp: MFA- and WebMAUS-style TextGrids and BAS
// Partitur files imported as the whole thesis hierarchy, and exported back.
#include "app/pipeline/aligner_annotation.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "app/pipeline/export_textgrid.h"
#include "app/pipeline/import_audio.h"
#include "app/pipeline/import_textgrid.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "importers/partitur.h"
#include "importers/textgrid.h"
#include "schema/error.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb::pipeline {
namespace {

namespace fs = std::filesystem;

const fs::path kMfaGrid = fs::path(PROSODB_FIXTURES) / "about_become.TextGrid";

// A dictionary that knows the test's words, in the plain CMU form.
importers::CmuDictionary smallDictionary() {
    return importers::CmuDictionary::parse(
        "ABOUT  AH0 B AW1 T\nBECOME  B IH0 K AH1 M\nAMONGST  AH0 M AH1 NG K S T\n"
        "HER  HH ER0\nHER(2)  HH ER1\n",
        "small.dict");
}

std::vector<std::string> levelLabels(const schema::Annotation& a, const std::string& level) {
    std::vector<std::string> out;
    for (const schema::Item& i : a.items)
        if (i.level == level) out.push_back(i.labels.front().value);
    return out;
}

TEST(AlignerAnnotationTest, MfaTiersBecomeWordsSyllablesPhonemesAndTimedPhones) {
    const auto transcript = alignerTranscript(importers::readTextGrid(kMfaGrid));
    ASSERT_TRUE(transcript);
    EXPECT_EQ(transcript->alphabet, PhoneAlphabet::kArpabet);
    const schema::Annotation a =
        alignerAnnotation(*transcript, 16000, 35200, smallDictionary(), "about_become");
    EXPECT_EQ(levelLabels(a, "Utterance"), std::vector<std::string>{"about become"});
    EXPECT_EQ(levelLabels(a, "Word"), (std::vector<std::string>{"about", "become"}));
    EXPECT_EQ(levelLabels(a, "Syllable"), (std::vector<std::string>{"W", "S", "W", "S"}));
    EXPECT_EQ(levelLabels(a, "Phoneme"),
              (std::vector<std::string>{"AH0", "B", "AW1", "T", "B", "IH0", "K", "AH1", "M"}));
    // The silences are pauses; the phones keep the aligner's labels and times.
    EXPECT_EQ(levelLabels(a, "Phonetic"),
              (std::vector<std::string>{"pau", "AH0", "B", "AW1", "T", "pau", "B", "IH0", "K",
                                        "AH1", "M", "pau"}));
    for (const schema::Item& i : a.items) {
        if (i.level == "Phonetic" && i.labels.front().value == "B" && *i.sampleStart < 16000) {
            EXPECT_EQ(*i.sampleStart, 9280);  // floor(0.58 s * 16 kHz).
        }
    }
}

TEST(AlignerAnnotationTest, SampaPhonesTakeTheirStressFromTheMatchingPronunciation) {
    AlignerTranscript t;
    t.alphabet = PhoneAlphabet::kSampa;
    t.wordTier = "ORT-MAU";
    t.phoneTier = "MAU";
    t.words = {{"", 0, 0.1}, {"her", 0.1, 0.3}, {"", 0.3, 0.4}};
    t.phones = {{"<p:>", 0, 0.1}, {"h", 0.1, 0.15}, {"3:", 0.15, 0.3}, {"<p:>", 0.3, 0.4}};
    const schema::Annotation a = alignerAnnotation(t, 1000, 400, smallDictionary(), "her");
    // HH ER is the first pronunciation's phones (HH ER0).
    EXPECT_EQ(levelLabels(a, "Phoneme"), (std::vector<std::string>{"HH", "ER0"}));
    EXPECT_EQ(levelLabels(a, "Phonetic"), (std::vector<std::string>{"pau", "h", "3:", "pau"}));
}

TEST(AlignerAnnotationTest, AnUnknownSampaSymbolIsRefusedNamingIt) {
    AlignerTranscript t;
    t.alphabet = PhoneAlphabet::kSampa;
    t.phoneTier = "MAU";
    t.words = {{"her", 0, 0.2}};
    t.phones = {{"h", 0, 0.1}, {"X~", 0.1, 0.2}};
    try {
        alignerAnnotation(t, 1000, 200, smallDictionary(), "x.TextGrid");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
        EXPECT_NE(std::string(e.what()).find("X~"), std::string::npos) << e.what();
    }
}

TEST(AlignerAnnotationTest, APhoneOutsideEveryWordIsRefused) {
    AlignerTranscript t;
    t.phoneTier = "phones";
    t.wordTier = "words";
    t.words = {{"her", 0, 0.1}};
    t.phones = {{"HH", 0, 0.05}, {"ER0", 0.05, 0.1}, {"T", 0.1, 0.2}};
    EXPECT_THROW(alignerAnnotation(t, 1000, 200, smallDictionary(), "x"), schema::Error);
}

TEST(AlignerAnnotationTest, WebMausTiersAreFoundAndReadAsSampa) {
    importers::TextGrid grid;
    importers::TextGridTier ort{
        "ORT-MAU", true, 0, 0.4, {{0, 0.1, ""}, {0.1, 0.3, "her"}, {0.3, 0.4, ""}}, {}};
    importers::TextGridTier mau{
        "MAU",
        true,
        0,
        0.4,
        {{0, 0.1, "<p:>"}, {0.1, 0.15, "h"}, {0.15, 0.3, "3:"}, {0.3, 0.4, "<p:>"}},
        {}};
    grid.tiers = {ort, mau};
    const auto t = alignerTranscript(grid);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->alphabet, PhoneAlphabet::kSampa);
    EXPECT_EQ(t->wordTier, "ORT-MAU");
    grid.tiers[1].name = "phones";
    EXPECT_FALSE(alignerTranscript(grid));
}

TEST(AlignerAnnotationTest, APartiturFilesWordsAreTimedByTheirPhones) {
    const fs::path par = testing::sharedData() / "emu-ae-legacy/msajc003.par";
    if (testing::sharedData().empty() || !fs::exists(par))
        GTEST_SKIP() << "needs ../shared/data/emu-ae-legacy";
    const importers::PartiturFile file = importers::readPartitur(par);
    EXPECT_EQ(file.sampleRate, 20000);
    EXPECT_EQ(file.words.at(6), "beautiful");
    const AlignerTranscript t = alignerTranscript(file);
    ASSERT_EQ(t.words.size(), 7u);
    EXPECT_EQ(t.words[0].text, "amongst");
    EXPECT_DOUBLE_EQ(t.words[0].start, 3800 / 20000.0);  // Its first MAU phone, "@".
    EXPECT_DOUBLE_EQ(t.words[0].end, 13800 / 20000.0);   // Its last, "t", ends at 12000 + 1799.
}

TEST(AlignerAnnotationTest, APartiturWithoutSampleRateOrMauIsRefused) {
    EXPECT_THROW(importers::parsePartitur("LHD: Partitur 1.3\nLBD:\nMAU: 0 9 -1 <p:>\n", "a.par"),
                 schema::Error);
    EXPECT_THROW(importers::parsePartitur("SAM: 16000\nLBD:\nORT: 0 a\n", "a.par"), schema::Error);
    EXPECT_THROW(importers::parsePartitur("SAM: 16000\nLBD:\nMAU: 0 9 3 a\n", "a.par"),
                 schema::Error);  // Word 3 is not in ORT.
}

// Import into a thesis corpus, export, and the words and phones come back as they went in.
TEST(AlignerAnnotationTest, AnMfaTextGridRoundTripsThroughTheThesisHierarchy) {
    testing::TempDir dir;
    db::Corpus corpus = db::Corpus::create(dir / "c.prosodb");
    fs::copy_file(kMfaGrid, dir / "about_become.TextGrid");
    testing::writeAudio(dir / "about_become.wav", testing::sine(200, 16000, 35200), 16000, 1);
    testing::writeText(dir / "small.dict", "ABOUT  AH0 B AW1 T\nBECOME  B IH0 K AH1 M\n");
    TextGridImportOptions options;
    options.dictionary = dir / "small.dict";
    const TextGridImportSummary summary =
        importTextGrids(corpus, {dir / "about_become.TextGrid"}, options);
    EXPECT_EQ(summary.alignerFiles, 1u);
    const schema::RowId id = corpus.sessions().findBundle("0000", "about_become")->id;
    const schema::Annotation a = corpus.hierarchy().readAnnotation(id);
    EXPECT_EQ(levelLabels(a, "Phoneme").size(), 9u);
    exportTextGrids(corpus, dir / "out");
    const importers::TextGrid in = importers::readTextGrid(kMfaGrid);
    const importers::TextGrid out = importers::readTextGrid(dir / "out/about_become.TextGrid");
    const importers::TextGridTier* words = nullptr;
    const importers::TextGridTier* phones = nullptr;
    for (const auto& t : out.tiers) {
        if (t.name == "Word") words = &t;
        if (t.name == "Phonetic") phones = &t;
    }
    ASSERT_TRUE(words && phones);
    std::vector<importers::TextGridInterval> inWords;
    for (const auto& iv : in.tiers[0].intervals)
        if (!iv.text.empty()) inWords.push_back(iv);
    std::vector<importers::TextGridInterval> outWords;
    for (const auto& iv : words->intervals)
        if (!iv.text.empty()) outWords.push_back(iv);
    ASSERT_EQ(outWords.size(), inWords.size());
    for (std::size_t i = 0; i < inWords.size(); ++i) {
        EXPECT_EQ(outWords[i].text, inWords[i].text);
        EXPECT_NEAR(outWords[i].xmin, inWords[i].xmin, 1.0 / 16000);
        EXPECT_NEAR(outWords[i].xmax, inWords[i].xmax, 1.0 / 16000);
    }
    ASSERT_EQ(phones->intervals.size(), in.tiers[1].intervals.size());
    for (std::size_t i = 0; i < phones->intervals.size(); ++i) {
        const std::string expected =
            in.tiers[1].intervals[i].text == "sil" ? "pau" : in.tiers[1].intervals[i].text;
        EXPECT_EQ(phones->intervals[i].text, expected) << i;
        EXPECT_NEAR(phones->intervals[i].xmin, in.tiers[1].intervals[i].xmin, 1.0 / 16000) << i;
    }
}

TEST(AlignerAnnotationTest, TheAePartiturFilesImportIntoTheThesisHierarchy) {
    const fs::path legacy = testing::sharedData() / "emu-ae-legacy";
    const fs::path ae = testing::sharedData() / "emu-ae/ae_emuDB/0000_ses";
    if (testing::sharedData().empty() || !fs::exists(legacy))
        GTEST_SKIP() << "needs ../shared/data/emu-ae-legacy and emu-ae";
    if (!fs::exists("/usr/share/festival/dicts/cmu/cmudict-0.4.out"))
        GTEST_SKIP() << "needs Festival's CMU dictionary (apt install festlex-cmu)";
    testing::TempDir dir;
    db::Corpus corpus = db::Corpus::create(dir / "c.prosodb");
    fs::copy_file(ae / "msajc003_bndl/msajc003.wav", dir / "msajc003.wav");
    fs::copy_file(legacy / "msajc003.par", dir / "msajc003.par");
    importAudio(corpus, {dir / "msajc003.wav"}, {});
    importTextGrids(corpus, {dir / "msajc003.par"}, {});
    const schema::Annotation a =
        corpus.hierarchy().readAnnotation(corpus.sessions().findBundle("0000", "msajc003")->id);
    EXPECT_EQ(levelLabels(a, "Word").size(), 7u);
    const auto phonemes = levelLabels(a, "Phoneme");
    // "beautiful" = B Y UW1 T AH0 F AH0 L, matched to MAU's b j u: t I f @ l (stress from the
    // dictionary; MAU's I is IH, so the dictionary's own syllables do not match: stress vowel
    // by vowel).
    ASSERT_GE(phonemes.size(), 8u);
    EXPECT_EQ(phonemes[phonemes.size() - 6], "UW1");
}

}  // namespace
}  // namespace prosodb::pipeline
