// tests/fuzz/fuzz_lab.cpp: ESPS/xlabel label files, parsed and converted as SEGMENT and EVENT
// levels.
#include "importers/lab_file.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace prosodb;
    static const schema::LevelDef kSegment{
        "Phonetic", schema::LevelType::kSegment, {{"Phonetic", {}, {}}}};
    static const schema::LevelDef kEvent{"Tone", schema::LevelType::kEvent, {{"Tone", {}, {}}}};
    fuzz::expectOnlyErrors([&] {
        const importers::LabFile lab = importers::parseLabFile(fuzz::text(data, size), "fuzz.lab");
        importers::labFileText(lab);
        for (const schema::LevelDef* level : {&kSegment, &kEvent}) {
            fuzz::expectOnlyErrors([&] {
                const auto items = importers::labItems(lab, *level, {20000, 1000}, 1, "fuzz.lab");
                importers::labFromItems(items, *level, level->name, 20000, "fuzz");
            });
        }
    });
    return 0;
}
