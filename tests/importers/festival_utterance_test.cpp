// tests/importers/festival_utterance_test.cpp: a saved Festival dump parsed, mapped to ARPAbet and
// to the thesis hierarchy.
#include "importers/festival_utterance.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "importers/festival_script.h"
#include "schema/error.h"

namespace prosodb {
namespace {

namespace fs = std::filesystem;
using importers::FestivalUtterance;

// Festival 2.5 with kal_diphone on "Is that Susan?" and "He said "hello" \ 1999 times, didn't he?".
std::string fixture() {
    std::ifstream in(fs::path(PROSODB_FIXTURES) / "festival_two_utterances.festival_dump",
                     std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> labels(const schema::Annotation& a,
                                const std::string& level,
                                const std::string& attribute = "") {
    std::vector<std::string> out;
    for (const auto& item : a.items) {
        if (item.level == level) out.push_back(*item.label(attribute.empty() ? level : attribute));
    }
    return out;
}

std::string dumpError(const std::string& body) {
    try {
        importers::parseFestivalDump("prosodb-festival-dump 1\n" + body, "f.dump");
    } catch (const schema::Error& e) {
        return e.where() + ": " + e.message();
    }
    return "no error";
}

const std::string kUtteranceHead =
    "utterance 1\ntext a\nrate 16000\nsamples 16000\nphrase 1 BB\nword 1 1 dt a\nsyllable 1 1 0 "
    "0\n";

TEST(FestivalUtteranceTest, DumpGivesEachUtterancesRelations) {
    const auto u = importers::parseFestivalDump(fixture(), "dump");
    ASSERT_EQ(u.size(), 2u);
    EXPECT_EQ(u[0].text, "Is that Susan?");
    EXPECT_EQ(u[0].sampleRate, 16000);
    EXPECT_EQ(u[0].samples, 21922);
    EXPECT_EQ(u[0].phrases.size(), 1u);
    EXPECT_EQ(u[0].words.size(), 3u);
    EXPECT_EQ(u[0].syllables.size(), 4u);
    EXPECT_EQ(u[0].segments.size(), 12u);
    EXPECT_EQ(u[1].text, "He said \"hello\" \\ 1999 times, didn't he?");
    EXPECT_EQ(u[1].phrases.size(), 3u);
    EXPECT_EQ(u[1].words.size(), 10u);
}

TEST(FestivalUtteranceTest, WordsKeepPartOfSpeechAndTheirToken) {
    const auto u = importers::parseFestivalDump(fixture(), "dump");
    EXPECT_EQ(u[0].words[2].name, "Susan");
    EXPECT_EQ(u[0].words[2].partOfSpeech, "nnp");
    EXPECT_EQ(u[1].words[4].name, "nineteen");
    EXPECT_EQ(u[1].words[4].token, "1999");
    EXPECT_EQ(u[1].words[6].name, "nine");
    EXPECT_EQ(u[1].words[6].token, "1999");
    EXPECT_EQ(u[1].words[3].name, "\\");
}

TEST(FestivalUtteranceTest, PhonesMapToArpabetWithTheirSyllablesStress) {
    const auto a =
        importers::festivalAnnotation(importers::parseFestivalDump(fixture(), "dump")[0], "u1");
    EXPECT_EQ(labels(a, "Phoneme"), (std::vector<std::string>{"IH1", "Z", "DH", "AE1", "T", "S",
                                                              "UW1", "Z", "AH0", "N"}));
    EXPECT_EQ(labels(a, "Phonetic"), (std::vector<std::string>{"pau", "ih", "z", "dh", "ae", "t",
                                                               "s", "uw", "z", "ax", "n", "pau"}));
}

TEST(FestivalUtteranceTest, SyllablesCarryStressAndPitchAccent) {
    const auto a =
        importers::festivalAnnotation(importers::parseFestivalDump(fixture(), "dump")[0], "u1");
    EXPECT_EQ(labels(a, "Syllable"), (std::vector<std::string>{"S", "S", "S", "W"}));
    EXPECT_EQ(labels(a, "Syllable", "Pitch_Accent"), (std::vector<std::string>{"", "", "H*", ""}));
    EXPECT_EQ(labels(a, "Word", "Accent"), (std::vector<std::string>{"W", "W", "S"}));
}

TEST(FestivalUtteranceTest, PhrasesAreLabelledWithTheirBoundaryTones) {
    const auto a =
        importers::festivalAnnotation(importers::parseFestivalDump(fixture(), "dump")[1], "u2");
    EXPECT_EQ(labels(a, "Phrase"), (std::vector<std::string>{"L-H%", "L-L%", "H-H%"}));
    EXPECT_EQ(labels(a, "Utterance"),
              (std::vector<std::string>{"He said \"hello\" \\ 1999 times, didn't he?"}));
}

TEST(FestivalUtteranceTest, SegmentsAbutAndEndWhereFestivalSaid) {
    const auto u = importers::parseFestivalDump(fixture(), "dump")[0];
    const auto a = importers::festivalAnnotation(u, "u1");
    std::int64_t next = 0;
    std::size_t k = 0;
    for (const auto& item : a.items) {
        if (item.level != "Phonetic") continue;
        EXPECT_EQ(*item.sampleStart, next) << k;
        next = *item.sampleStart + *item.sampleDur + 1;
        EXPECT_EQ(next, std::llround(u.segments[k].end * 16000)) << k;
        ++k;
    }
    EXPECT_EQ(k, 12u);
    EXPECT_EQ(next, 21489);  // round(1.343054 s × 16000 Hz), within the 21922-sample wave.
}

TEST(FestivalUtteranceTest, EveryPhonemeHangsUnderItsSyllableWordPhraseAndUtterance) {
    const auto a =
        importers::festivalAnnotation(importers::parseFestivalDump(fixture(), "dump")[1], "u2");
    std::map<std::int64_t, std::int64_t> parent;
    std::map<std::int64_t, std::string> level;
    for (const auto& item : a.items) level[item.localId] = item.level;
    for (const auto& link : a.links) {
        if (level[link.toId] != "Phonetic") {
            EXPECT_EQ(parent.count(link.toId), 0u) << "two parents for item " << link.toId;
            parent[link.toId] = link.fromId;
        }
    }
    std::size_t phonemes = 0;
    for (const auto& item : a.items) {
        if (item.level != "Phoneme") continue;
        ++phonemes;
        std::vector<std::string> chain;
        for (std::int64_t id = item.localId; parent.count(id); id = parent[id])
            chain.push_back(level[parent[id]]);
        EXPECT_EQ(chain, (std::vector<std::string>{"Syllable", "Word", "Phrase", "Utterance"}))
            << item.localId;
    }
    EXPECT_EQ(phonemes, 41u);  // 45 segments, 4 of them pauses, no syllabic consonant.
}

TEST(FestivalUtteranceTest, SyllabicConsonantGivesTwoPhonemesOfOneSegment) {
    const auto u =
        importers::parseFestivalDump("prosodb-festival-dump 1\n" + kUtteranceHead +
                                         "segment 1 0.1 b\nsegment 1 0.2 el\nend\ndone\n",
                                     "f");
    const auto a = importers::festivalAnnotation(u[0], "f");
    EXPECT_EQ(labels(a, "Phoneme"), (std::vector<std::string>{"B", "AH0", "L"}));
    std::size_t toSecond = 0;
    for (const auto& link : a.links) toSecond += link.toId == a.items.back().localId;
    EXPECT_EQ(toSecond, 2u);
}

TEST(FestivalUtteranceTest, MissingHeaderIsRefused) {
    try {
        importers::parseFestivalDump("utterance 1\n", "f.dump");
        FAIL();
    } catch (const schema::Error& e) {
        EXPECT_EQ(std::string(e.what()).find("f.dump:1"), 0u) << e.what();
    }
}

TEST(FestivalUtteranceTest, DumpWithoutDoneIsTruncated) {
    EXPECT_EQ(dumpError(kUtteranceHead + "segment 1 0.1 ax\nend\n"),
              "f.dump:10: truncated: no final \"done\" (Festival stopped early)");
}

TEST(FestivalUtteranceTest, UtteranceWithoutEndIsTruncated) {
    EXPECT_EQ(dumpError(kUtteranceHead + "segment 1 0.1 ax\n"),
              "f.dump:9: truncated: the last utterance has no \"end\"");
}

TEST(FestivalUtteranceTest, IdOutOfSequenceNamesItsLine) {
    EXPECT_EQ(dumpError(kUtteranceHead + "syllable 3 1 0 0\n"),
              "f.dump:9: syllable id 3 is out of sequence (expected 2)");
}

TEST(FestivalUtteranceTest, ReferenceToAMissingSyllableNamesItsLine) {
    EXPECT_EQ(dumpError(kUtteranceHead + "segment 2 0.1 ax\n"),
              "f.dump:9: syllable 2 does not exist (there are 1)");
}

TEST(FestivalUtteranceTest, EndTimesMustIncrease) {
    EXPECT_EQ(dumpError(kUtteranceHead + "segment 1 0.2 b\nsegment 1 0.2 ax\n"),
              "f.dump:10: segment ends at 0.2 s, not after the previous end 0.2 s");
}

TEST(FestivalUtteranceTest, PhoneOutsideTheRadioSetNamesItsLine) {
    EXPECT_EQ(dumpError(kUtteranceHead + "segment 1 0.1 qq\n"),
              "f.dump:9: phone 'qq' is not in Festival's radio phone set");
}

TEST(FestivalUtteranceTest, PhoneBetweenPausesWithoutASyllableIsRefused) {
    EXPECT_EQ(dumpError(kUtteranceHead + "segment 0 0.1 pau\nsegment 0 0.2 r\nsegment 0 0.3 pau\n"),
              "f.dump:10: phone 'r' belongs to no syllable");
    EXPECT_EQ(dumpError(kUtteranceHead + "segment 0 0.1 r\nend\ndone\n"),
              "f.dump:9: phone 'r' belongs to no syllable");
}

// ked_diphone's post-lexical rule writes "er" as "er r", the r outside SylStructure.
TEST(FestivalUtteranceTest, PostLexicalPhoneJoinsTheSyllableBeforeIt) {
    const std::string body =
        "utterance 1\ntext a\nrate 16000\nsamples 16000\nphrase 1 BB\n"
        "word 1 1 nn birch\nsyllable 1 1 1 0\nsegment 0 0.1 pau\n"
        "segment 1 0.2 b\nsegment 1 0.3 er\nsegment 0 0.4 r\n"
        "segment 1 0.5 ch\nsegment 0 0.6 pau\nend\ndone\n";
    const auto u = importers::parseFestivalDump("prosodb-festival-dump 1\n" + body, "f.dump");
    ASSERT_EQ(u.size(), 1u);
    ASSERT_EQ(u[0].segments.size(), 6u);
    EXPECT_EQ(u[0].segments[3].name, "r");
    EXPECT_EQ(u[0].segments[3].syllable, 0);
    ASSERT_EQ(u[0].segments[3].phonemes.size(), 1u);
    EXPECT_EQ(u[0].segments[3].phonemes[0].text(), "R");
    EXPECT_EQ(u[0].segments[0].syllable, -1);
}

TEST(FestivalUtteranceTest, PhoneBeforeAnySyllableJoinsTheSyllableAfterIt) {
    const auto u = importers::parseFestivalDump(
        "prosodb-festival-dump 1\n" + kUtteranceHead +
            "segment 0 0.1 pau\nsegment 0 0.2 r\nsegment 1 0.3 ax\nend\ndone\n",
        "f.dump");
    ASSERT_EQ(u[0].segments.size(), 3u);
    EXPECT_EQ(u[0].segments[1].syllable, 0);
    ASSERT_EQ(u[0].segments[2].phonemes.size(), 1u);
    EXPECT_EQ(u[0].segments[2].phonemes[0].text(), "AH0");
}

TEST(FestivalUtteranceTest, MalformedNumberNamesItsLine) {
    EXPECT_EQ(dumpError(kUtteranceHead + "segment 1 zero ax\n"),
              "f.dump:9: end time 'zero' is not a number");
}

TEST(FestivalUtteranceTest, ScriptErrorRecordIsUnsupported) {
    try {
        importers::parseFestivalDump("prosodb-festival-dump 1\nerror no LR model\n", "f.dump");
        FAIL();
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kUnsupported);
        EXPECT_EQ(e.message(), "Festival: no LR model");
    }
}

TEST(FestivalUtteranceTest, SegmentEndingAfterTheWaveIsRefused) {
    const auto u = importers::parseFestivalDump(
        "prosodb-festival-dump 1\n" + kUtteranceHead + "segment 1 2.0 ax\nend\ndone\n", "f");
    EXPECT_THROW(importers::festivalAnnotation(u[0], "f"), schema::Error);
}

TEST(FestivalUtteranceTest, ScriptQuotesTextForScheme) {
    EXPECT_EQ(importers::schemeString("say \"hi\" \\ now\t!"), "\"say \\\"hi\\\" \\\\ now !\"");
}

TEST(FestivalUtteranceTest, ControlsOutOfRangeAreRefused) {
    importers::FestivalControls c;
    c.durationStretch = 0;
    EXPECT_THROW(importers::validateFestivalControls(c), schema::Error);
    c = {};
    c.f0Mean = 5;
    EXPECT_THROW(importers::validateFestivalControls(c), schema::Error);
    c = {};
    c.voice = "kal; (exit)";
    EXPECT_THROW(importers::validateFestivalControls(c), schema::Error);
}

}  // namespace
}  // namespace prosodb
