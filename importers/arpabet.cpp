// importers/arpabet.cpp: phoneme names, stress digits and the Festival radio phone mapping.
#include "importers/arpabet.h"

#include <cctype>
#include <cstdint>

namespace prosodb::importers {

namespace {

char upperAscii(char c) {
    return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
}

// Every name is one or two letters, so a name's two upper-case bytes index a table of 64 Ki
// entries: a dictionary of 100,000 words looks up some 600,000 phones.
std::size_t nameKey(char a, char b) {
    return static_cast<std::size_t>(static_cast<unsigned char>(a)) << 8 |
           static_cast<unsigned char>(b);
}

const std::array<std::int8_t, 1 << 16>& nameTable() {
    static const std::array<std::int8_t, 1 << 16> kTable = [] {
        std::array<std::int8_t, 1 << 16> t{};
        t.fill(-1);
        const auto& names = arpabetPhonemes();
        for (std::size_t i = 0; i < names.size(); ++i) {
            t[nameKey(names[i][0], names[i].size() > 1 ? names[i][1] : '\0')] =
                static_cast<std::int8_t>(i);
        }
        return t;
    }();
    return kTable;
}

}  // namespace

const std::array<std::string_view, kArpabetPhonemes>& arpabetPhonemes() {
    static const std::array<std::string_view, kArpabetPhonemes> kNames{
        "AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER", "EY", "IH", "IY", "OW", "OY",
        "UH", "UW", "B",  "CH", "D",  "DH", "F",  "G",  "HH", "JH", "K",  "L",  "M",
        "N",  "NG", "P",  "R",  "S",  "SH", "T",  "TH", "V",  "W",  "Y",  "Z",  "ZH"};
    return kNames;
}

std::string ArpabetPhone::text() const {
    std::string out(arpabetPhonemes()[static_cast<std::size_t>(phoneme)]);
    if (isVowel() && stress >= 0) out += static_cast<char>('0' + stress);
    return out;
}

std::optional<int> arpabetIndex(std::string_view name) {
    if (name.empty() || name.size() > 2) return std::nullopt;
    const int index =
        nameTable()[nameKey(upperAscii(name[0]), name.size() > 1 ? upperAscii(name[1]) : '\0')];
    if (index < 0) return std::nullopt;
    return index;
}

std::optional<ArpabetPhone> parseArpabet(std::string_view text) {
    if (text.empty()) return std::nullopt;
    int stress = -1;
    const char last = text.back();
    if (last >= '0' && last <= '9') {
        if (last > '2') return std::nullopt;
        stress = last - '0';
        text.remove_suffix(1);
    }
    const std::optional<int> index = arpabetIndex(text);
    if (!index) return std::nullopt;
    ArpabetPhone phone{*index, stress};
    if (phone.isVowel() != (stress >= 0)) return std::nullopt;
    return phone;
}

bool isFestivalPause(std::string_view phone) {
    return phone == "pau" || phone == "h#" || phone == "brth";
}

std::optional<std::vector<ArpabetPhone>> festivalToArpabet(std::string_view phone,
                                                           int syllableStress) {
    if (isFestivalPause(phone)) return std::vector<ArpabetPhone>{};
    const int stress = syllableStress < 0 ? 0 : (syllableStress > 2 ? 2 : syllableStress);
    auto named = [](std::string_view name, int s) {
        ArpabetPhone p{*arpabetIndex(name), -1};
        if (p.isVowel()) p.stress = s;
        return p;
    };
    // Festival's names are lower case; an upper-case name is not a radio phone.
    for (char c : phone) {
        if (std::isupper(static_cast<unsigned char>(c))) return std::nullopt;
    }
    if (phone == "ax") return std::vector<ArpabetPhone>{named("AH", 0)};
    if (phone == "axr") return std::vector<ArpabetPhone>{named("ER", stress)};
    if (phone == "el") return std::vector<ArpabetPhone>{named("AH", 0), named("L", -1)};
    if (phone == "em") return std::vector<ArpabetPhone>{named("AH", 0), named("M", -1)};
    if (phone == "en") return std::vector<ArpabetPhone>{named("AH", 0), named("N", -1)};
    if (phone == "hv") return std::vector<ArpabetPhone>{named("HH", -1)};
    if (phone == "nx") return std::vector<ArpabetPhone>{named("N", -1)};
    if (phone == "dx") return std::vector<ArpabetPhone>{named("T", -1)};
    if (!arpabetIndex(phone)) return std::nullopt;
    return std::vector<ArpabetPhone>{named(phone, stress)};
}

}  // namespace prosodb::importers
