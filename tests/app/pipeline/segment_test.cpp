// tests/app/pipeline/segment_test.cpp: real recordings (the ae database's) segmented from their
// prompts into the thesis hierarchy; the refusals that leave bundles as they were.
#include "app/pipeline/segment.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "app/analysis/boundary_agreement.h"
#include "app/pipeline/festival_run.h"
#include "app/pipeline/import_audio.h"
#include "app/pipeline/import_emudb.h"
#include "db/annotation_editor.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "importers/sphinx_model.h"
#include "schema/error.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb::pipeline {
namespace {

namespace fs = std::filesystem;

const std::vector<std::pair<std::string, std::string>> kAePrompts{
    {"msajc003", "amongst her friends she was considered beautiful"},
    {"msajc010", "it is futile to offer any further resistance"},
    {"msajc012", "the chill wind caused them to shiver violently"},
    {"msajc015", "he emphasized his strengths while concealing his weaknesses"},
    {"msajc022", "itches are always so tempting to scratch"},
    {"msajc023", "I'll hedge my bets and take no risks"},
    {"msajc057", "this new display attracts more customers than ever"},
};

fs::path aeRoot() {
    return testing::sharedData() / "emu-ae/ae_emuDB";
}

fs::path aeWave(const std::string& bundle) {
    return aeRoot() / "0000_ses" / (bundle + "_bndl") / (bundle + ".wav");
}

class SegmentTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (testing::sharedData().empty() || !fs::exists(aeRoot()))
            GTEST_SKIP() << "needs ../shared/data/emu-ae (the ae recordings)";
        if (!findFestival())
            GTEST_SKIP() << "needs festival (apt install festival festlex-cmu), not on PATH";
        if (!importers::findSphinxModel())
            GTEST_SKIP() << "needs the Sphinx model (apt install pocketsphinx-en-us)";
        corpus.emplace(db::Corpus::create(dir / "c.prosodb"));
    }

    // The first `n` ae recordings imported (copied beside the corpus) with their prompts.
    SegmentOptions importAe(std::size_t n) {
        std::vector<fs::path> waves;
        SegmentOptions options;
        for (std::size_t i = 0; i < n; ++i) {
            const auto& [bundle, text] = kAePrompts[i];
            fs::copy_file(aeWave(bundle), dir / (bundle + ".wav"));
            waves.push_back(dir / (bundle + ".wav"));
            options.prompts.push_back({bundle, text, "prompts.tsv:" + std::to_string(i + 1)});
        }
        importAudio(*corpus, waves, {});
        return options;
    }

    schema::Annotation annotation(const std::string& bundle) {
        return corpus->hierarchy().readAnnotation(
            corpus->sessions().findBundle("0000", bundle)->id);
    }

    std::vector<std::string> labels(const std::string& bundle, const std::string& level) {
        std::vector<std::string> out;
        for (const schema::Item& i : annotation(bundle).items)
            if (i.level == level) out.push_back(i.labels.front().value);
        return out;
    }

    testing::TempDir dir;
    std::optional<db::Corpus> corpus;
};

TEST_F(SegmentTest, ARecordingGetsTheWholeHierarchyWithTimesConfidencesAndItsPrompt) {
    const SegmentSummary summary = segmentBundles(*corpus, importAe(1));
    ASSERT_EQ(summary.segmented.size(), 1u);
    EXPECT_TRUE(summary.failed.empty());
    EXPECT_EQ(summary.segmented[0].bundle, "0000/msajc003");
    EXPECT_EQ(summary.segmented[0].words, 7u);
    EXPECT_EQ(corpus->sessions().findBundle("0000", "msajc003")->prompt, kAePrompts[0].second);
    EXPECT_EQ(labels("msajc003", "Utterance"),
              std::vector<std::string>{"amongst her friends she was considered beautiful"});
    const auto words = labels("msajc003", "Word");
    EXPECT_EQ(words.front(), "amongst");
    EXPECT_EQ(words.back(), "beautiful");
    // ARPAbet with stress digits: "beautiful" is B Y UW1 T AH0 F AH0 L in the CMU dictionary.
    const auto phonemes = labels("msajc003", "Phoneme");
    EXPECT_NE(std::find(phonemes.begin(), phonemes.end(), "UW1"), phonemes.end());
    const schema::Annotation a = annotation("msajc003");
    std::int64_t next = 0;
    std::size_t confident = 0;
    for (const schema::Item& i : a.items) {
        if (i.level != "Phonetic") continue;
        EXPECT_EQ(*i.sampleStart, next);  // Segments abut from the first sample.
        next = *i.sampleStart + *i.sampleDur + 1;
        if (i.confidence) {
            EXPECT_GE(*i.confidence, 0.0);
            EXPECT_LE(*i.confidence, 1.0);
            ++confident;
        }
    }
    EXPECT_EQ(next, corpus->sessions().findBundle("0000", "msajc003")->samples);
    EXPECT_EQ(confident, summary.segmented[0].phones + summary.segmented[0].pauses - 1);
    // The recording starts and ends in silence: pauses there.
    const auto phones = labels("msajc003", "Phonetic");
    EXPECT_EQ(phones.front(), "pau");
    EXPECT_EQ(phones.back(), "pau");
}

TEST_F(SegmentTest, SegmentingAgainGivesTheSameAnnotation) {
    SegmentOptions options = importAe(1);
    segmentBundles(*corpus, options);
    const schema::Annotation first = annotation("msajc003");
    options.replace = true;
    segmentBundles(*corpus, options);
    const schema::Annotation second = annotation("msajc003");
    ASSERT_EQ(first.items.size(), second.items.size());
    for (std::size_t i = 0; i < first.items.size(); ++i) {
        EXPECT_EQ(first.items[i].sampleStart, second.items[i].sampleStart);
        EXPECT_EQ(first.items[i].confidence, second.items[i].confidence);
        EXPECT_EQ(first.items[i].labels.front().value, second.items[i].labels.front().value);
    }
}

TEST_F(SegmentTest, ASegmentedBundleIsRefusedWithoutReplaceAndLeftAsItWas) {
    SegmentOptions options = importAe(1);
    segmentBundles(*corpus, options);
    const std::size_t items = annotation("msajc003").items.size();
    const SegmentSummary again = segmentBundles(*corpus, options);
    ASSERT_EQ(again.failed.size(), 1u);
    EXPECT_NE(again.failed[0].reason.find("--replace"), std::string::npos)
        << again.failed[0].reason;
    EXPECT_EQ(annotation("msajc003").items.size(), items);
}

TEST_F(SegmentTest, HandEditsAreReplacedOnlyWithForce) {
    SegmentOptions options = importAe(1);
    segmentBundles(*corpus, options);
    const schema::RowId id = corpus->sessions().findBundle("0000", "msajc003")->id;
    const schema::Item second = corpus->hierarchy().items(id, "Phonetic")[1];
    db::AnnotationEditor(*corpus, "tester")
        .moveBoundary(id, "Phonetic", second.localId, db::BoundarySide::kStart,
                      *second.sampleStart + 40);
    options.replace = true;
    const SegmentSummary refused = segmentBundles(*corpus, options);
    ASSERT_EQ(refused.failed.size(), 1u);
    EXPECT_NE(refused.failed[0].reason.find("hand edit"), std::string::npos);
    EXPECT_NE(refused.failed[0].reason.find("--force"), std::string::npos);
    EXPECT_EQ(*corpus->hierarchy().items(id, "Phonetic")[1].sampleStart, *second.sampleStart + 40);
    options.force = true;
    EXPECT_EQ(segmentBundles(*corpus, options).segmented.size(), 1u);
    EXPECT_EQ(*corpus->hierarchy().items(id, "Phonetic")[1].sampleStart, *second.sampleStart);
}

TEST_F(SegmentTest, FailingBundlesAreReportedByNameAndTheOthersWritten) {
    SegmentOptions options = importAe(3);
    options.prompts[1].text = "";                                   // An empty prompt.
    fs::remove(dir / "msajc012.wav");                               // Audio gone.
    options.prompts.push_back({"nosuch", "a b", "prompts.tsv:9"});  // No such bundle.
    const SegmentSummary summary = segmentBundles(*corpus, options);
    ASSERT_EQ(summary.segmented.size(), 1u);
    EXPECT_EQ(summary.segmented[0].bundle, "0000/msajc003");
    ASSERT_EQ(summary.failed.size(), 3u);
    std::string all;
    for (const auto& f : summary.failed) all += f.bundle + ": " + f.reason + "\n";
    EXPECT_NE(all.find("nosuch: prompts.tsv:9: the corpus has no bundle"), std::string::npos)
        << all;
    EXPECT_NE(all.find("0000/msajc010: prompts.tsv:2: the prompt is empty"), std::string::npos)
        << all;
    EXPECT_NE(all.find("0000/msajc012: "), std::string::npos) << all;
    EXPECT_TRUE(annotation("msajc010").items.empty());
    EXPECT_TRUE(annotation("msajc012").items.empty());
}

TEST_F(SegmentTest, APromptThatCannotFitTheRecordingFails) {
    SegmentOptions options = importAe(1);
    std::string longText;
    for (int i = 0; i < 60; ++i) longText += "extraordinarily ";
    options.prompts[0].text = longText;
    const SegmentSummary summary = segmentBundles(*corpus, options);
    ASSERT_EQ(summary.failed.size(), 1u);
    EXPECT_TRUE(annotation("msajc003").items.empty());
}

TEST_F(SegmentTest, TheUserLexiconWinsAndUnknownWordsAreListed) {
    SegmentOptions options = importAe(1);
    // "her" said with a full vowel and a made-up word in the prompt.
    testing::writeText(dir / "lexicon.dict", "HER  HH EH1 R\n");
    options.lexicon = dir / "lexicon.dict";
    options.prompts[0].text = "amongst her friends she was considered zorblatt";
    const SegmentSummary summary = segmentBundles(*corpus, options);
    ASSERT_EQ(summary.segmented.size(), 1u);
    EXPECT_EQ(summary.lettersToSound, std::vector<std::string>{"zorblatt"});
    const auto phonemes = labels("msajc003", "Phoneme");
    // amongst = AH0 M AH1 NG S T, then her: HH EH1 R.
    ASSERT_GT(phonemes.size(), 9u);
    EXPECT_EQ(phonemes[6], "HH");
    EXPECT_EQ(phonemes[7], "EH1");
    EXPECT_EQ(phonemes[8], "R");
}

TEST_F(SegmentTest, TheDtwAlignerSegmentsTooAndTheBundlePatternSelects) {
    SegmentOptions options = importAe(2);
    options.aligner = AlignerKind::kDtw;
    options.bundlePattern = "c010$";
    const SegmentSummary summary = segmentBundles(*corpus, options);
    ASSERT_EQ(summary.segmented.size(), 1u);
    EXPECT_EQ(summary.segmented[0].bundle, "0000/msajc010");
    EXPECT_TRUE(annotation("msajc003").items.empty());
    EXPECT_EQ(labels("msajc010", "Word").size(), 8u);
}

TEST_F(SegmentTest, BadOptionsStopEveryBundle) {
    SegmentOptions options = importAe(1);
    options.bundlePattern = "(";
    EXPECT_THROW(segmentBundles(*corpus, options), schema::Error);
    options.bundlePattern.clear();
    options.jobs = 0;
    EXPECT_THROW(segmentBundles(*corpus, options), schema::Error);
    options.jobs = 1;
    options.lexicon = dir / "missing.dict";
    EXPECT_THROW(segmentBundles(*corpus, options), schema::Error);
    EXPECT_TRUE(annotation("msajc003").items.empty());
}

// The ae recordings' hand-labelled word boundaries against both aligners (issue 19's figure;
// docs/segmentation.md). Pauses are not words: the boundaries are each word's start and end,
// a boundary between two words counted once.
TEST_F(SegmentTest, WordBoundariesOfTheAeRecordingsAgreeWithTheHandLabels) {
    db::Corpus reference = db::Corpus::create(dir / "ref.prosodb");
    importEmuDb(reference, aeRoot(), {false, false});
    SegmentOptions options = importAe(kAePrompts.size());
    options.jobs = 2;
    for (const AlignerKind aligner : {AlignerKind::kHmm, AlignerKind::kDtw}) {
        options.aligner = aligner;
        options.replace = true;
        ASSERT_EQ(segmentBundles(*corpus, options).segmented.size(), kAePrompts.size());
        std::vector<std::vector<analysis::TimedSpan>> ref, hyp;
        for (const auto& [bundle, text] : kAePrompts) {
            const schema::Bundle b = *reference.sessions().findBundle("0000", bundle);
            ref.push_back(analysis::levelSpans(reference.hierarchy().readAnnotation(b.id), "Word",
                                               b.sampleRate));
            hyp.push_back(analysis::levelSpans(annotation(bundle), "Word", b.sampleRate));
        }
        const analysis::BoundaryAgreement a = analysis::compareBoundaries(ref, hyp);
        EXPECT_EQ(a.sequencesSkipped, 0u);
        std::cout << alignerName(aligner) << ": " << a.boundaries << " word boundaries, "
                  << 100 * a.share(a.within20ms) << " % within 20 ms, "
                  << 100 * a.share(a.within50ms) << " % within 50 ms, mean error "
                  << 1000 * a.meanAbsoluteError << " ms\n";
        // What the aligners reach today (docs/segmentation.md); issue 19 asks 80 % and 95 %.
        if (aligner == AlignerKind::kHmm) {
            EXPECT_GE(a.share(a.within20ms), 0.67);
            EXPECT_GE(a.share(a.within50ms), 0.88);
        } else {
            EXPECT_GE(a.share(a.within20ms), 0.45);
            EXPECT_GE(a.share(a.within50ms), 0.70);
        }
    }
}

}  // namespace
}  // namespace prosodb::pipeline
