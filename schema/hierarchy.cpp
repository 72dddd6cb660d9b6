// schema/hierarchy.cpp: names of level and link types, and the thesis's default hierarchy.
#include "schema/hierarchy.h"

namespace prosodb::schema {

const char* levelTypeName(LevelType type) {
    switch (type) {
        case LevelType::kItem:
            return "ITEM";
        case LevelType::kSegment:
            return "SEGMENT";
        case LevelType::kEvent:
            return "EVENT";
    }
    return "ITEM";
}

std::optional<LevelType> levelTypeFromName(const std::string& name) {
    if (name == "ITEM") return LevelType::kItem;
    if (name == "SEGMENT") return LevelType::kSegment;
    if (name == "EVENT") return LevelType::kEvent;
    return std::nullopt;
}

const char* linkTypeName(LinkType type) {
    switch (type) {
        case LinkType::kOneToMany:
            return "ONE_TO_MANY";
        case LinkType::kManyToMany:
            return "MANY_TO_MANY";
        case LinkType::kOneToOne:
            return "ONE_TO_ONE";
    }
    return "ONE_TO_MANY";
}

std::optional<LinkType> linkTypeFromName(const std::string& name) {
    if (name == "ONE_TO_MANY") return LinkType::kOneToMany;
    if (name == "MANY_TO_MANY") return LinkType::kManyToMany;
    if (name == "ONE_TO_ONE") return LinkType::kOneToOne;
    return std::nullopt;
}

const LevelDef* HierarchyDef::findLevel(const std::string& name) const {
    for (const LevelDef& level : levels) {
        if (level.name == name) return &level;
    }
    return nullptr;
}

const std::string* Item::label(const std::string& attribute) const {
    for (const Label& l : labels) {
        if (l.attribute == attribute) return &l.value;
    }
    return nullptr;
}

HierarchyDef thesisHierarchy() {
    auto level = [](std::string name, LevelType type, std::vector<std::string> extra = {}) {
        LevelDef def{name, type, {AttributeDef{name, {}, {}}}};
        for (std::string& attribute : extra)
            def.attributes.push_back(AttributeDef{attribute, {}, {}});
        return def;
    };
    HierarchyDef def;
    def.levels = {
        level("Utterance", LevelType::kItem),
        level("Phrase", LevelType::kItem),
        level("Word", LevelType::kItem, {"Accent", "Text"}),
        level("Syllable", LevelType::kItem, {"Pitch_Accent"}),
        level("Phoneme", LevelType::kItem),
        level("Phonetic", LevelType::kSegment),
    };
    def.links = {
        {"Utterance", "Phrase", LinkType::kOneToMany},
        {"Phrase", "Word", LinkType::kOneToMany},
        {"Word", "Syllable", LinkType::kOneToMany},
        {"Syllable", "Phoneme", LinkType::kOneToMany},
        {"Phoneme", "Phonetic", LinkType::kManyToMany},
    };
    return def;
}

}  // namespace prosodb::schema
