// tests/fuzz/fuzz_emudb_annotation.cpp: emuDB _annot.json files, against the ae hierarchy's shape.
#include "importers/emudb.h"
#include "schema/hierarchy.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

// The ae database's levels and links (its _DBconfig.json), so that most inputs reach the items.
prosodb::schema::HierarchyDef aeHierarchy() {
    using prosodb::schema::LevelType;
    using prosodb::schema::LinkType;
    prosodb::schema::HierarchyDef def;
    auto level = [](const char* name, LevelType type) {
        return prosodb::schema::LevelDef{name, type, {{name, {}, {}}}};
    };
    def.levels = {level("Utterance", LevelType::kItem),    level("Intonational", LevelType::kItem),
                  level("Intermediate", LevelType::kItem), level("Word", LevelType::kItem),
                  level("Syllable", LevelType::kItem),     level("Phoneme", LevelType::kItem),
                  level("Phonetic", LevelType::kSegment),  level("Tone", LevelType::kEvent),
                  level("Foot", LevelType::kItem)};
    def.levels[3].attributes.push_back({"Accent", {}, {}});
    def.levels[3].attributes.push_back({"Text", {}, {}});
    def.links = {{"Utterance", "Intonational", LinkType::kOneToMany},
                 {"Intonational", "Intermediate", LinkType::kOneToMany},
                 {"Intermediate", "Word", LinkType::kOneToMany},
                 {"Word", "Syllable", LinkType::kOneToMany},
                 {"Syllable", "Phoneme", LinkType::kOneToMany},
                 {"Phoneme", "Phonetic", LinkType::kManyToMany},
                 {"Syllable", "Tone", LinkType::kOneToMany},
                 {"Intonational", "Foot", LinkType::kOneToMany},
                 {"Foot", "Syllable", LinkType::kOneToMany}};
    return def;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const prosodb::schema::HierarchyDef hierarchy = aeHierarchy();
    prosodb::fuzz::expectOnlyErrors([&] {
        prosodb::importers::parseEmuAnnotation(prosodb::fuzz::text(data, size), "fuzz_annot.json",
                                               hierarchy);
    });
    return 0;
}
