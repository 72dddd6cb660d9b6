// tests/app/pipeline/import_festival_test.cpp: Festival run on text lines, its structure and waves
// stored in a corpus.
#include "app/pipeline/import_festival.h"

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "app/pipeline/media_check.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "dsp/pitch.h"
#include "dsp/sound.h"
#include "importers/arpabet.h"
#include "importers/audio_file.h"
#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;

#define PROSODB_REQUIRE_FESTIVAL() \
    if (!pipeline::findFestival()) \
    GTEST_SKIP() << "needs festival (apt install festival festlex-cmu), which is not on PATH"

class FestivalImportTest : public ::testing::Test {
protected:
    fs::path textFile(const std::string& name, const std::string& text) {
        const fs::path p = dir / name;
        std::ofstream(p) << text;
        return p;
    }
    db::Corpus corpus() { return db::Corpus::open(dir / "c.prosodb"); }
    void SetUp() override { db::Corpus::create(dir / "c.prosodb"); }

    // Median F0 of the voiced frames of a bundle's wave, Hz.
    double medianF0(db::Corpus& c, const schema::Bundle& b) {
        const schema::AudioData audio = importers::readAudio(c.mediaRoot() / b.media.path);
        const dsp::Sound sound(audio.samples, audio.info.channels, audio.info.sampleRate);
        dsp::PitchSettings settings;
        settings.pitchFloor = 50;
        settings.pitchCeiling = 400;
        std::vector<double> voiced;
        for (double f : dsp::analysePitch(sound, settings).frequency) {
            if (f > 0) voiced.push_back(f);
        }
        std::sort(voiced.begin(), voiced.end());
        return voiced.empty() ? 0 : voiced[voiced.size() / 2];
    }

    testing::TempDir dir;
};

TEST_F(FestivalImportTest, EachLineBecomesABundleWithItsWave) {
    PROSODB_REQUIRE_FESTIVAL();
    db::Corpus c = corpus();
    const auto summary = pipeline::importFestival(
        c, {textFile("lines.txt", "Is that Susan?\n\n# a comment\nabout\n")}, {});
    EXPECT_EQ(summary.bundles, (std::vector<std::string>{"lines_001", "lines_004"}));
    for (const std::string& name : summary.bundles) {
        const auto b = c.sessions().findBundle("0000", name);
        ASSERT_TRUE(b) << name;
        EXPECT_EQ(pipeline::checkMedia(c, *b, true).state, pipeline::MediaState::kOk) << name;
        const schema::AudioInfo info = importers::readAudioInfo(c.mediaRoot() / b->media.path);
        EXPECT_EQ(info.frames, b->samples);
        EXPECT_EQ(info.sampleRate, b->sampleRate);
    }
}

TEST_F(FestivalImportTest, PhoneticSegmentsTileTheWaveFromItsStart) {
    PROSODB_REQUIRE_FESTIVAL();
    db::Corpus c = corpus();
    pipeline::importFestival(c, {textFile("s.txt", "Where is my coat?\n")}, {});
    const auto b = c.sessions().findBundle("0000", "s_001");
    const auto segments = c.hierarchy().items(b->id, "Phonetic");
    ASSERT_GT(segments.size(), 5u);
    std::int64_t next = 0;
    for (const auto& s : segments) {
        EXPECT_EQ(*s.sampleStart, next);
        EXPECT_GE(*s.sampleDur, 0);
        next = *s.sampleStart + *s.sampleDur + 1;
    }
    EXPECT_LE(next, b->samples);
    EXPECT_GT(next, b->samples / 2);  // Festival's wave ends with its final pause.
    EXPECT_EQ(*segments.front().label("Phonetic"), "pau");
}

TEST_F(FestivalImportTest, WordsDominateSyllablesPhonemesAndPhoneticSegments) {
    PROSODB_REQUIRE_FESTIVAL();
    db::Corpus c = corpus();
    pipeline::importFestival(c, {textFile("s.txt", "Did they come?\n")}, {});
    const auto b = c.sessions().findBundle("0000", "s_001");
    db::HierarchyStore& h = c.hierarchy();
    const auto words = h.items(b->id, "Word");
    ASSERT_EQ(words.size(), 3u);
    EXPECT_EQ(*words[2].label("Word"), "come");
    std::size_t phonetic = 0;
    for (const auto& w : words) {
        EXPECT_FALSE(h.descendants(b->id, w.localId, "Syllable").empty()) << *w.label("Word");
        EXPECT_FALSE(h.descendants(b->id, w.localId, "Phoneme").empty()) << *w.label("Word");
        phonetic += h.descendants(b->id, w.localId, "Phonetic").size();
        EXPECT_EQ(h.ancestors(b->id, w.localId, "Utterance").size(), 1u);
    }
    std::size_t pauses = 0;
    for (const auto& s : h.items(b->id, "Phonetic")) {
        const bool pause = *s.label("Phonetic") == "pau";
        pauses += pause;
        EXPECT_EQ(h.ancestors(b->id, s.localId, "Word").size(), pause ? 0u : 1u)
            << *s.label("Phonetic");
    }
    EXPECT_EQ(phonetic + pauses, h.items(b->id, "Phonetic").size());
    // Word times derive from their segments: "come" ends where its last phone ends.
    const auto comeSegments = h.descendants(b->id, words[2].localId, "Phonetic");
    for (const auto& s : h.items(b->id, "Phonetic")) {
        if (s.localId == comeSegments.back()) {
            EXPECT_EQ(*words[2].derivedEnd, *s.sampleStart + *s.sampleDur);
        }
    }
}

TEST_F(FestivalImportTest, PhonemesAreArpabetWithTheSyllablesStress) {
    PROSODB_REQUIRE_FESTIVAL();
    db::Corpus c = corpus();
    pipeline::importFestival(c, {textFile("w.txt", "about\n")}, {});
    const auto b = c.sessions().findBundle("0000", "w_001");
    std::string phonemes;
    for (const auto& p : c.hierarchy().items(b->id, "Phoneme")) {
        const std::string& label = *p.label("Phoneme");
        EXPECT_TRUE(importers::parseArpabet(label)) << label;
        phonemes += (phonemes.empty() ? "" : " ") + label;
    }
    EXPECT_EQ(phonemes, "AH0 B AW1 T");
    std::string syllables;
    for (const auto& s : c.hierarchy().items(b->id, "Syllable")) syllables += *s.label("Syllable");
    EXPECT_EQ(syllables, "WS");
}

TEST_F(FestivalImportTest, SessionIsTaggedWithSpeakerAndCondition) {
    PROSODB_REQUIRE_FESTIVAL();
    db::Corpus c = corpus();
    pipeline::FestivalImportOptions options;
    options.session = "loud";
    options.speaker = "kal";
    options.condition = "loud";
    options.controls.gain = 1.5;
    pipeline::importFestival(c, {textFile("w.txt", "marry\n")}, options);
    const auto s = c.sessions().findSession("loud");
    ASSERT_TRUE(s);
    EXPECT_EQ(s->condition, "loud");
    EXPECT_EQ(s->speakerName, "kal");
}

TEST_F(FestivalImportTest, TooMuchGainIsReportedAsClippedSamples) {
    PROSODB_REQUIRE_FESTIVAL();
    db::Corpus c = corpus();
    const fs::path text = textFile("w.txt", "about\n");
    EXPECT_EQ(pipeline::importFestival(c, {text}, {}).clippedSamples, 0u);
    pipeline::FestivalImportOptions loud;
    loud.session = "loud";
    loud.controls.gain = 4;  // kal_diphone peaks near 0.7 of full scale.
    EXPECT_GT(pipeline::importFestival(c, {text}, loud).clippedSamples, 0u);
}

TEST_F(FestivalImportTest, DurationStretchMakesTheBundleLonger) {
    PROSODB_REQUIRE_FESTIVAL();
    db::Corpus c = corpus();
    const fs::path text = textFile("w.txt", "Can you go with us?\n");
    pipeline::importFestival(c, {text}, {});
    pipeline::FestivalImportOptions slow;
    slow.session = "slow";
    slow.condition = "slow";
    slow.controls.durationStretch = 1.5;
    pipeline::importFestival(c, {text}, slow);
    const auto normal = c.sessions().findBundle("0000", "w_001");
    const auto stretched = c.sessions().findBundle("slow", "w_001");
    const double ratio =
        static_cast<double>(stretched->samples) / static_cast<double>(normal->samples);
    EXPECT_NEAR(ratio, 1.5, 0.15);
    const auto n = c.hierarchy().items(normal->id, "Phonetic");
    const auto s = c.hierarchy().items(stretched->id, "Phonetic");
    ASSERT_EQ(n.size(), s.size());
    EXPECT_NEAR(static_cast<double>(*s[2].sampleDur) / static_cast<double>(*n[2].sampleDur), 1.5,
                0.05);
}

TEST_F(FestivalImportTest, F0MeanMovesThePitchOfTheWave) {
    PROSODB_REQUIRE_FESTIVAL();
    db::Corpus c = corpus();
    const fs::path text = textFile("w.txt", "Are you angry?\n");
    pipeline::FestivalImportOptions low, high;
    low.session = "low";
    low.controls.f0Mean = 90;
    high.session = "high";
    high.controls.f0Mean = 160;
    pipeline::importFestival(c, {text}, low);
    pipeline::importFestival(c, {text}, high);
    const double f0Low = medianF0(c, *c.sessions().findBundle("low", "w_001"));
    const double f0High = medianF0(c, *c.sessions().findBundle("high", "w_001"));
    EXPECT_NEAR(f0High / f0Low, 160.0 / 90.0, 0.25) << f0Low << " Hz vs " << f0High << " Hz";
}

TEST_F(FestivalImportTest, SecondImportOfTheSameLinesIsAConflictAndChangesNothing) {
    PROSODB_REQUIRE_FESTIVAL();
    db::Corpus c = corpus();
    const fs::path text = textFile("w.txt", "seed\nseat\n");
    pipeline::importFestival(c, {text}, {});
    try {
        pipeline::importFestival(c, {text}, {});
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kConflict);
        EXPECT_EQ(e.where(), text.string() + ":1");
    }
    EXPECT_EQ(c.sessions().bundles().size(), 2u);
}

TEST_F(FestivalImportTest, FailedImportLeavesNoBundlesAndNoWaves) {
    PROSODB_REQUIRE_FESTIVAL();
    db::Corpus c = corpus();
    pipeline::FestivalImportOptions first;
    first.condition = "normal";
    pipeline::importFestival(c, {textFile("a.txt", "mat\n")}, first);
    pipeline::FestivalImportOptions contradicting;
    contradicting.condition = "fast";  // Session 0000 exists as normal.
    EXPECT_THROW(pipeline::importFestival(c, {textFile("b.txt", "mass\n")}, contradicting),
                 schema::Error);
    EXPECT_EQ(c.sessions().bundles().size(), 1u);
    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir / "c_festival"))
        files += entry.is_regular_file();
    EXPECT_EQ(files, 1u);
}

TEST_F(FestivalImportTest, GivenUtterancesKeepTheirBundleNames) {
    PROSODB_REQUIRE_FESTIVAL();
    db::Corpus c = corpus();
    const auto summary = pipeline::importFestival(
        c, std::vector<pipeline::FestivalText>{{"marry_1", "marry", ""}, {"marry_2", "marry", ""}},
        {});
    EXPECT_EQ(summary.bundles, (std::vector<std::string>{"marry_1", "marry_2"}));
    const auto a = c.sessions().findBundle("0000", "marry_1");
    const auto b = c.sessions().findBundle("0000", "marry_2");
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->samples, b->samples);  // Festival is deterministic.
}

TEST_F(FestivalImportTest, EmbeddedWavesAreStoredInTheCorpusAndLeaveNoFiles) {
    PROSODB_REQUIRE_FESTIVAL();
    db::Corpus c = corpus();
    pipeline::FestivalImportOptions options;
    options.embed = true;
    const auto summary = pipeline::importFestival(c, {textFile("w.txt", "face\n")}, options);
    EXPECT_TRUE(summary.mediaDir.empty());
    const auto b = c.sessions().findBundle("0000", "w_001");
    ASSERT_TRUE(b);
    EXPECT_TRUE(b->media.embedded);
    EXPECT_EQ(static_cast<std::int64_t>(c.sessions().embeddedMedia(b->id).size()), b->media.size);
    EXPECT_FALSE(fs::exists(dir / "c_festival"));
}

TEST_F(FestivalImportTest, TwoUtterancesWithOneBundleNameAreAConflict) {
    db::Corpus c = corpus();
    try {
        pipeline::importFestival(
            c, std::vector<pipeline::FestivalText>{{"x", "one", "a:1"}, {"x", "two", "a:2"}}, {});
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kConflict);
        EXPECT_EQ(e.where(), "a:2");
    }
}

TEST_F(FestivalImportTest, MissingFestivalIsNotFound) {
    ::setenv("PROSODB_FESTIVAL", (dir / "no-festival").c_str(), 1);
    db::Corpus c = corpus();
    try {
        pipeline::importFestival(c, {textFile("w.txt", "hello\n")}, {});
        ::unsetenv("PROSODB_FESTIVAL");
        FAIL() << "no error";
    } catch (const schema::Error& e) {
        ::unsetenv("PROSODB_FESTIVAL");
        EXPECT_EQ(e.kind(), schema::ErrorKind::kNotFound);
        EXPECT_NE(e.message().find("apt install festival"), std::string::npos) << e.message();
    }
}

TEST_F(FestivalImportTest, CorpusWithoutTheThesisLevelsIsRefused) {
    db::CreateOptions create;
    create.hierarchy = {};
    create.hierarchy.levels = {{"Phonetic", schema::LevelType::kSegment, {{"Phonetic", {}, {}}}}};
    db::Corpus c = db::Corpus::create(dir / "other.prosodb", create);
    EXPECT_THROW(pipeline::importFestival(c, {textFile("w.txt", "hello\n")}, {}), schema::Error);
}

}  // namespace
}  // namespace prosodb
