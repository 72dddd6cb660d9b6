// db/internal/annotation_validator.cpp: the rules every stored annotation obeys.
#include "db/internal/annotation_validator.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "schema/error.h"

namespace prosodb::db::internal {

using schema::Error;
using schema::ErrorKind;
using schema::Item;
using schema::LevelDef;
using schema::LevelType;

namespace {

[[noreturn]] void refuse(const std::string& where, const std::string& message) {
    throw Error(ErrorKind::kInvalidArgument, where, message);
}

std::string itemName(const Item& item) {
    return fmt::format("item {} ({})", item.localId, item.level);
}

void checkLabels(const LevelDef& level, const Item& item, const std::string& where) {
    std::set<std::string> seen;
    for (const schema::Label& label : item.labels) {
        auto attribute = std::find_if(level.attributes.begin(), level.attributes.end(),
                                      [&](const auto& a) { return a.name == label.attribute; });
        if (attribute == level.attributes.end()) {
            refuse(where, fmt::format("{}: level {} has no attribute {}", itemName(item),
                                      level.name, label.attribute));
        }
        if (!seen.insert(label.attribute).second) {
            refuse(where, fmt::format("{}: attribute {} is labelled twice", itemName(item),
                                      label.attribute));
        }
        const auto& legal = attribute->legalLabels;
        if (!legal.empty() && !label.value.empty() &&
            std::find(legal.begin(), legal.end(), label.value) == legal.end()) {
            refuse(where, fmt::format("{}: label '{}' is not a legal label of {} (legal: {})",
                                      itemName(item), label.value, label.attribute,
                                      fmt::join(legal, " ")));
        }
    }
}

void checkTimes(const LevelDef& level,
                const Item& item,
                std::int64_t samples,
                const std::string& where) {
    if (level.type == LevelType::kSegment) {
        if (!item.sampleStart || !item.sampleDur) {
            refuse(where,
                   fmt::format("{}: a SEGMENT needs a start and a duration", itemName(item)));
        }
        if (*item.sampleStart < 0 || *item.sampleDur < 0 ||
            *item.sampleStart + *item.sampleDur > samples) {
            refuse(where,
                   fmt::format("{}: samples {}..{} lie outside the audio (0..{})", itemName(item),
                               *item.sampleStart, *item.sampleStart + *item.sampleDur, samples));
        }
    } else if (level.type == LevelType::kEvent) {
        if (!item.samplePoint)
            refuse(where, fmt::format("{}: an EVENT needs a point", itemName(item)));
        if (*item.samplePoint < 0 || *item.samplePoint > samples) {
            refuse(where, fmt::format("{}: sample {} lies outside the audio (0..{})",
                                      itemName(item), *item.samplePoint, samples));
        }
    }
}

// Segments of a level may leave gaps but never overlap; events never go backwards.
void checkOrder(const LevelDef& level,
                const Item& previous,
                const Item& item,
                const std::string& where) {
    if (level.type == LevelType::kSegment &&
        *item.sampleStart <= *previous.sampleStart + *previous.sampleDur) {
        refuse(where,
               fmt::format("{} starts at sample {}, inside the previous segment (item {}, "
                           "samples {}..{})",
                           itemName(item), *item.sampleStart, previous.localId,
                           *previous.sampleStart, *previous.sampleStart + *previous.sampleDur));
    }
    if (level.type == LevelType::kEvent && *item.samplePoint < *previous.samplePoint) {
        refuse(where,
               fmt::format("{} at sample {} comes before the previous event (item {}, sample {})",
                           itemName(item), *item.samplePoint, previous.localId,
                           *previous.samplePoint));
    }
}

void checkLinks(const schema::HierarchyDef& def,
                const schema::Annotation& annotation,
                const std::unordered_map<std::int64_t, const Item*>& byId,
                const std::string& where) {
    std::set<std::pair<std::int64_t, std::int64_t>> seen;
    // (sub item, super level) -> parent, and (super item, sub level) -> child, for the 1:n rules.
    std::map<std::pair<std::int64_t, std::string>, std::int64_t> parentOf, childOf;
    for (const schema::Link& link : annotation.links) {
        const auto from = byId.find(link.fromId);
        const auto to = byId.find(link.toId);
        if (from == byId.end() || to == byId.end()) {
            refuse(where, fmt::format("link {} -> {}: no item with id {}", link.fromId, link.toId,
                                      from == byId.end() ? link.fromId : link.toId));
        }
        const Item& super = *from->second;
        const Item& sub = *to->second;
        auto linkDef = std::find_if(def.links.begin(), def.links.end(), [&](const auto& l) {
            return l.superLevel == super.level && l.subLevel == sub.level;
        });
        if (linkDef == def.links.end()) {
            refuse(where, fmt::format("link {} -> {}: no link is defined from {} to {}",
                                      link.fromId, link.toId, super.level, sub.level));
        }
        if (!seen.insert({link.fromId, link.toId}).second) {
            refuse(where, fmt::format("link {} -> {} appears twice", link.fromId, link.toId));
        }
        if (linkDef->type != schema::LinkType::kManyToMany) {
            auto [it, fresh] = parentOf.insert({{sub.localId, super.level}, super.localId});
            if (!fresh) {
                refuse(where, fmt::format("{} has two parents on {} (items {} and {}) but the link "
                                          "is {}",
                                          itemName(sub), super.level, it->second, super.localId,
                                          schema::linkTypeName(linkDef->type)));
            }
        }
        if (linkDef->type == schema::LinkType::kOneToOne) {
            auto [it, fresh] = childOf.insert({{super.localId, sub.level}, sub.localId});
            if (!fresh) {
                refuse(where,
                       fmt::format("{} has two children on {} (items {} and {}) but the link "
                                   "is ONE_TO_ONE",
                                   itemName(super), sub.level, it->second, sub.localId));
            }
        }
    }
}

}  // namespace

void validateAnnotation(const schema::HierarchyDef& def,
                        const schema::Annotation& annotation,
                        std::int64_t samples,
                        const std::string& where) {
    std::unordered_map<std::int64_t, const Item*> byId;
    std::unordered_map<std::string, const Item*> lastOfLevel;
    for (const Item& item : annotation.items) {
        const LevelDef* level = def.findLevel(item.level);
        if (!level)
            refuse(where, fmt::format("{}: no level {} is defined", itemName(item), item.level));
        if (!byId.insert({item.localId, &item}).second) {
            refuse(where, fmt::format("item id {} is used twice", item.localId));
        }
        checkLabels(*level, item, where);
        checkTimes(*level, item, samples, where);
        const Item*& last = lastOfLevel[item.level];
        if (last) checkOrder(*level, *last, item, where);
        last = &item;
    }
    checkLinks(def, annotation, byId, where);
}

}  // namespace prosodb::db::internal
