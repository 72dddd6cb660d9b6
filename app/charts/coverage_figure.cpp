// app/charts/coverage_figure.cpp: counts to bars, zero counts to flags.
#include "app/charts/coverage_figure.h"

#include <fmt/format.h>

namespace prosodb::charts {

namespace {

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& s : items) out += (out.empty() ? "" : " ") + s;
    return out;
}

void addCount(BarGroup& group, std::size_t count) {
    group.mean.push_back(static_cast<double>(count));
    group.flagged.push_back(count == 0);
}

}  // namespace

ComparisonFigure coverageFigure(const analysis::PhonemeCoverage& coverage,
                                const std::string& title) {
    const auto& names = importers::arpabetPhonemes();
    BarPanel phonemes;
    phonemes.title = "phonemes";
    phonemes.yLabel = "tokens";
    phonemes.flagLabel = "no token";
    BarGroup tokens{"tokens", {}, {}, std::nullopt, {}};
    for (std::size_t i = 0; i < names.size(); ++i) {
        phonemes.categories.emplace_back(names[i]);
        addCount(tokens, coverage.phonemes[i]);
    }
    phonemes.groups.push_back(std::move(tokens));

    BarPanel vowels;
    vowels.title = "vowels × stress";
    vowels.yLabel = "tokens";
    vowels.flagLabel = "no token";
    for (int s = 0; s < 3; ++s)
        vowels.groups.push_back({fmt::format("stress {}", s), {}, {}, std::nullopt, {}});
    for (std::size_t v = 0; v < importers::kArpabetVowels; ++v) {
        vowels.categories.emplace_back(names[v]);
        for (std::size_t s = 0; s < 3; ++s) addCount(vowels.groups[s], coverage.vowelStress[v][s]);
    }

    ComparisonFigure figure;
    figure.title = title;
    figure.columns = 2;
    figure.panels.emplace_back(std::move(phonemes));
    figure.panels.emplace_back(std::move(vowels));
    const std::vector<std::string> missing = coverage.missingPhonemes();
    const std::vector<std::string> missingStress = coverage.missingVowelStress();
    if (missing.empty() && missingStress.empty()) {
        figure.caption = "every phoneme and vowel-stress pair has a token";
    } else {
        figure.caption =
            fmt::format("no token (▲): {} phoneme{}{}{}; {} vowel-stress pair{}{}{}",
                        missing.size(), missing.size() == 1 ? "" : "s", missing.empty() ? "" : ": ",
                        joined(missing), missingStress.size(), missingStress.size() == 1 ? "" : "s",
                        missingStress.empty() ? "" : ": ", joined(missingStress));
    }
    return figure;
}

}  // namespace prosodb::charts
