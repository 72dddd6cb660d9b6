// app/pipeline/aligner_annotation.cpp: aligner tiers found, phones assigned to words, stress
// taken from the dictionary, the hierarchy built.
#include "app/pipeline/aligner_annotation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "importers/arpabet.h"
#include "schema/error.h"

namespace prosodb::pipeline {

using importers::ArpabetPhone;
using importers::CmuSyllable;
using schema::Error;
using schema::ErrorKind;

namespace {

bool isPauseLabel(const std::string& label) {
    return label.empty() || label == "sil" || label == "sp" || label == "<p:>" || label == "<p>" ||
           label == "SIL" || label == "<sil>";
}

const importers::TextGridTier* tierNamed(const importers::TextGrid& grid, const std::string& name) {
    for (const auto& t : grid.tiers)
        if (t.interval && t.name == name) return &t;
    return nullptr;
}

std::vector<TimedLabel> tierLabels(const importers::TextGridTier& tier) {
    std::vector<TimedLabel> out;
    for (const auto& iv : tier.intervals) out.push_back({iv.text, iv.xmin, iv.xmax});
    return out;
}

// A phone of the annotation: its label, samples [begin, end), and its word (-1 for a pause).
struct PlacedPhone {
    std::string label;
    std::int64_t begin = 0;
    std::int64_t end = 0;
    int word = -1;
};

std::vector<ArpabetPhone> withoutStress(const std::vector<ArpabetPhone>& phones) {
    std::vector<ArpabetPhone> out = phones;
    for (ArpabetPhone& p : out) p.stress = p.isVowel() ? 0 : -1;
    return out;
}

// The word's phones with stress, in syllables.
std::vector<CmuSyllable> wordSyllables(const std::string& word,
                                       std::vector<ArpabetPhone> phones,
                                       bool stressGiven,
                                       const importers::CmuDictionary& dictionary) {
    const auto variants = dictionary.lookup(word);
    const std::vector<ArpabetPhone> bare = withoutStress(phones);
    for (const importers::CmuPronunciation* v : variants) {
        if (withoutStress(v->phones()) == bare) return v->syllables;
    }
    if (!stressGiven) {
        std::vector<int> stresses;
        if (!variants.empty())
            for (const ArpabetPhone& p : variants.front()->phones())
                if (p.isVowel()) stresses.push_back(p.stress);
        const auto vowels = static_cast<std::size_t>(std::count_if(
            phones.begin(), phones.end(), [](const ArpabetPhone& p) { return p.isVowel(); }));
        std::size_t v = 0;
        for (ArpabetPhone& p : phones) {
            if (!p.isVowel()) continue;
            p.stress = stresses.size() == vowels ? stresses[v] : (v == 0 ? 1 : 0);
            ++v;
        }
    }
    return importers::syllabify(phones);
}

std::string lowerText(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

}  // namespace

std::optional<std::string> sampaToArpabet(const std::string& sampa) {
    static const std::map<std::string, std::string> kMap{
        {"I", "IH"},  {"E", "EH"},  {"e", "EH"},  {"{", "AE"},  {"V", "AH"},  {"Q", "AA"},
        {"U", "UH"},  {"@", "AH"},  {"i:", "IY"}, {"i", "IY"},  {"u:", "UW"}, {"u", "UW"},
        {"3:", "ER"}, {"3`", "ER"}, {"@`", "ER"}, {"A:", "AA"}, {"A", "AA"},  {"O:", "AO"},
        {"O", "AO"},  {"eI", "EY"}, {"{I", "EY"}, {"aI", "AY"}, {"Ae", "AY"}, {"OI", "OY"},
        {"oI", "OY"}, {"@U", "OW"}, {"oU", "OW"}, {"aU", "AW"}, {"{O", "AW"}, {"I@", "IH"},
        {"e@", "EH"}, {"E@", "EH"}, {"U@", "UH"}, {"p", "P"},   {"b", "B"},   {"t", "T"},
        {"d", "D"},   {"k", "K"},   {"g", "G"},   {"f", "F"},   {"v", "V"},   {"T", "TH"},
        {"D", "DH"},  {"s", "S"},   {"z", "Z"},   {"S", "SH"},  {"Z", "ZH"},  {"h", "HH"},
        {"tS", "CH"}, {"dZ", "JH"}, {"m", "M"},   {"n", "N"},   {"N", "NG"},  {"l", "L"},
        {"r", "R"},   {"r\\", "R"}, {"w", "W"},   {"j", "Y"},   {"4", "T"},   {"?", "T"},
    };
    const auto it = kMap.find(sampa);
    if (it == kMap.end()) return std::nullopt;
    return it->second;
}

std::optional<AlignerTranscript> alignerTranscript(const importers::TextGrid& grid) {
    const std::vector<std::pair<std::string, std::string>> pairs{
        {"words", "phones"}, {"ORT-MAU", "MAU"}, {"ORT", "MAU"}};
    const importers::TextGridTier* words = nullptr;
    const importers::TextGridTier* phones = nullptr;
    for (const auto& [w, p] : pairs) {
        if ((words = tierNamed(grid, w)) && (phones = tierNamed(grid, p))) break;
    }
    if (!words || !phones) {
        // MFA with one speaker: "SPEAKER - words" and "SPEAKER - phones".
        for (const auto& t : grid.tiers) {
            const std::string suffix = " - words";
            if (t.name.size() > suffix.size() && t.name.ends_with(suffix)) {
                const std::string speaker = t.name.substr(0, t.name.size() - suffix.size());
                if (const auto* p = tierNamed(grid, speaker + " - phones")) {
                    words = &t;
                    phones = p;
                    break;
                }
            }
        }
    }
    if (!words || !phones) return std::nullopt;
    AlignerTranscript out;
    out.words = tierLabels(*words);
    out.phones = tierLabels(*phones);
    out.wordTier = words->name;
    out.phoneTier = phones->name;
    const bool arpabet = std::all_of(out.phones.begin(), out.phones.end(), [](const TimedLabel& p) {
        return isPauseLabel(p.text) || p.text == "spn" ||
               importers::parseArpabet(p.text).has_value();
    });
    out.alphabet = arpabet ? PhoneAlphabet::kArpabet : PhoneAlphabet::kSampa;
    return out;
}

AlignerTranscript alignerTranscript(const importers::PartiturFile& file) {
    AlignerTranscript out;
    out.alphabet = PhoneAlphabet::kSampa;
    out.wordTier = "ORT";
    out.phoneTier = "MAU";
    std::map<int, std::pair<double, double>> spans;
    for (const importers::PartiturSegment& s : file.segments) {
        const double start = static_cast<double>(s.start) / file.sampleRate;
        const double end = static_cast<double>(s.start + s.duration + 1) / file.sampleRate;
        out.phones.push_back({s.word < 0 ? "<p:>" : s.phone, start, end});
        if (s.word < 0) continue;
        auto [it, added] = spans.emplace(s.word, std::pair(start, end));
        if (!added) it->second.second = end;
    }
    for (const auto& [index, span] : spans)
        out.words.push_back({file.words.at(index), span.first, span.second});
    return out;
}

schema::Annotation alignerAnnotation(const AlignerTranscript& transcript,
                                     double rate,
                                     std::int64_t samples,
                                     const importers::CmuDictionary& dictionary,
                                     const std::string& where) {
    const auto toSample = [&](double t) {
        return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(t * rate + 1e-9)), 0,
                                        samples);
    };
    std::vector<TimedLabel> words;
    for (const TimedLabel& w : transcript.words)
        if (!isPauseLabel(w.text)) words.push_back(w);
    // Phones in time order, gaps and the ends filled with pauses, each given its word.
    std::vector<PlacedPhone> phones;
    std::int64_t cursor = 0;
    const auto pauseUntil = [&](std::int64_t end) {
        if (end > cursor) phones.push_back({"pau", cursor, end, -1});
        cursor = std::max(cursor, end);
    };
    for (const TimedLabel& p : transcript.phones) {
        const std::int64_t begin = toSample(p.start);
        const std::int64_t end = toSample(p.end);
        if (end <= begin) {
            throw Error(ErrorKind::kParse,
                        fmt::format("{}: tier {} phone '{}' at {} s", where, transcript.phoneTier,
                                    p.text, p.start),
                        fmt::format("is shorter than one sample at {} Hz", rate));
        }
        pauseUntil(begin);
        PlacedPhone placed{isPauseLabel(p.text) ? "pau" : p.text, begin, end, -1};
        const double mid = 0.5 * (p.start + p.end);
        for (std::size_t w = 0; w < words.size() && placed.label != "pau"; ++w) {
            if (words[w].start <= mid && mid < words[w].end) placed.word = static_cast<int>(w);
        }
        if (placed.label != "pau" && placed.word < 0) {
            throw Error(ErrorKind::kParse,
                        fmt::format("{}: tier {} phone '{}' at {} s", where, transcript.phoneTier,
                                    p.text, p.start),
                        fmt::format("lies in no interval of tier {}", transcript.wordTier));
        }
        if (placed.label == "pau" && !phones.empty() && phones.back().label == "pau") {
            phones.back().end = end;
        } else {
            phones.push_back(placed);
        }
        cursor = end;
    }
    pauseUntil(samples);

    schema::Annotation a;
    std::int64_t nextId = 1;
    const auto add = [&](const std::string& level, std::vector<schema::Label> labels) {
        schema::Item item;
        item.localId = nextId++;
        item.level = level;
        item.labels = std::move(labels);
        a.items.push_back(std::move(item));
        return a.items.back().localId;
    };
    std::string text;
    for (const TimedLabel& w : words) text += (text.empty() ? "" : " ") + w.text;
    const std::int64_t utterance = add("Utterance", {{"Utterance", text}});
    const std::int64_t phrase = add("Phrase", {{"Phrase", ""}});
    a.links.push_back({utterance, phrase, {}});
    std::vector<std::int64_t> wordIds;
    for (const TimedLabel& w : words) {
        wordIds.push_back(add("Word", {{"Word", lowerText(w.text)}, {"Text", w.text}}));
        a.links.push_back({phrase, wordIds.back(), {}});
    }
    // Per word: its phones' indexes, their ARPAbet, then syllables and phonemes.
    std::vector<std::vector<std::size_t>> wordPhones(words.size());
    for (std::size_t k = 0; k < phones.size(); ++k)
        if (phones[k].word >= 0) wordPhones[static_cast<std::size_t>(phones[k].word)].push_back(k);
    std::vector<std::int64_t> phonemeOfPhone(phones.size(), 0);
    for (std::size_t w = 0; w < words.size(); ++w) {
        std::vector<ArpabetPhone> arpabet;
        std::vector<std::size_t> placed;
        for (const std::size_t k : wordPhones[w]) {
            const std::string& label = phones[k].label;
            if (label == "spn") continue;  // MFA's unknown word: no phonemes to give it.
            std::optional<ArpabetPhone> phone;
            if (transcript.alphabet == PhoneAlphabet::kArpabet) {
                phone = importers::parseArpabet(label);
            } else if (const auto name = sampaToArpabet(label)) {
                const bool vowel = importers::arpabetIndex(*name).value_or(99) <
                                   static_cast<int>(importers::kArpabetVowels);
                phone = importers::parseArpabet(*name + (vowel ? "0" : ""));
            }
            if (!phone) {
                throw Error(
                    ErrorKind::kParse,
                    fmt::format("{}: tier {} phone '{}'", where, transcript.phoneTier, label),
                    transcript.alphabet == PhoneAlphabet::kArpabet
                        ? "is not ARPAbet"
                        : "is no English SAMPA symbol prosodb knows an ARPAbet phoneme for");
            }
            arpabet.push_back(*phone);
            placed.push_back(k);
        }
        if (arpabet.empty()) continue;
        const std::vector<CmuSyllable> syllables =
            wordSyllables(lowerText(words[w].text), arpabet,
                          transcript.alphabet == PhoneAlphabet::kArpabet, dictionary);
        std::size_t next = 0;
        for (const CmuSyllable& syllable : syllables) {
            const bool stressed = std::any_of(syllable.phones.begin(), syllable.phones.end(),
                                              [](const ArpabetPhone& p) { return p.stress > 0; });
            const std::int64_t sid = add("Syllable", {{"Syllable", stressed ? "S" : "W"}});
            a.links.push_back({wordIds[w], sid, {}});
            for (const ArpabetPhone& p : syllable.phones) {
                const std::int64_t pid = add("Phoneme", {{"Phoneme", p.text()}});
                a.links.push_back({sid, pid, {}});
                phonemeOfPhone[placed[next++]] = pid;
            }
        }
    }
    for (std::size_t k = 0; k < phones.size(); ++k) {
        const std::int64_t id = add("Phonetic", {{"Phonetic", phones[k].label}});
        schema::Item& item = a.items.back();
        item.sampleStart = phones[k].begin;
        item.sampleDur = phones[k].end - phones[k].begin - 1;
        if (phonemeOfPhone[k]) a.links.push_back({phonemeOfPhone[k], id, {}});
    }
    return a;
}

}  // namespace prosodb::pipeline
