// tests/db/schema_editor_test.cpp: schema commands, their refusals (each leaving the corpus as it
// was), and their undo and redo through the annotation editor.
#include "db/schema_editor.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "db/annotation_editor.h"
#include "db/edit_log.h"
#include "db/eql/query_engine.h"
#include "db/hierarchy_store.h"
#include "tests/db/corpus_fixture.h"
#include "tests/support/annotation_generator.h"

namespace prosodb::db {
namespace {

using schema::ErrorKind;

// thesisAnnotation(100): 42 Phonetic segments (59..100, 100 samples long, from sample 0, one
// apart), 42 Phonemes above them, 10 Syllables, 4 Words, 1 Phrase, 1 Utterance.
class SchemaEditorTest : public CorpusFixture {
protected:
    void SetUp() override {
        CorpusFixture::SetUp();
        corpus->hierarchy().writeAnnotation(bundleId, testing::thesisAnnotation(100));
        original = corpus->hierarchy().readAnnotation(bundleId);
        originalDef = corpus->hierarchy().definitions();
    }

    SchemaEditor schemaEditor() { return SchemaEditor(*corpus, "tester"); }
    AnnotationEditor editor() { return AnnotationEditor(*corpus, "tester"); }

    // The corpus holds what it held after SetUp, and its log no edit.
    void expectUnchanged() {
        EXPECT_EQ(corpus->hierarchy().definitions().levels.size(), originalDef.levels.size());
        EXPECT_TRUE(sameDefinitions(corpus->hierarchy().definitions(), originalDef));
        expectOriginalAnnotation();
        EXPECT_TRUE(corpus->editLog().entries().empty());
    }

    void expectOriginalAnnotation() {
        const schema::Annotation now = corpus->hierarchy().readAnnotation(bundleId);
        ASSERT_EQ(now.items.size(), original.items.size());
        for (std::size_t i = 0; i < now.items.size(); ++i) {
            const auto& a = now.items[i];
            const auto& b = original.items[i];
            EXPECT_EQ(a.level, b.level);
            EXPECT_EQ(a.localId, b.localId);
            EXPECT_EQ(a.seqIdx, b.seqIdx);
            EXPECT_EQ(a.sampleStart, b.sampleStart);
            EXPECT_EQ(a.sampleDur, b.sampleDur);
            EXPECT_EQ(a.derivedStart, b.derivedStart) << a.level << " " << a.localId;
            EXPECT_EQ(a.derivedEnd, b.derivedEnd);
            ASSERT_EQ(a.labels.size(), b.labels.size()) << a.level << " " << a.localId;
            for (std::size_t k = 0; k < a.labels.size(); ++k) {
                EXPECT_EQ(a.labels[k].attribute, b.labels[k].attribute);
                EXPECT_EQ(a.labels[k].value, b.labels[k].value);
            }
        }
        ASSERT_EQ(now.links.size(), original.links.size());
        for (std::size_t i = 0; i < now.links.size(); ++i) {
            EXPECT_EQ(now.links[i].fromId, original.links[i].fromId);
            EXPECT_EQ(now.links[i].toId, original.links[i].toId);
        }
    }

    static bool sameDefinitions(const schema::HierarchyDef& a, const schema::HierarchyDef& b) {
        if (a.levels.size() != b.levels.size() || a.links.size() != b.links.size()) return false;
        for (std::size_t i = 0; i < a.levels.size(); ++i) {
            if (a.levels[i].name != b.levels[i].name || a.levels[i].type != b.levels[i].type ||
                a.levels[i].attributes.size() != b.levels[i].attributes.size())
                return false;
            for (std::size_t k = 0; k < a.levels[i].attributes.size(); ++k) {
                const auto& x = a.levels[i].attributes[k];
                const auto& y = b.levels[i].attributes[k];
                if (x.name != y.name || x.legalLabels != y.legalLabels ||
                    x.labelGroups.size() != y.labelGroups.size())
                    return false;
            }
        }
        for (std::size_t i = 0; i < a.links.size(); ++i) {
            if (a.links[i].superLevel != b.links[i].superLevel ||
                a.links[i].subLevel != b.links[i].subLevel || a.links[i].type != b.links[i].type)
                return false;
        }
        return a.labelGroups.size() == b.labelGroups.size();
    }

    // The message of the schema::Error `f` throws, checking its kind.
    template <typename F>
    std::string refusal(ErrorKind kind, F&& f) {
        try {
            f();
        } catch (const schema::Error& e) {
            EXPECT_EQ(e.kind(), kind) << e.what();
            return e.what();
        }
        ADD_FAILURE() << "expected a refusal";
        return {};
    }

    schema::Annotation original;
    schema::HierarchyDef originalDef;
};

TEST_F(SchemaEditorTest, AnAddedLevelIsLoggedUndoneAndRedone) {
    const SchemaChange c = schemaEditor().addLevel("Break", schema::LevelType::kEvent);
    EXPECT_EQ(c.summary, "added EVENT level Break");
    const schema::HierarchyDef def = corpus->hierarchy().definitions();
    const schema::LevelDef* level = def.findLevel("Break");
    ASSERT_TRUE(level);
    EXPECT_EQ(level->type, schema::LevelType::kEvent);
    EXPECT_EQ(corpus->hierarchy().definitions().levels.back().name, "Break");
    const auto log = corpus->editLog().entries();
    ASSERT_EQ(log.size(), 1u);
    EXPECT_EQ(log[0].operation, "add-level");
    EXPECT_FALSE(log[0].bundleId);
    EXPECT_EQ(describeEdit(log[0]), "added EVENT level Break");

    ASSERT_TRUE(editor().undo());
    EXPECT_FALSE(corpus->hierarchy().definitions().findLevel("Break"));
    ASSERT_TRUE(editor().redo());
    EXPECT_TRUE(corpus->hierarchy().definitions().findLevel("Break"));
}

TEST_F(SchemaEditorTest, ANameTakenByALevelOrAnAttributeIsRefused) {
    EXPECT_NE(refusal(ErrorKind::kConflict,
                      [&] { schemaEditor().addLevel("Word", schema::LevelType::kItem); })
                  .find("a level Word exists already"),
              std::string::npos);
    EXPECT_NE(
        refusal(ErrorKind::kConflict, [&] { schemaEditor().addAttribute("Syllable", "Accent"); })
            .find("Accent is an attribute of level Word already"),
        std::string::npos);
    refusal(ErrorKind::kInvalidArgument,
            [&] { schemaEditor().addLevel("", schema::LevelType::kItem); });
    refusal(ErrorKind::kInvalidArgument,
            [&] { schemaEditor().addLevel("Two words", schema::LevelType::kItem); });
    refusal(ErrorKind::kNotFound, [&] { schemaEditor().addAttribute("Nope", "Gloss"); });
    expectUnchanged();
}

TEST_F(SchemaEditorTest, RemovingALevelThatHoldsItemsIsRefusedWithoutForceSayingHowMany) {
    const std::string message =
        refusal(ErrorKind::kConflict, [&] { schemaEditor().removeLevel("Phonetic", false); });
    EXPECT_NE(message.find("level Phonetic holds 42 items and 42 links in 1 bundle"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("--force"), std::string::npos);
    refusal(ErrorKind::kNotFound, [&] { schemaEditor().removeLevel("Nope", true); });
    expectUnchanged();
}

TEST_F(SchemaEditorTest, ForcedRemovalOfALevelIsUndoneWithItsItemsLinksAndDerivedTimes) {
    const SchemaChange c = schemaEditor().removeLevel("Phonetic", true);
    EXPECT_EQ(c.summary, "removed level Phonetic with 42 items, 42 links and 1 link definition");
    EXPECT_FALSE(corpus->hierarchy().definitions().findLevel("Phonetic"));
    ASSERT_TRUE(original.items[0].derivedStart);
    // The Phonemes lost the segments their times came from.
    EXPECT_FALSE(corpus->hierarchy().items(bundleId, "Phoneme").front().derivedStart);
    ASSERT_TRUE(editor().undo());
    EXPECT_TRUE(sameDefinitions(corpus->hierarchy().definitions(), originalDef));
    expectOriginalAnnotation();
    ASSERT_TRUE(editor().redo());
    EXPECT_FALSE(corpus->hierarchy().definitions().findLevel("Phonetic"));
    EXPECT_EQ(corpus->hierarchy().readAnnotation(bundleId).items.size(),
              original.items.size() - 42);
}

TEST_F(SchemaEditorTest, ARenamedLevelKeepsItsItemsAndUndoGivesTheOldNameBack) {
    schemaEditor().renameLevel("Phonetic", "Phone");
    const schema::HierarchyDef def = corpus->hierarchy().definitions();
    ASSERT_TRUE(def.findLevel("Phone"));
    EXPECT_EQ(def.findLevel("Phone")->attributes[0].name, "Phone");
    EXPECT_EQ(def.links.back().subLevel, "Phone");
    EXPECT_EQ(corpus->hierarchy().items(bundleId, "Phone").size(), 42u);
    refusal(ErrorKind::kConflict, [&] { schemaEditor().renameLevel("Phone", "Word"); });
    ASSERT_TRUE(editor().undo());
    EXPECT_TRUE(sameDefinitions(corpus->hierarchy().definitions(), originalDef));
    expectOriginalAnnotation();
}

TEST_F(SchemaEditorTest, AttributesAreAddedRenamedAndRemovedWithTheirLabelsOnlyWhenForced) {
    schemaEditor().addAttribute("Word", "Gloss");
    editor().setLabel(bundleId, "Word", 5, "Gloss", "house");
    schemaEditor().renameAttribute("Word", "Gloss", "Meaning");
    auto words = corpus->hierarchy().items(bundleId, "Word");
    const auto word =
        std::find_if(words.begin(), words.end(), [](auto& w) { return w.localId == 5; });
    ASSERT_NE(word, words.end());
    ASSERT_TRUE(word->label("Meaning"));
    EXPECT_EQ(*word->label("Meaning"), "house");
    EXPECT_NE(refusal(ErrorKind::kConflict,
                      [&] { schemaEditor().removeAttribute("Word", "Meaning", false); })
                  .find("attribute Meaning holds 1 label in 1 bundle"),
              std::string::npos);
    refusal(ErrorKind::kInvalidArgument,
            [&] { schemaEditor().renameAttribute("Word", "Word", "Lemma"); });
    refusal(ErrorKind::kInvalidArgument,
            [&] { schemaEditor().removeAttribute("Word", "Word", true); });
    refusal(ErrorKind::kNotFound, [&] { schemaEditor().removeAttribute("Word", "Nope", true); });
    schemaEditor().removeAttribute("Word", "Meaning", true);
    words = corpus->hierarchy().items(bundleId, "Word");
    EXPECT_FALSE(words[0].label("Meaning"));
    // Undo: the removal (the label comes back), the rename, the label, the addition.
    ASSERT_TRUE(editor().undo());
    words = corpus->hierarchy().items(bundleId, "Word");
    bool found = false;
    for (const auto& w : words) found |= w.label("Meaning") && *w.label("Meaning") == "house";
    EXPECT_TRUE(found);
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(editor().undo());
    EXPECT_TRUE(sameDefinitions(corpus->hierarchy().definitions(), originalDef));
    expectOriginalAnnotation();
}

TEST_F(SchemaEditorTest, ALinkThatWouldBreakTheDefinitionsIsRefused) {
    EXPECT_NE(
        refusal(ErrorKind::kInvalidArgument,
                [&] { schemaEditor().addLink("Phonetic", "Word", schema::LinkType::kOneToMany); })
            .find("cycle"),
        std::string::npos);
    refusal(ErrorKind::kInvalidArgument,
            [&] { schemaEditor().addLink("Word", "Syllable", schema::LinkType::kOneToMany); });
    refusal(ErrorKind::kInvalidArgument,
            [&] { schemaEditor().addLink("Word", "Word", schema::LinkType::kOneToMany); });
    refusal(ErrorKind::kNotFound,
            [&] { schemaEditor().addLink("Word", "Nope", schema::LinkType::kOneToMany); });
    refusal(ErrorKind::kNotFound, [&] { schemaEditor().removeLink("Word", "Phonetic", true); });
    expectUnchanged();
}

TEST_F(SchemaEditorTest, ALinkDefinitionWithLinksIsRemovedOnlyWhenForcedAndComesBackOnUndo) {
    EXPECT_NE(refusal(ErrorKind::kConflict,
                      [&] { schemaEditor().removeLink("Syllable", "Phoneme", false); })
                  .find("Syllable -> Phoneme holds 42 links in 1 bundle"),
              std::string::npos);
    const std::int64_t syllable = corpus->hierarchy().items(bundleId, "Syllable").front().localId;
    ASSERT_FALSE(corpus->hierarchy().descendants(bundleId, syllable, "Phonetic").empty());
    schemaEditor().removeLink("Syllable", "Phoneme", true);
    EXPECT_TRUE(corpus->hierarchy().descendants(bundleId, syllable, "Phonetic").empty());
    ASSERT_TRUE(editor().undo());
    EXPECT_TRUE(sameDefinitions(corpus->hierarchy().definitions(), originalDef));
    expectOriginalAnnotation();
}

TEST_F(SchemaEditorTest, LegalLabelsAreRefusedWhileLabelsViolateThemAndThenEnforcedOnEdits) {
    const auto phones = corpus->hierarchy().items(bundleId, "Phonetic");
    const std::string message = refusal(ErrorKind::kInvalidArgument, [&] {
        schemaEditor().setLegalLabels("Phonetic", "", {"a", "b"});
    });
    EXPECT_NE(message.find("42 labels of Phonetic would not be legal"), std::string::npos)
        << message;
    expectUnchanged();

    std::vector<std::string> legal;
    for (const auto& p : phones) legal.push_back(*p.label("Phonetic"));
    legal.push_back("zz");
    schemaEditor().setLegalLabels("Phonetic", "", legal);
    const std::string illegal = refusal(ErrorKind::kInvalidArgument, [&] {
        editor().setLabel(bundleId, "Phonetic", phones[0].localId, "", "qq");
    });
    EXPECT_NE(illegal.find("label 'qq' is not a legal label of Phonetic (legal: "),
              std::string::npos)
        << illegal;
    EXPECT_NE(illegal.find(" zz)"), std::string::npos) << illegal;
    editor().setLabel(bundleId, "Phonetic", phones[0].localId, "", "zz");
    ASSERT_TRUE(editor().undo());  // The label.
    ASSERT_TRUE(editor().undo());  // The legal labels.
    editor().setLabel(bundleId, "Phonetic", phones[0].localId, "", "qq");
    schemaEditor().setLegalLabels("Phonetic", "", {});
    EXPECT_TRUE(
        corpus->hierarchy().definitions().findLevel("Phonetic")->attributes[0].legalLabels.empty());
}

TEST_F(SchemaEditorTest, ALabelGroupIsQueryableAtOnceByAnOpenQueryEngine) {
    eql::QueryEngine engine(corpus->path());
    const auto phones = corpus->hierarchy().items(bundleId, "Phonetic");
    const std::string a = *phones[0].label("Phonetic");
    const std::string b = *phones[1].label("Phonetic");
    const std::size_t expected = engine.query("Phonetic == " + a + "|" + b).size();
    ASSERT_GT(expected, 0u);
    schemaEditor().addLabelGroup("Phonetic", "", "pair", {a, b});
    EXPECT_EQ(engine.query("Phonetic == pair").size(), expected);
    schemaEditor().addLabelGroup("", "", "everywhere", {a});
    EXPECT_EQ(corpus->hierarchy().definitions().labelGroups.size(), 1u);
    refusal(ErrorKind::kConflict,
            [&] { schemaEditor().addLabelGroup("Phonetic", "", "pair", {a}); });
    refusal(ErrorKind::kInvalidArgument,
            [&] { schemaEditor().addLabelGroup("Phonetic", "", "none", {}); });
    refusal(ErrorKind::kNotFound, [&] { schemaEditor().removeLabelGroup("Phonetic", "", "nope"); });
    schemaEditor().removeLabelGroup("Phonetic", "", "pair");
    schemaEditor().removeLabelGroup("", "", "everywhere");
    EXPECT_TRUE(corpus->hierarchy().definitions().labelGroups.empty());
    EXPECT_EQ(engine.query("Phonetic == pair").size(), 0u);  // Now only a label nothing has.
    ASSERT_TRUE(editor().undo());
    ASSERT_TRUE(editor().undo());
    EXPECT_EQ(engine.query("Phonetic == pair").size(), expected);
}

TEST_F(SchemaEditorTest, AutobuildLinksEachEventToTheSegmentHoldingItAndUndoRemovesThem) {
    schemaEditor().addLevel("Break", schema::LevelType::kEvent);
    // Events at samples 50 (in Phonetic 59, samples 0..100) and 150 (in 60, 101..201).
    editor().addEvent(bundleId, "Break", 50, "1");
    editor().addEvent(bundleId, "Break", 150, "4");
    EXPECT_NE(
        refusal(ErrorKind::kNotFound, [&] { schemaEditor().autobuildLinks("Phonetic", "Break"); })
            .find("add it first with add-link"),
        std::string::npos);
    schemaEditor().addLink("Phonetic", "Break", schema::LinkType::kOneToMany);
    const SchemaChange c = schemaEditor().autobuildLinks("Phonetic", "Break");
    EXPECT_EQ(c.links, 2u);
    const auto breaks = corpus->hierarchy().items(bundleId, "Break");
    ASSERT_EQ(breaks.size(), 2u);
    EXPECT_EQ(corpus->hierarchy().ancestors(bundleId, breaks[0].localId, "Phonetic"),
              std::vector<std::int64_t>{59});
    EXPECT_EQ(corpus->hierarchy().ancestors(bundleId, breaks[1].localId, "Phonetic"),
              std::vector<std::int64_t>{60});
    // The dominance closure reaches up through the Phonemes (ITEM levels, derived times).
    EXPECT_EQ(corpus->hierarchy().ancestors(bundleId, breaks[1].localId, "Word").size(), 1u);
    // Nothing left to link: no edit.
    EXPECT_EQ(schemaEditor().autobuildLinks("Phonetic", "Break").edit, 0);
    ASSERT_TRUE(editor().undo());
    EXPECT_TRUE(corpus->hierarchy().ancestors(bundleId, breaks[0].localId, "Phonetic").empty());
    ASSERT_TRUE(editor().redo());
    EXPECT_EQ(corpus->hierarchy().ancestors(bundleId, breaks[0].localId, "Phonetic").size(), 1u);
}

TEST_F(SchemaEditorTest, AutobuildFromAnItemLevelUsesItsDerivedTimes) {
    schemaEditor().addLevel("Mark", schema::LevelType::kEvent);
    editor().addEvent(bundleId, "Mark", 150, "x");
    schemaEditor().addLink("Syllable", "Mark", schema::LinkType::kOneToMany);
    EXPECT_EQ(schemaEditor().autobuildLinks("Syllable", "Mark").links, 1u);
    const auto mark = corpus->hierarchy().items(bundleId, "Mark").front();
    const auto syllables = corpus->hierarchy().ancestors(bundleId, mark.localId, "Syllable");
    ASSERT_EQ(syllables.size(), 1u);
    const auto phones = corpus->hierarchy().descendants(bundleId, syllables[0], "Phonetic");
    EXPECT_NE(std::find(phones.begin(), phones.end(), 60), phones.end());
}

TEST_F(SchemaEditorTest, ASchemaEditDiscardsTheUndoneEdits) {
    schemaEditor().addLevel("A", schema::LevelType::kEvent);
    ASSERT_TRUE(editor().undo());
    schemaEditor().addLevel("B", schema::LevelType::kEvent);
    EXPECT_FALSE(editor().redo());
    EXPECT_EQ(corpus->editLog().entries().size(), 1u);
}

TEST_F(SchemaEditorTest, SchemaEditsAndTheirUndoSurviveReopeningTheCorpus) {
    schemaEditor().addAttribute("Syllable", "Stress");
    const auto path = corpus->path();
    corpus.reset();
    corpus.emplace(Corpus::open(path));
    ASSERT_TRUE(editor().undo());
    EXPECT_TRUE(sameDefinitions(corpus->hierarchy().definitions(), originalDef));
}

}  // namespace
}  // namespace prosodb::db
