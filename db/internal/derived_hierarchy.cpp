// db/internal/derived_hierarchy.cpp: closure by memoised depth-first search over the links.
#include "db/internal/derived_hierarchy.h"

#include <algorithm>
#include <functional>
#include <unordered_map>

namespace prosodb::db::internal {

using schema::LevelType;

namespace {

struct Span {
    std::optional<std::int64_t> start;
    std::optional<std::int64_t> end;
    void add(std::int64_t s, std::int64_t e) {
        start = start ? std::min(*start, s) : s;
        end = end ? std::max(*end, e) : e;
    }
};

}  // namespace

DerivedHierarchy deriveHierarchy(const schema::HierarchyDef& def,
                                 const schema::Annotation& annotation) {
    std::unordered_map<std::int64_t, std::size_t> index;
    index.reserve(annotation.items.size());
    for (std::size_t i = 0; i < annotation.items.size(); ++i)
        index[annotation.items[i].localId] = i;
    std::vector<std::vector<std::size_t>> children(annotation.items.size());
    for (const schema::Link& link : annotation.links) {
        children[index.at(link.fromId)].push_back(index.at(link.toId));
    }
    std::vector<LevelType> type(annotation.items.size(), LevelType::kItem);
    for (std::size_t i = 0; i < annotation.items.size(); ++i) {
        if (const schema::LevelDef* level = def.findLevel(annotation.items[i].level))
            type[i] = level->type;
    }

    // descendants[i] is filled once, the first time item i is reached.
    std::vector<std::vector<std::size_t>> descendants(annotation.items.size());
    std::vector<bool> done(annotation.items.size(), false);
    std::function<const std::vector<std::size_t>&(std::size_t)> visit =
        [&](std::size_t i) -> const std::vector<std::size_t>& {
        if (done[i]) return descendants[i];
        std::vector<std::size_t> all;
        for (std::size_t c : children[i]) {
            all.push_back(c);
            const auto& below = visit(c);
            all.insert(all.end(), below.begin(), below.end());
        }
        std::sort(all.begin(), all.end());
        all.erase(std::unique(all.begin(), all.end()), all.end());
        descendants[i] = std::move(all);
        done[i] = true;
        return descendants[i];
    };

    DerivedHierarchy out;
    out.times.resize(annotation.items.size());
    for (std::size_t i = 0; i < annotation.items.size(); ++i) {
        const auto& below = visit(i);
        for (std::size_t d : below)
            out.dominance.emplace_back(static_cast<std::uint32_t>(i),
                                       static_cast<std::uint32_t>(d));
        if (type[i] != LevelType::kItem) continue;
        Span segments;
        Span events;
        for (std::size_t d : below) {
            const schema::Item& item = annotation.items[d];
            if (type[d] == LevelType::kSegment && item.sampleStart && item.sampleDur) {
                segments.add(*item.sampleStart, *item.sampleStart + *item.sampleDur);
            } else if (type[d] == LevelType::kEvent && item.samplePoint) {
                events.add(*item.samplePoint, *item.samplePoint);
            }
        }
        const Span& span = segments.start ? segments : events;
        if (span.start) out.times[i] = std::pair{*span.start, *span.end};
    }
    return out;
}

}  // namespace prosodb::db::internal
