// tests/importers/legacy_emu_test.cpp: EMU templates and hlb files parsed, merged with label files,
// and refused.
#include "importers/legacy_emu.h"

#include <algorithm>
#include <map>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/signals.h"
#include "tests/support/temp_dir.h"

namespace prosodb::importers {
namespace {

namespace fs = std::filesystem;
using schema::Error;

const fs::path kFixtureDir = PROSODB_FIXTURES;

const std::string kTemplate = R"(! a comment
level Word
level Syllable Word
level Phonetic Syllable many-to-many
level Tone Syllable
label Word Text
labfile Phonetic :type SEGMENT :extension lab :time-factor 1000
labfile Tone :type EVENT :extension tone
legal Phonetic nasal m n
path lab labels
track samples wav
track fm fms
set PrimaryExtension wav
)";

const std::string kHlb =
    "**EMU hierarchical labels** \n"
    "9\n"
    "Word Word Text\n"
    "1 C amongst\n"
    "\n"
    "Syllable Syllable\n"
    "2 W\n"
    "3 S\n"
    "\n"
    "Phonetic Phonetic\n"
    "4 V\n"
    "5 m\n"
    "6 V\n"
    "\n"
    "\n"
    "1 2 3 4 5 6\n"
    "2 4\n"
    "3 5 6\n"
    "3 5\n"
    "4\n"
    "0\n";

std::string parseFailure(const std::string& text, bool hlb) {
    try {
        if (hlb) {
            parseHlbFile(text, "b.hlb");
        } else {
            parseLegacyTemplate(text, "t.tpl", "t");
        }
    } catch (const Error& e) {
        return e.where();
    }
    return "";
}

std::vector<LegacyLabSource> phoneticLab(const LegacyTemplate& tpl, const std::string& text) {
    return {{tpl.labFileFor("Phonetic"), parseLabFile(text, "b.lab"), "b.lab"}};
}

const std::string kLab = "signal b\nnfields 1\n#\n0.1 125 H#\n0.2 125 V\n0.3 125 m\n0.4 125 V\n";

TEST(LegacyTemplateTest, LevelsLinksLabelsAndLabelFilesAreRead) {
    const LegacyTemplate tpl = parseLegacyTemplate(kTemplate, "t.tpl", "t");
    ASSERT_EQ(tpl.hierarchy.levels.size(), 4u);
    EXPECT_EQ(tpl.hierarchy.levels[0].name, "Word");
    ASSERT_EQ(tpl.hierarchy.levels[0].attributes.size(), 2u);
    EXPECT_EQ(tpl.hierarchy.levels[0].attributes[1].name, "Text");
    EXPECT_EQ(tpl.hierarchy.levels[2].type, schema::LevelType::kSegment);
    EXPECT_EQ(tpl.hierarchy.levels[3].type, schema::LevelType::kEvent);
    ASSERT_EQ(tpl.hierarchy.links.size(), 3u);
    EXPECT_EQ(tpl.hierarchy.links[1].superLevel, "Syllable");
    EXPECT_EQ(tpl.hierarchy.links[1].subLevel, "Phonetic");
    EXPECT_EQ(tpl.hierarchy.links[1].type, schema::LinkType::kManyToMany);
    EXPECT_EQ(tpl.hierarchy.links[0].type, schema::LinkType::kOneToMany);
    ASSERT_EQ(tpl.hierarchy.levels[2].attributes[0].labelGroups.size(), 1u);
    EXPECT_EQ(tpl.hierarchy.levels[2].attributes[0].labelGroups[0].values,
              (std::vector<std::string>{"m", "n"}));
    EXPECT_EQ(tpl.labFileFor("Tone")->extension, "tone");
    EXPECT_DOUBLE_EQ(tpl.labFileFor("Phonetic")->timeFactor, 1000);
    EXPECT_EQ(*tpl.pathFor("lab"), "labels");
    EXPECT_EQ(tpl.mediaExtension(), "wav");
    ASSERT_EQ(tpl.ssffTracks().size(), 1u);
    EXPECT_EQ(tpl.ssffTracks()[0].fileExtension, "fms");
}

TEST(LegacyTemplateTest, AeTemplateGivesTheEmuDbsNineLevelsAndNineLinks) {
    PROSODB_SHARED_FILE(file, "emu-ae-legacy/ae.tpl");
    const LegacyTemplate tpl = readLegacyTemplate(file);
    EXPECT_EQ(tpl.name, "ae");
    std::vector<std::string> names;
    for (const auto& l : tpl.hierarchy.levels) names.push_back(l.name);
    EXPECT_EQ(names, (std::vector<std::string>{"Utterance", "Intonational", "Intermediate", "Word",
                                               "Syllable", "Phoneme", "Phonetic", "Tone", "Foot"}));
    EXPECT_EQ(tpl.hierarchy.links.size(), 9u);
    EXPECT_EQ(tpl.hierarchy.findLevel("Phoneme")->attributes[0].labelGroups.size(), 6u);
    EXPECT_EQ(tpl.hierarchy.findLevel("Word")->attributes.size(), 3u);
}

TEST(LegacyTemplateTest, MalformedDirectivesAreRefusedWithTheirLine) {
    EXPECT_EQ(parseFailure("level A\nlevel B A sideways\n", false), "t.tpl:2");
    EXPECT_EQ(parseFailure("level A\nlabel B X\n", false), "t.tpl:2");
    EXPECT_EQ(parseFailure("level A\nlabel A\n", false), "t.tpl:2");
    EXPECT_EQ(parseFailure("level A\nlabfile A :type SEGMENT\n", false), "t.tpl:2");
    EXPECT_EQ(parseFailure("level A\nlabfile A :type ITEM :extension lab\n", false), "t.tpl:2");
    EXPECT_EQ(parseFailure("level A\nlabfile A :extension lab :time-factor -3\n", false),
              "t.tpl:2");
    EXPECT_EQ(parseFailure("level A\nlabfile A :extension\n", false), "t.tpl:2");
    EXPECT_EQ(parseFailure("level A\nlegal Nope g a b\n", false), "t.tpl:2");
    EXPECT_EQ(parseFailure("level A\nlevel B A\nlevel B A\n", false), "t.tpl:3");
    EXPECT_EQ(parseFailure("level B Ghost\n", false), "t.tpl:1");
    EXPECT_EQ(parseFailure("! nothing but a comment\n", false), "t.tpl");
}

TEST(HlbFileTest, LevelBlocksItemsAndLinkLinesAreRead) {
    const HlbFile hlb = parseHlbFile(kHlb, "b.hlb");
    EXPECT_EQ(hlb.maxId, 9);
    ASSERT_EQ(hlb.levels.size(), 3u);
    EXPECT_EQ(hlb.levels[0].name, "Word");
    EXPECT_EQ(hlb.levels[0].attributeOf(1), "Text");
    EXPECT_EQ(hlb.levels[0].items[0].labels, (std::vector<std::string>{"C", "amongst"}));
    EXPECT_EQ(hlb.levels[2].items.size(), 3u);
    EXPECT_EQ(hlb.levels[2].items[1].lineNumber, 12);
    ASSERT_EQ(hlb.links.size(), 6u);
    EXPECT_EQ(hlb.links[0].to, (std::vector<std::int64_t>{2, 3, 4, 5, 6}));
    EXPECT_TRUE(hlb.links[5].to.empty());
}

TEST(HlbFileTest, ThesisA01FixtureHasItsSixLevels) {
    const HlbFile hlb = readHlbFile(kFixtureDir / "a01.hlb");
    EXPECT_EQ(hlb.maxId, 183);
    ASSERT_EQ(hlb.levels.size(), 6u);
    EXPECT_EQ(hlb.findLevel("Word")->items.size(), 16u);
    EXPECT_EQ(hlb.findLevel("Syllable")->items[0].id, 0);  // Ids start at 0 in the thesis's file.
    EXPECT_EQ(hlb.findLevel("Phrase")->items[3].labels.size(), 0u);  // "19": an item with no label.
    EXPECT_EQ(hlb.findLevel("Phonetic")->items.size(), 47u);
}

TEST(HlbFileTest, MalformedFilesAreRefusedWithTheirLine) {
    EXPECT_EQ(parseFailure("EMU labels\n3\n", true), "b.hlb:1");
    EXPECT_EQ(parseFailure("**EMU hierarchical labels**\n", true), "b.hlb:2");
    EXPECT_EQ(parseFailure("**EMU hierarchical labels**\nmany\n", true), "b.hlb:2");
    EXPECT_EQ(parseFailure("**EMU hierarchical labels**\n3\nA A\n1 x\n1 y\n", true), "b.hlb:5");
    EXPECT_EQ(parseFailure("**EMU hierarchical labels**\n3\nA A\n-1 x\n", true), "b.hlb:4");
    EXPECT_EQ(parseFailure("**EMU hierarchical labels**\n3\nA A\n1 x\n\nA A\n2 y\n", true),
              "b.hlb:6");
    EXPECT_EQ(parseFailure("**EMU hierarchical labels**\n3\nA A\n1 x\n\n1 7\n", true), "b.hlb:6");
    EXPECT_EQ(parseFailure("**EMU hierarchical labels**\n3\nA A\n1 x\n\n1 2x\n", true), "b.hlb:6");
    EXPECT_EQ(parseFailure("**EMU hierarchical labels**\n3\nA A\n1 x\n\n8 1\n", true), "b.hlb:6");
}

TEST(LegacyAnnotationTest, HlbItemsTakeTheirTimesFromTheLabelFileAndKeepTheirIds) {
    const LegacyTemplate tpl = parseLegacyTemplate(kTemplate, "t.tpl", "t");
    const HlbFile hlb = parseHlbFile(kHlb, "b.hlb");
    LegacyAnnotationStats stats;
    const schema::Annotation a =
        legacyAnnotation(tpl, &hlb, "b.hlb", phoneticLab(tpl, kLab), 1000, &stats);
    ASSERT_EQ(a.items.size(), 6u);
    EXPECT_EQ(a.items[0].level, "Word");
    EXPECT_EQ(*a.items[0].label("Text"), "amongst");
    const schema::Item& m = a.items[4];
    EXPECT_EQ(m.localId, 5);
    EXPECT_EQ(m.level, "Phonetic");
    EXPECT_EQ(m.seqIdx, 1);
    EXPECT_EQ(m.sampleStart, 200);
    EXPECT_EQ(m.sampleDur, 99);
    // Word 1 -> Syllables 2, 3 and Syllables -> Phonetic are defined; Word 1 -> 4, 5, 6 are
    // legacy EMU's redundant links; "3 5" repeats a link; "4" and "0" say nothing.
    EXPECT_EQ(stats.keptLinks, 5u);
    EXPECT_EQ(stats.droppedLinks, 3u);
    EXPECT_EQ(a.links.size(), 5u);
}

TEST(LegacyAnnotationTest, LabelFileLevelMissingFromTheHlbGetsIdsAfterTheLargest) {
    const LegacyTemplate tpl = parseLegacyTemplate(kTemplate, "t.tpl", "t");
    const HlbFile hlb = parseHlbFile(kHlb, "b.hlb");
    std::vector<LegacyLabSource> labs = phoneticLab(tpl, kLab);
    labs.push_back(
        {tpl.labFileFor("Tone"), parseLabFile("#\n0.25 1 H*\n0.35 1 L%\n", "b.tone"), "b.tone"});
    const schema::Annotation a = legacyAnnotation(tpl, &hlb, "b.hlb", labs, 1000);
    ASSERT_EQ(a.items.size(), 8u);
    EXPECT_EQ(a.items[6].level, "Tone");
    EXPECT_EQ(a.items[6].localId, 10);  // The hlb's largest id is 9.
    EXPECT_EQ(a.items[7].samplePoint, 350);
}

TEST(LegacyAnnotationTest, WithoutAnHlbOnlyTheLabelFilesGiveItems) {
    const LegacyTemplate tpl = parseLegacyTemplate(kTemplate, "t.tpl", "t");
    const schema::Annotation a = legacyAnnotation(tpl, nullptr, "", phoneticLab(tpl, kLab), 1000);
    ASSERT_EQ(a.items.size(), 3u);
    EXPECT_TRUE(a.links.empty());
}

TEST(LegacyAnnotationTest, CountsThatDifferFromTheLabelFileAreRefusedAtTheBlock) {
    const LegacyTemplate tpl = parseLegacyTemplate(kTemplate, "t.tpl", "t");
    const HlbFile hlb = parseHlbFile(kHlb, "b.hlb");
    try {
        legacyAnnotation(tpl, &hlb, "b.hlb", phoneticLab(tpl, "#\n0.1 1 H#\n0.2 1 V\n"), 1000);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), "b.hlb:10");
    }
}

TEST(LegacyAnnotationTest, LabelsThatDifferFromTheLabelFileAreRefusedAtTheItem) {
    const LegacyTemplate tpl = parseLegacyTemplate(kTemplate, "t.tpl", "t");
    const HlbFile hlb = parseHlbFile(kHlb, "b.hlb");
    try {
        legacyAnnotation(tpl, &hlb, "b.hlb",
                         phoneticLab(tpl, "#\n0.1 1 H#\n0.2 1 V\n0.3 1 n\n0.4 1 V\n"), 1000);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), "b.hlb:12");
    }
}

TEST(LegacyAnnotationTest, TimedLevelWithoutItsLabelFileIsRefused) {
    const LegacyTemplate tpl = parseLegacyTemplate(kTemplate, "t.tpl", "t");
    const HlbFile hlb = parseHlbFile(kHlb, "b.hlb");
    EXPECT_THROW(legacyAnnotation(tpl, &hlb, "b.hlb", {}, 1000), Error);
}

TEST(LegacyAnnotationTest, UnknownLevelsAttributesAndExtraLabelsAreRefused) {
    const LegacyTemplate tpl = parseLegacyTemplate(kTemplate, "t.tpl", "t");
    auto where = [&](const std::string& text) {
        const HlbFile hlb = parseHlbFile(text, "b.hlb");
        try {
            legacyAnnotation(tpl, &hlb, "b.hlb", {}, 1000);
        } catch (const Error& e) {
            return e.where();
        }
        return std::string();
    };
    EXPECT_EQ(where("**EMU hierarchical labels**\n3\nGhost Ghost\n1 x\n"), "b.hlb:3");
    EXPECT_EQ(where("**EMU hierarchical labels**\n3\nWord Word Colour\n1 x\n"), "b.hlb:3");
    EXPECT_EQ(where("**EMU hierarchical labels**\n3\nWord Word Text\n1 x y z\n"), "b.hlb:4");
}

TEST(LegacyDatabaseTest, BundlesAreFoundFromHlbFilesWithMediaInAnotherFolder) {
    testing::TempDir dir;
    fs::create_directories(dir / "db" / "labels");
    fs::create_directories(dir / "audio" / "0000_ses" / "b_bndl");
    testing::writeText(dir / "db" / "t.tpl", kTemplate);
    testing::writeText(dir / "db" / "b.hlb", kHlb);
    testing::writeText(dir / "db" / "labels" / "b.lab", kLab);
    testing::writeText(dir / "db" / "other.lab", kLab);  // No hlb: not a bundle.
    testing::writeAudio(dir / "audio" / "0000_ses" / "b_bndl" / "b.wav",
                        testing::sine(100, 1000, 1000), 1000, 1);
    const LegacyDatabaseLayout layout =
        scanLegacyDatabase(dir / "db" / "t.tpl", {dir / "audio"}, "S1");
    ASSERT_EQ(layout.bundles.size(), 1u);
    const LegacyBundleFiles& b = layout.bundles[0];
    EXPECT_EQ(b.name, "b");
    EXPECT_EQ(b.session, "S1");
    EXPECT_EQ(b.hlb, dir / "db" / "b.hlb");
    ASSERT_EQ(b.labs.size(), 1u);  // The tone file is absent.
    EXPECT_EQ(b.labs[0].second, dir / "db" / "labels" / "b.lab");
    EXPECT_EQ(b.media, dir / "audio" / "0000_ses" / "b_bndl" / "b.wav");
}

TEST(LegacyDatabaseTest, WildcardFoldersNameTheSessions) {
    testing::TempDir dir;
    fs::create_directories(dir / "spk1");
    fs::create_directories(dir / "spk2");
    testing::writeText(
        dir / "t.tpl",
        "level Phonetic\nlabfile Phonetic :type SEGMENT :extension lab\npath lab */\n");
    testing::writeText(dir / "spk1" / "a.lab", kLab);
    testing::writeText(dir / "spk2" / "a.lab", kLab);
    const LegacyDatabaseLayout layout = scanLegacyDatabase(dir / "t.tpl", {}, "0000");
    ASSERT_EQ(layout.bundles.size(), 2u);
    EXPECT_EQ(layout.bundles[0].session, "spk1");
    EXPECT_EQ(layout.bundles[1].session, "spk2");
    EXPECT_EQ(layout.bundles[1].labs.at(0).second, dir / "spk2" / "a.lab");
    EXPECT_TRUE(layout.bundles[0].media.empty());
}

TEST(LegacyDatabaseTest, MissingTemplateOrBundlesAreNotFound) {
    testing::TempDir dir;
    EXPECT_THROW(scanLegacyDatabase(dir / "none.tpl", {}, "0000"), Error);
    testing::writeText(dir / "t.tpl", kTemplate);
    try {
        scanLegacyDatabase(dir / "t.tpl", {}, "0000");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kNotFound);
    }
}

}  // namespace
}  // namespace prosodb::importers
