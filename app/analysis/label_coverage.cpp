// app/analysis/label_coverage.cpp: labels parsed as ARPAbet and counted.
#include "app/analysis/label_coverage.h"

#include <set>

#include "db/eql/query_engine.h"

namespace prosodb::analysis {

PhonemeCoverage labelCoverage(const std::vector<std::string>& labels) {
    PhonemeCoverage c;
    std::set<std::string> others;
    for (const std::string& label : labels) {
        if (label.empty()) continue;
        ++c.tokens;
        std::string name = label;
        int stress = -1;
        if (!name.empty() && name.back() >= '0' && name.back() <= '9') {
            stress = name.back() - '0';
            name.pop_back();
        }
        const std::optional<int> index = importers::arpabetIndex(name);
        const bool vowel = index && *index < static_cast<int>(importers::kArpabetVowels);
        // A digit is stress on a vowel only; on a consonant, or beyond 2, the label is no phoneme.
        if (!index || (stress >= 0 && (!vowel || stress > 2))) {
            if (others.insert(label).second) c.outOfDictionary.push_back(label);
            continue;
        }
        ++c.found;
        const auto i = static_cast<std::size_t>(*index);
        ++c.phonemes[i];
        if (vowel && stress >= 0) ++c.vowelStress[i][static_cast<std::size_t>(stress)];
    }
    return c;
}

PhonemeCoverage corpusPhonemeCoverage(const std::filesystem::path& corpusFile,
                                      const std::string& level) {
    db::eql::QueryEngine engine(corpusFile);
    std::vector<std::string> labels;
    for (const db::eql::ResultRow& row : engine.query(level + " =~ .*"))
        labels.push_back(row.labels);
    return labelCoverage(labels);
}

}  // namespace prosodb::analysis
