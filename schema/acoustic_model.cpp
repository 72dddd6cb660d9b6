#include "schema/acoustic_model.h"

#include <algorithm>

namespace prosodb::schema {
namespace {

std::uint64_t acousticModelKey(int base, int left, int right, WordPosition position) {
    return (static_cast<std::uint64_t>(static_cast<std::uint16_t>(base)) << 40) |
           (static_cast<std::uint64_t>(static_cast<std::uint16_t>(left)) << 24) |
           (static_cast<std::uint64_t>(static_cast<std::uint16_t>(right)) << 8) |
           static_cast<std::uint64_t>(position);
}

int acousticModelLookup(
    const TriphoneIndex& index, int base, int left, int right, WordPosition position) {
    const std::uint64_t key = acousticModelKey(base, left, right, position);
    auto it = std::lower_bound(index.keys.begin(), index.keys.end(), key);
    if (it == index.keys.end() || *it != key) return -1;
    return index.phones[static_cast<std::size_t>(it - index.keys.begin())];
}

}  // namespace

TriphoneIndex buildTriphoneIndex(const AcousticModel& model) {
    std::vector<std::pair<std::uint64_t, int>> entries;
    for (std::size_t i = 0; i < model.modelPhones.size(); ++i) {
        const ModelPhone& p = model.modelPhones[i];
        if (p.left < 0 || p.right < 0) continue;
        entries.emplace_back(acousticModelKey(p.base, p.left, p.right, p.position),
                             static_cast<int>(i));
    }
    std::sort(entries.begin(), entries.end());
    TriphoneIndex index;
    index.keys.reserve(entries.size());
    index.phones.reserve(entries.size());
    for (const auto& [key, phone] : entries) {
        index.keys.push_back(key);
        index.phones.push_back(phone);
    }
    return index;
}

int findModelPhone(const AcousticModel& model,
                   const TriphoneIndex& index,
                   int base,
                   int left,
                   int right,
                   WordPosition position) {
    const int n = model.ciPhoneCount();
    if (base < 0 || base >= n) return base;
    if (left < 0 || right < 0 || left >= n || right >= n) return base;
    const int sil = model.silence;
    if (sil >= 0 && model.filler[static_cast<std::size_t>(left)]) left = sil;
    if (sil >= 0 && model.filler[static_cast<std::size_t>(right)]) right = sil;
    if (int p = acousticModelLookup(index, base, left, right, position); p >= 0) return p;
    for (int pos = 0; pos < 4; ++pos) {
        if (pos == static_cast<int>(position)) continue;
        if (int p = acousticModelLookup(index, base, left, right, static_cast<WordPosition>(pos));
            p >= 0)
            return p;
    }
    if (sil >= 0) {
        int newLeft = left, newRight = right;
        if (position == WordPosition::kBegin || position == WordPosition::kSingle) newLeft = sil;
        if (position == WordPosition::kEnd || position == WordPosition::kSingle) newRight = sil;
        if (newLeft != left || newRight != right) {
            if (int p = acousticModelLookup(index, base, newLeft, newRight, position); p >= 0)
                return p;
        }
    }
    return base;
}

}  // namespace prosodb::schema
