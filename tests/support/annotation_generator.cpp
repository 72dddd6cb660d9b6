// tests/support/annotation_generator.cpp: builds level by level, parents spread evenly.
#include "tests/support/annotation_generator.h"

#include <algorithm>
#include <string>
#include <vector>

namespace prosodb::testing {

schema::Annotation thesisAnnotation(std::int64_t items, std::int64_t segmentSamples) {
    const std::int64_t phrases = std::max<std::int64_t>(1, items / 250);
    const std::int64_t words = std::max<std::int64_t>(1, items / 25);
    const std::int64_t syllables = std::max<std::int64_t>(1, items / 10);
    const std::int64_t rest = items - 1 - phrases - words - syllables;
    const std::int64_t phonemes = rest / 2;
    const std::int64_t phones = rest - phonemes;
    const std::vector<std::pair<std::string, std::int64_t>> levels = {
        {"Utterance", 1},        {"Phrase", phrases},   {"Word", words},
        {"Syllable", syllables}, {"Phoneme", phonemes}, {"Phonetic", phones}};
    schema::Annotation a;
    a.items.reserve(static_cast<std::size_t>(items));
    std::int64_t nextId = 1;
    std::int64_t parentFirst = 0;
    std::int64_t parentCount = 0;
    for (const auto& [level, count] : levels) {
        const std::int64_t first = nextId;
        for (std::int64_t i = 0; i < count; ++i) {
            schema::Item item;
            item.localId = nextId++;
            item.level = level;
            item.labels = {{level, level.substr(0, 2) + std::to_string(i % 40)}};
            if (level == "Phonetic") {
                item.sampleStart = i * (segmentSamples + 1);
                item.sampleDur = segmentSamples;
            }
            a.items.push_back(std::move(item));
            if (parentCount > 0) {
                const std::int64_t parent =
                    parentFirst + std::min(parentCount - 1, i * parentCount / count);
                a.links.push_back({parent, first + i, ""});
            }
        }
        parentFirst = first;
        parentCount = count;
    }
    return a;
}

}  // namespace prosodb::testing
