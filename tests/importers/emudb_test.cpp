// tests/importers/emudb_test.cpp: emuDB config and annotation files of the ae database, round
// trips, errors.
#include "importers/emudb.h"

#include <map>

#include <gtest/gtest.h>

#include "schema/error.h"
#include "tests/support/temp_dir.h"

namespace prosodb::importers {
namespace {

using schema::Error;
using schema::LevelType;

const char* kAe = "emu-ae/ae_emuDB";

// A two-level hierarchy for the error tests: Word (ITEM) over Phone (SEGMENT).
schema::HierarchyDef smallHierarchy() {
    schema::HierarchyDef def;
    def.levels = {{"Word", LevelType::kItem, {{"Word", {}, {}}}},
                  {"Phone", LevelType::kSegment, {{"Phone", {}, {}}}}};
    def.links = {{"Word", "Phone", schema::LinkType::kOneToMany}};
    return def;
}

std::string annotErrorOf(const std::string& text) {
    try {
        parseEmuAnnotation(text, "b_annot.json", smallHierarchy());
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

const std::string kGoodAnnot = R"({"name":"b","annotates":"b.wav","sampleRate":16000,"levels":[
{"name":"Word","type":"ITEM","items":[{"id":1,"labels":[{"name":"Word","value":"hi"}]}]},
{"name":"Phone","type":"SEGMENT","items":[{"id":2,"sampleStart":0,"sampleDur":99,"labels":[{"name":"Phone","value":"h"}]},
 {"id":3,"sampleStart":100,"sampleDur":99,"labels":[{"name":"Phone","value":"aI"}]}]}],
"links":[{"fromID":1,"toID":2},{"fromID":1,"toID":3}]})";

TEST(EmuDbTest, AeConfigHasNineLevelsAndNineLinks) {
    PROSODB_SHARED_FILE(root, kAe);
    const EmuDbConfig config = readEmuDbConfig(scanEmuDb(root).configFile);
    EXPECT_EQ(config.name, "ae");
    EXPECT_EQ(config.uuid, "0fc618dc-8980-414d-8c7a-144a649ce199");
    ASSERT_EQ(config.hierarchy.levels.size(), 9u);
    ASSERT_EQ(config.hierarchy.links.size(), 9u);
    const schema::LevelDef* word = config.hierarchy.findLevel("Word");
    ASSERT_NE(word, nullptr);
    ASSERT_EQ(word->attributes.size(), 3u);
    EXPECT_EQ(word->attributes[2].name, "Text");
    EXPECT_EQ(config.hierarchy.findLevel("Phonetic")->type, LevelType::kSegment);
    EXPECT_EQ(config.hierarchy.findLevel("Tone")->type, LevelType::kEvent);
    EXPECT_EQ(config.hierarchy.links[5].superLevel, "Phoneme");
    EXPECT_EQ(config.hierarchy.links[5].type, schema::LinkType::kManyToMany);
}

// Found by fuzzing (tests/fuzz/regressions/emudb_config): an out-of-range number escaped as an
// nlohmann exception instead of a parse error.
TEST(EmuDbTest, NumberBeyondADoubleIsAParseError) {
    try {
        parseEmuDbConfig("{\"name\": 77e7777}", "big_DBconfig.json");
        FAIL() << "accepted";
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
        EXPECT_NE(std::string(e.what()).find("big_DBconfig.json"), std::string::npos);
    }
}

TEST(EmuDbTest, AeConfigKeepsPhoneticLabelGroupsAndTrackDefinitions) {
    PROSODB_SHARED_FILE(root, kAe);
    const EmuDbConfig config = readEmuDbConfig(scanEmuDb(root).configFile);
    const auto& groups = config.hierarchy.findLevel("Phonetic")->attributes[0].labelGroups;
    std::vector<std::string> names;
    for (const auto& g : groups) names.push_back(g.name);
    EXPECT_EQ(names, (std::vector<std::string>{"vowel", "stop", "nasal", "fricative", "approximant",
                                               "other"}));
    ASSERT_EQ(config.ssffTracks.size(), 2u);
    EXPECT_EQ(config.ssffTracks[1].name, "fm");
    EXPECT_EQ(config.ssffTracks[1].fileExtension, "fms");
    EXPECT_FALSE(config.webAppConfig.empty());
}

TEST(EmuDbTest, AeLayoutHasOneSessionOfSevenBundles) {
    PROSODB_SHARED_FILE(root, kAe);
    const EmuDbLayout layout = scanEmuDb(root);
    ASSERT_EQ(layout.bundles.size(), 7u);
    EXPECT_EQ(layout.bundles.front().session, "0000");
    EXPECT_EQ(layout.bundles.front().name, "msajc003");
    EXPECT_EQ(layout.bundles.back().name, "msajc057");
}

TEST(EmuDbTest, Msajc003HasItsKnownItemsAndLinks) {
    PROSODB_SHARED_FILE(root, kAe);
    const EmuDbLayout layout = scanEmuDb(root);
    const EmuDbConfig config = readEmuDbConfig(layout.configFile);
    const EmuBundleAnnotation b =
        readEmuAnnotation(layout.annotFile(layout.bundles[0]), config.hierarchy);
    EXPECT_EQ(b.name, "msajc003");
    EXPECT_EQ(b.annotates, "msajc003.wav");
    EXPECT_EQ(b.sampleRate, 20000.0);
    std::map<std::int64_t, const schema::Item*> byId;
    for (const auto& item : b.annotation.items) byId[item.localId] = &item;
    const schema::Item* v = byId.at(147);
    EXPECT_EQ(v->level, "Phonetic");
    EXPECT_EQ(v->sampleStart, 3749);
    EXPECT_EQ(v->sampleDur, 1389);
    EXPECT_EQ(*v->label("Phonetic"), "V");
    EXPECT_EQ(v->seqIdx, 0);
    EXPECT_EQ(*byId.at(2)->label("Text"), "amongst");
    EXPECT_EQ(*byId.at(2)->label("Accent"), "S");
    EXPECT_EQ(byId.at(181)->samplePoint, 8382);
    bool found = false;
    for (const auto& l : b.annotation.links) found |= (l.fromId == 119 && l.toId == 153);
    EXPECT_TRUE(found);
}

TEST(EmuDbTest, AllAeBundlesHoldTheIssuesCountsPerLevelAnd785Links) {
    PROSODB_SHARED_FILE(root, kAe);
    const EmuDbLayout layout = scanEmuDb(root);
    const EmuDbConfig config = readEmuDbConfig(layout.configFile);
    std::map<std::string, int> counts;
    std::size_t links = 0;
    for (const auto& dir : layout.bundles) {
        const EmuBundleAnnotation b = readEmuAnnotation(layout.annotFile(dir), config.hierarchy);
        for (const auto& item : b.annotation.items) ++counts[item.level];
        links += b.annotation.links.size();
    }
    const std::map<std::string, int> expected{
        {"Utterance", 7}, {"Intonational", 7}, {"Intermediate", 18}, {"Word", 54}, {"Syllable", 83},
        {"Phoneme", 223}, {"Phonetic", 253},   {"Tone", 54},         {"Foot", 37}};
    EXPECT_EQ(counts, expected);
    EXPECT_EQ(links, 785u);
}

TEST(EmuDbTest, AnnotationJsonRoundTripsItemForItem) {
    PROSODB_SHARED_FILE(root, kAe);
    const EmuDbLayout layout = scanEmuDb(root);
    const EmuDbConfig config = readEmuDbConfig(layout.configFile);
    const EmuBundleAnnotation a =
        readEmuAnnotation(layout.annotFile(layout.bundles[3]), config.hierarchy);
    const EmuBundleAnnotation b =
        parseEmuAnnotation(emuAnnotationJson(a, config.hierarchy), "mem", config.hierarchy);
    ASSERT_EQ(a.annotation.items.size(), b.annotation.items.size());
    std::map<std::int64_t, const schema::Item*> byId;
    for (const auto& item : b.annotation.items) byId[item.localId] = &item;
    for (const auto& x : a.annotation.items) {
        const schema::Item* y = byId.at(x.localId);
        EXPECT_EQ(x.level, y->level);
        EXPECT_EQ(x.seqIdx, y->seqIdx);
        EXPECT_EQ(x.sampleStart, y->sampleStart);
        EXPECT_EQ(x.sampleDur, y->sampleDur);
        EXPECT_EQ(x.samplePoint, y->samplePoint);
        ASSERT_EQ(x.labels.size(), y->labels.size());
        for (std::size_t i = 0; i < x.labels.size(); ++i)
            EXPECT_EQ(x.labels[i].value, y->labels[i].value);
    }
    ASSERT_EQ(a.annotation.links.size(), b.annotation.links.size());
    for (std::size_t i = 0; i < a.annotation.links.size(); ++i) {
        EXPECT_EQ(a.annotation.links[i].fromId, b.annotation.links[i].fromId);
        EXPECT_EQ(a.annotation.links[i].toId, b.annotation.links[i].toId);
    }
    EXPECT_EQ(b.sampleRate, 20000.0);
}

TEST(EmuDbTest, ConfigJsonRoundTripsTheHierarchy) {
    PROSODB_SHARED_FILE(root, kAe);
    const EmuDbConfig a = readEmuDbConfig(scanEmuDb(root).configFile);
    const EmuDbConfig b = parseEmuDbConfig(emuDbConfigJson(a), "mem");
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.uuid, b.uuid);
    ASSERT_EQ(a.hierarchy.levels.size(), b.hierarchy.levels.size());
    for (std::size_t i = 0; i < a.hierarchy.levels.size(); ++i) {
        EXPECT_EQ(a.hierarchy.levels[i].name, b.hierarchy.levels[i].name);
        EXPECT_EQ(a.hierarchy.levels[i].type, b.hierarchy.levels[i].type);
        EXPECT_EQ(a.hierarchy.levels[i].attributes.size(), b.hierarchy.levels[i].attributes.size());
        for (std::size_t k = 0; k < a.hierarchy.levels[i].attributes.size(); ++k) {
            EXPECT_EQ(a.hierarchy.levels[i].attributes[k].labelGroups.size(),
                      b.hierarchy.levels[i].attributes[k].labelGroups.size());
        }
    }
    EXPECT_EQ(a.hierarchy.links.size(), b.hierarchy.links.size());
    EXPECT_EQ(a.webAppConfig, b.webAppConfig);
}

TEST(EmuDbTest, DefaultWebAppConfigShowsTimedLevels) {
    EmuDbConfig config;
    config.name = "x";
    config.hierarchy = smallHierarchy();
    const std::string text = emuDbConfigJson(config);
    EXPECT_NE(text.find("\"levelCanvases\": {\n          \"order\": [\n            \"Phone\"\n"),
              std::string::npos)
        << text;
}

TEST(EmuDbTest, WellFormedSmallAnnotationParses) {
    const EmuBundleAnnotation b = parseEmuAnnotation(kGoodAnnot, "b_annot.json", smallHierarchy());
    EXPECT_EQ(b.annotation.items.size(), 3u);
    EXPECT_EQ(b.annotation.items[2].seqIdx, 1);
}

TEST(EmuDbTest, LinkToMissingIdIsRefusedNamingTheLink) {
    std::string text = kGoodAnnot;
    text.replace(text.find("\"toID\":3"), 8, "\"toID\":9");
    EXPECT_NE(annotErrorOf(text).find("b_annot.json: links[1]: links to id 9, which no item has"),
              std::string::npos);
}

TEST(EmuDbTest, JsonSyntaxErrorIsRefusedWithItsLine) {
    std::string text = kGoodAnnot;
    text.replace(text.find("\"id\":2,"), 7, "\"id\":2");
    const std::string e = annotErrorOf(text);
    EXPECT_NE(e.find("b_annot.json:3: invalid JSON"), std::string::npos) << e;
}

TEST(EmuDbTest, TruncatedFileIsRefused) {
    const std::string e = annotErrorOf(kGoodAnnot.substr(0, kGoodAnnot.size() / 2));
    EXPECT_NE(e.find("invalid JSON"), std::string::npos) << e;
}

TEST(EmuDbTest, SegmentWithoutDurationIsRefusedNamingTheItem) {
    std::string text = kGoodAnnot;
    text.replace(text.find("\"sampleDur\":99,"), 15, "");
    EXPECT_NE(annotErrorOf(text).find("levels[1].items[0] (id 2): has no \"sampleDur\""),
              std::string::npos);
}

TEST(EmuDbTest, LevelTypeDifferentFromConfigIsRefused) {
    std::string text = kGoodAnnot;
    text.replace(text.find("\"SEGMENT\""), 9, "\"EVENT\"");
    EXPECT_NE(annotErrorOf(text).find("level Phone has type EVENT, but the DBconfig says SEGMENT"),
              std::string::npos);
}

TEST(EmuDbTest, RepeatedIdIsRefused) {
    std::string text = kGoodAnnot;
    text.replace(text.find("\"id\":3"), 6, "\"id\":2");
    EXPECT_NE(annotErrorOf(text).find("(id 2): item id repeats"), std::string::npos);
}

TEST(EmuDbTest, UndefinedAttributeIsRefused) {
    std::string text = kGoodAnnot;
    text.replace(text.find("{\"name\":\"Word\",\"value\""), 15, "{\"name\":\"Gloss\",");
    EXPECT_NE(annotErrorOf(text).find("attribute Gloss is not defined for level Word"),
              std::string::npos)
        << annotErrorOf(text);
}

TEST(EmuDbTest, FolderWithoutConfigIsNotAnEmuDb) {
    testing::TempDir dir;
    EXPECT_THROW(scanEmuDb(dir.path()), Error);
}

}  // namespace
}  // namespace prosodb::importers
