// tests/db/hierarchy_store_test.cpp: definitions, items, links, dominance and derived times.
#include "db/hierarchy_store.h"

#include <gtest/gtest.h>

#include "db/transaction.h"
#include "tests/db/corpus_fixture.h"
#include "tests/support/annotation_generator.h"

namespace prosodb::db {
namespace {

using schema::Annotation;
using schema::ErrorKind;
using schema::Item;
using schema::LevelType;

Item item(std::int64_t id, const std::string& level, const std::string& label) {
    Item i;
    i.localId = id;
    i.level = level;
    i.labels = {{level, label}};
    return i;
}

Item segment(std::int64_t id, const std::string& label, std::int64_t start, std::int64_t dur) {
    Item i = item(id, "Phonetic", label);
    i.sampleStart = start;
    i.sampleDur = dur;
    return i;
}

// "amongst her": one utterance, phrase, two words, three syllables, phonemes and phones.
Annotation amongstHer() {
    Annotation a;
    a.items = {
        item(1, "Utterance", ""),     item(2, "Phrase", "L%"),      item(3, "Word", "C"),
        item(4, "Word", "F"),         item(5, "Syllable", "W"),     item(6, "Syllable", "S"),
        item(7, "Syllable", "W"),     item(10, "Phoneme", "V"),     item(11, "Phoneme", "m"),
        item(12, "Phoneme", "H"),     item(13, "Phoneme", "@:"),    segment(20, "V", 3749, 1389),
        segment(21, "m", 5139, 1664), segment(22, "H", 6804, 1200), segment(23, "@:", 8005, 900)};
    a.items[2].labels.push_back({"Text", "amongst"});
    a.items[3].labels.push_back({"Text", "her"});
    a.links = {{1, 2, ""},   {2, 3, ""},   {2, 4, ""},   {3, 5, ""},  {3, 6, ""},
               {4, 7, ""},   {5, 10, ""},  {6, 11, ""},  {7, 12, ""}, {7, 13, ""},
               {10, 20, ""}, {11, 21, ""}, {12, 22, ""}, {13, 23, ""}};
    return a;
}

class HierarchyStoreTest : public CorpusFixture {
protected:
    HierarchyStore& store() { return corpus->hierarchy(); }
    ErrorKind refusal(const Annotation& a) {
        return errorKindOf([&] { store().writeAnnotation(bundleId, a); }).value_or(ErrorKind::kIo);
    }
};

TEST_F(HierarchyStoreTest, AnnotationReadsBackItemForItem) {
    store().writeAnnotation(bundleId, amongstHer());
    const Annotation back = store().readAnnotation(bundleId);
    ASSERT_EQ(back.items.size(), 15u);
    EXPECT_EQ(back.links.size(), 14u);
    const auto words = store().items(bundleId, "Word");
    ASSERT_EQ(words.size(), 2u);
    EXPECT_EQ(words[0].localId, 3);
    EXPECT_EQ(words[1].seqIdx, 1);
    ASSERT_NE(words[0].label("Text"), nullptr);
    EXPECT_EQ(*words[0].label("Text"), "amongst");
    const auto phones = store().items(bundleId, "Phonetic");
    EXPECT_EQ(phones[1].sampleStart, 5139);
    EXPECT_EQ(phones[1].sampleDur, 1664);
}

TEST_F(HierarchyStoreTest, DominanceReachesAcrossEveryLevelInBothDirections) {
    store().writeAnnotation(bundleId, amongstHer());
    EXPECT_EQ(store().descendants(bundleId, 1, "Phonetic"),
              (std::vector<std::int64_t>{20, 21, 22, 23}));
    EXPECT_EQ(store().descendants(bundleId, 4, "Phoneme"), (std::vector<std::int64_t>{12, 13}));
    EXPECT_EQ(store().ancestors(bundleId, 22, "Word"), (std::vector<std::int64_t>{4}));
    EXPECT_EQ(store().ancestors(bundleId, 21, "Utterance"), (std::vector<std::int64_t>{1}));
    EXPECT_TRUE(store().descendants(bundleId, 20, "Word").empty());
}

TEST_F(HierarchyStoreTest, ItemLevelTimesDeriveFromTheirSegments) {
    store().writeAnnotation(bundleId, amongstHer());
    const auto words = store().items(bundleId, "Word");
    EXPECT_EQ(words[0].derivedStart, 3749);
    EXPECT_EQ(words[0].derivedEnd, 5139 + 1664);
    EXPECT_EQ(words[1].derivedStart, 6804);
    EXPECT_EQ(words[1].derivedEnd, 8005 + 900);
    const auto utterance = store().items(bundleId, "Utterance");
    EXPECT_EQ(utterance[0].derivedStart, 3749);
    EXPECT_EQ(utterance[0].derivedEnd, 8905);
}

TEST_F(HierarchyStoreTest, ItemWithoutTimedDescendantsHasNoTimes) {
    Annotation a;
    a.items = {item(1, "Word", "x")};
    store().writeAnnotation(bundleId, a);
    const auto words = store().items(bundleId, "Word");
    EXPECT_FALSE(words[0].derivedStart.has_value());
}

TEST_F(HierarchyStoreTest, RewritingReplacesTheWholeAnnotation) {
    store().writeAnnotation(bundleId, amongstHer());
    Annotation small;
    small.items = {item(1, "Word", "x")};
    store().writeAnnotation(bundleId, small);
    EXPECT_EQ(store().readAnnotation(bundleId).items.size(), 1u);
    EXPECT_TRUE(store().descendants(bundleId, 1, "Phonetic").empty());
}

TEST_F(HierarchyStoreTest, ItemCountsPerLevel) {
    store().writeAnnotation(bundleId, amongstHer());
    const auto counts = store().itemCounts();
    ASSERT_EQ(counts.size(), 6u);
    EXPECT_EQ(counts[2].level, "Word");
    EXPECT_EQ(counts[2].items, 2);
    EXPECT_EQ(counts[5].type, LevelType::kSegment);
    EXPECT_EQ(counts[5].items, 4);
    EXPECT_EQ(store().itemCounts(bundleId)[4].items, 4);
}

TEST_F(HierarchyStoreTest, TwoParentsOnAOneToManyLinkAreRefused) {
    Annotation a = amongstHer();
    a.links.push_back({4, 6, ""});
    EXPECT_EQ(refusal(a), ErrorKind::kInvalidArgument);
    EXPECT_TRUE(store().readAnnotation(bundleId).items.empty());
}

TEST_F(HierarchyStoreTest, ManyToManyLinksMayShareChildren) {
    Annotation a = amongstHer();
    a.links.push_back({11, 20, ""});
    EXPECT_NO_THROW(store().writeAnnotation(bundleId, a));
    EXPECT_EQ(store().ancestors(bundleId, 20, "Phoneme"), (std::vector<std::int64_t>{10, 11}));
}

TEST_F(HierarchyStoreTest, LinkWithoutALinkDefinitionIsRefused) {
    Annotation a = amongstHer();
    a.links.push_back({1, 20, ""});
    EXPECT_EQ(refusal(a), ErrorKind::kInvalidArgument);
}

TEST_F(HierarchyStoreTest, LinkToAMissingItemIsRefused) {
    Annotation a = amongstHer();
    a.links.push_back({3, 99, ""});
    EXPECT_EQ(refusal(a), ErrorKind::kInvalidArgument);
}

TEST_F(HierarchyStoreTest, OverlappingSegmentsAreRefused) {
    Annotation a = amongstHer();
    a.items[12].sampleStart = 5000;  // Inside the previous phone.
    EXPECT_EQ(refusal(a), ErrorKind::kInvalidArgument);
}

TEST_F(HierarchyStoreTest, SegmentPastTheEndOfTheAudioIsRefused) {
    Annotation a = amongstHer();
    a.items.back().sampleDur = 60000;
    EXPECT_EQ(refusal(a), ErrorKind::kInvalidArgument);
}

TEST_F(HierarchyStoreTest, SegmentWithoutADurationIsRefused) {
    Annotation a = amongstHer();
    a.items.back().sampleDur.reset();
    EXPECT_EQ(refusal(a), ErrorKind::kInvalidArgument);
}

TEST_F(HierarchyStoreTest, UnknownLevelOrAttributeOrRepeatedIdIsRefused) {
    Annotation a = amongstHer();
    a.items.push_back(item(50, "Tone", "H*"));
    EXPECT_EQ(refusal(a), ErrorKind::kInvalidArgument);
    a = amongstHer();
    a.items[2].labels.push_back({"Colour", "red"});
    EXPECT_EQ(refusal(a), ErrorKind::kInvalidArgument);
    a = amongstHer();
    a.items.push_back(item(3, "Word", "again"));
    EXPECT_EQ(refusal(a), ErrorKind::kInvalidArgument);
}

TEST_F(HierarchyStoreTest, LabelOutsideTheLegalLabelsIsRefused) {
    corpus.reset();
    CreateOptions options;
    options.hierarchy = {};
    options.hierarchy.levels = {{"Word", LevelType::kItem, {{"Word", {"C", "F"}, {}}}}};
    Corpus c = Corpus::create(dir / "legal.prosodb", options);
    const auto session = c.sessions().addSession({0, "s", {}, "", "normal", 1, "{}"});
    schema::Bundle b;
    b.sessionId = session;
    b.name = "b";
    b.sampleRate = 16000;
    b.samples = 100;
    b.media.path = "b.wav";
    b.media.sha256 = std::string(64, 'a');
    const auto bundle = c.sessions().addBundle(b);
    Annotation a;
    a.items = {item(1, "Word", "C"), item(2, "Word", "X")};
    EXPECT_EQ(errorKindOf([&] { c.hierarchy().writeAnnotation(bundle, a); }),
              ErrorKind::kInvalidArgument);
    a.items.pop_back();
    EXPECT_NO_THROW(c.hierarchy().writeAnnotation(bundle, a));
}

TEST_F(HierarchyStoreTest, DefinitionsCannotBeReplacedOnceItemsExist) {
    store().writeAnnotation(bundleId, amongstHer());
    EXPECT_EQ(errorKindOf([&] { store().setDefinitions(schema::thesisHierarchy()); }),
              ErrorKind::kConflict);
}

TEST_F(HierarchyStoreTest, DefinitionsWithLabelGroupsAndEventsRoundTrip) {
    schema::HierarchyDef def;
    def.levels = {{"Syllable", LevelType::kItem, {{"Syllable", {}, {}}}},
                  {"Phonetic", LevelType::kSegment, {{"Phonetic", {}, {{"nasal", {"m", "n"}}}}}},
                  {"Tone", LevelType::kEvent, {{"Tone", {"H*", "L*"}, {}}}}};
    def.links = {{"Syllable", "Phonetic", schema::LinkType::kOneToMany},
                 {"Syllable", "Tone", schema::LinkType::kOneToOne}};
    def.labelGroups = {{"vowel", {"a", "e"}}};
    store().setDefinitions(def);
    const schema::HierarchyDef back = store().definitions();
    ASSERT_EQ(back.levels.size(), 3u);
    EXPECT_EQ(back.levels[2].type, LevelType::kEvent);
    EXPECT_EQ(back.levels[1].attributes[0].labelGroups[0].values,
              (std::vector<std::string>{"m", "n"}));
    EXPECT_EQ(back.levels[2].attributes[0].legalLabels, (std::vector<std::string>{"H*", "L*"}));
    EXPECT_EQ(back.links[1].type, schema::LinkType::kOneToOne);
    EXPECT_EQ(back.labelGroups[0].name, "vowel");
}

TEST_F(HierarchyStoreTest, CyclicLinkDefinitionsAreRefused) {
    schema::HierarchyDef def = schema::thesisHierarchy();
    def.links.push_back({"Phonetic", "Word", schema::LinkType::kOneToMany});
    EXPECT_EQ(errorKindOf([&] { store().setDefinitions(def); }), ErrorKind::kInvalidArgument);
}

TEST_F(HierarchyStoreTest, AddedLevelAndLinkJoinTheDefinitions) {
    store().addLevel({"Tone", LevelType::kEvent, {{"Tone", {}, {}}}});
    store().addLinkDef({"Syllable", "Tone", schema::LinkType::kOneToMany});
    const schema::HierarchyDef def = store().definitions();
    EXPECT_EQ(def.levels.back().name, "Tone");
    EXPECT_EQ(def.links.back().subLevel, "Tone");
    Annotation a = amongstHer();
    Item tone = item(30, "Tone", "H*");
    tone.samplePoint = 5200;
    a.items.push_back(tone);
    a.links.push_back({6, 30, ""});
    store().writeAnnotation(bundleId, a);
    EXPECT_EQ(store().ancestors(bundleId, 30, "Word"), (std::vector<std::int64_t>{3}));
    EXPECT_EQ(errorKindOf([&] {
                  store().addLevel({"Tone", LevelType::kEvent, {{"Tone", {}, {}}}});
              }),
              ErrorKind::kInvalidArgument);
}

TEST_F(HierarchyStoreTest, TheLeastConfidentBoundariesComeFirstAndOnlyThoseWithAConfidence) {
    schema::Annotation a = testing::thesisAnnotation(100);
    int k = 0;
    for (schema::Item& i : a.items) {
        if (i.level != "Phonetic") continue;
        // Phones 0..41: every third has no confidence; the others 0.9, 0.8, ... cycling.
        if (k % 3 != 0) i.confidence = 0.1 * (1 + k % 9);
        ++k;
    }
    corpus->hierarchy().writeAnnotation(bundleId, a);
    const auto all = corpus->hierarchy().leastConfident(std::nullopt, 0);
    EXPECT_EQ(all.size(), 28u);
    for (std::size_t i = 1; i < all.size(); ++i)
        EXPECT_LE(all[i - 1].confidence, all[i].confidence);
    const auto three = corpus->hierarchy().leastConfident(bundleId, 3);
    ASSERT_EQ(three.size(), 3u);
    EXPECT_NEAR(three[0].confidence, 0.2, 1e-12);
    EXPECT_EQ(three[0].level, "Phonetic");
    EXPECT_EQ(three[0].bundle, "msajc003");
    EXPECT_EQ(three[0].session, "0000");
    EXPECT_EQ(three[0].sampleRate, 20000);
    // Phone k = 1 is the first with 0.2: it starts at (1) * 101 samples.
    EXPECT_EQ(three[0].sample, 101);
    EXPECT_TRUE(corpus->hierarchy().leastConfident(bundleId + 7, 0).empty());
}

}  // namespace
}  // namespace prosodb::db
