// schema/hierarchy.h: the annotation hierarchy's definitions and items, as in emuDB.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "schema/session.h"

namespace prosodb::schema {

// ITEM levels carry no time of their own (their times derive from descendants); SEGMENT items
// have a start and a duration; EVENT items a single point.
enum class LevelType { kItem, kSegment, kEvent };

enum class LinkType { kOneToMany, kManyToMany, kOneToOne };

// "ITEM", "SEGMENT", "EVENT" and back; levelTypeFromName returns nullopt for anything else.
const char* levelTypeName(LevelType type);
std::optional<LevelType> levelTypeFromName(const std::string& name);
// "ONE_TO_MANY", "MANY_TO_MANY", "ONE_TO_ONE" and back.
const char* linkTypeName(LinkType type);
std::optional<LinkType> linkTypeFromName(const std::string& name);

struct LabelGroup {
    std::string name;
    std::vector<std::string> values;
};

// A parallel label of a level; the first attribute of every level has the level's name.
struct AttributeDef {
    std::string name;
    std::vector<std::string> legalLabels;  // Empty: any label is legal.
    std::vector<LabelGroup> labelGroups;
};

struct LevelDef {
    std::string name;
    LevelType type = LevelType::kItem;
    std::vector<AttributeDef> attributes;  // attributes[0].name == name.
};

struct LinkDef {
    std::string superLevel;
    std::string subLevel;
    LinkType type = LinkType::kOneToMany;
};

// A corpus's level, link and database-wide label-group definitions (emuDB's _DBconfig.json).
struct HierarchyDef {
    std::vector<LevelDef> levels;  // In display order.
    std::vector<LinkDef> links;
    std::vector<LabelGroup> labelGroups;

    const LevelDef* findLevel(const std::string& name) const;
};

// The thesis's hierarchy, the default of a new corpus: Utterance > Phrase > Word > Syllable >
// Phoneme (ITEM levels) > Phonetic (SEGMENT); Word has Accent and Text, Syllable Pitch_Accent.
HierarchyDef thesisHierarchy();

struct Label {
    std::string attribute;
    std::string value;
};

// One annotation item of a bundle. Times are in samples at the bundle's rate:
// SEGMENT: sampleStart and sampleDur; EVENT: samplePoint; ITEM: none stored, derived on reads.
struct Item {
    RowId id = 0;
    std::int64_t localId = 0;  // Bundle-local id, kept from the source file.
    std::string level;
    std::int64_t seqIdx = 0;  // 0-based order within its level and bundle.
    std::optional<std::int64_t> sampleStart;
    std::optional<std::int64_t> sampleDur;
    std::optional<std::int64_t> samplePoint;
    // ITEM levels: first and last sample spanned by time-bearing descendants (reads only).
    std::optional<std::int64_t> derivedStart;
    std::optional<std::int64_t> derivedEnd;
    std::vector<Label> labels;
    // An aligner's confidence in the boundary at sampleStart (SEGMENT) or samplePoint (EVENT),
    // in [0, 1]; nullopt when no aligner placed it or a person has moved it since.
    std::optional<double> confidence;

    // The label of the given attribute, or nullptr.
    const std::string* label(const std::string& attribute) const;
};

// A link between two items of one bundle, by their bundle-local ids (fromId dominates toId).
struct Link {
    std::int64_t fromId = 0;
    std::int64_t toId = 0;
    std::string label;
};

// A bundle's whole annotation, as read from or written to an interchange file.
struct Annotation {
    std::vector<Item> items;
    std::vector<Link> links;
};

}  // namespace prosodb::schema
