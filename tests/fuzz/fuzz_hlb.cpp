// tests/fuzz/fuzz_hlb.cpp: EMU hlb files, parsed and merged under the ae database's template.
#include "importers/legacy_emu.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace prosodb;
    static const importers::LegacyTemplate kTemplate = importers::parseLegacyTemplate(
        "level Utterance\nlevel Intonational Utterance\nlevel Intermediate Intonational\nlevel "
        "Word Intermediate\n"
        "level Syllable Word\nlevel Phoneme Syllable\nlevel Phonetic Phoneme many-to-many\nlevel "
        "Tone Syllable\n"
        "level Foot Intonational\nlevel Syllable Foot\nlabel Word Accent\nlabel Word Text\n",
        "fuzz.tpl", "fuzz");
    fuzz::expectOnlyErrors([&] {
        const importers::HlbFile hlb = importers::parseHlbFile(fuzz::text(data, size), "fuzz.hlb");
        importers::legacyAnnotation(kTemplate, &hlb, "fuzz.hlb", {}, 20000);
    });
    return 0;
}
