// db/internal/edit_state.cpp: item states as JSON and their replay.
#include "db/internal/edit_state.h"

#include <algorithm>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::db::internal {

using nlohmann::json;
using schema::Error;
using schema::ErrorKind;

namespace {

using LinkKey = std::tuple<std::int64_t, std::int64_t, std::string>;

bool touches(const schema::Link& link, std::int64_t localId) {
    return link.fromId == localId || link.toId == localId;
}

std::vector<schema::Item>::iterator find(schema::Annotation& a,
                                         const std::string& level,
                                         std::int64_t localId) {
    return std::find_if(a.items.begin(), a.items.end(), [&](const schema::Item& i) {
        return i.level == level && i.localId == localId;
    });
}

std::optional<std::int64_t> optional(const json& state, const char* key) {
    return state.contains(key) ? std::optional(state[key].get<std::int64_t>()) : std::nullopt;
}

void setState(schema::Item& item, const json& state) {
    item.sampleStart = optional(state, "start");
    item.sampleDur = optional(state, "dur");
    item.samplePoint = optional(state, "point");
    item.confidence = state.contains("confidence")
                          ? std::optional(state["confidence"].get<double>())
                          : std::nullopt;
    item.labels.clear();
    for (const auto& [attribute, value] : state["labels"].items())
        item.labels.push_back({attribute, value.get<std::string>()});
}

std::int64_t timeOf(const schema::Item& item) {
    return item.sampleStart.value_or(item.samplePoint.value_or(0));
}

// Before the first item of the level that lies later, else after the level's last item.
void insertByTime(schema::Annotation& a, schema::Item item) {
    auto at = a.items.end();
    for (auto it = a.items.begin(); it != a.items.end(); ++it) {
        if (it->level != item.level) continue;
        if (timeOf(*it) > timeOf(item)) {
            at = it;
            break;
        }
        at = it + 1;
    }
    a.items.insert(at, std::move(item));
}

}  // namespace

json itemState(const schema::Annotation& annotation, const schema::Item& item, bool withLinks) {
    json state{{"level", item.level}, {"id", item.localId}};
    if (item.sampleStart) state["start"] = *item.sampleStart;
    if (item.sampleDur) state["dur"] = *item.sampleDur;
    if (item.samplePoint) state["point"] = *item.samplePoint;
    if (item.confidence) state["confidence"] = *item.confidence;
    json labels = json::object();
    for (const auto& l : item.labels) labels[l.attribute] = l.value;
    state["labels"] = labels;
    if (withLinks) {
        std::set<LinkKey> links;
        for (const schema::Link& l : annotation.links) {
            if (touches(l, item.localId)) links.emplace(l.fromId, l.toId, l.label);
        }
        json out = json::array();
        for (const auto& [from, to, label] : links) out.push_back(json::array({from, to, label}));
        state["links"] = out;
    }
    return state;
}

json absentState(const std::string& level, std::int64_t localId) {
    return {{"level", level}, {"id", localId}, {"absent", true}};
}

void replayStates(schema::Annotation& a,
                  const json& expected,
                  const json& target,
                  const std::string& where) {
    for (const json& state : expected) {
        const std::string level = state["level"];
        const std::int64_t id = state["id"];
        const auto it = find(a, level, id);
        const bool absent = state.value("absent", false);
        if (absent && it == a.items.end()) continue;
        if (it == a.items.end())
            throw Error(ErrorKind::kNotFound, where,
                        fmt::format("no item {} on level {}", id, level));
        const json now = absent ? json() : itemState(a, *it, state.contains("links"));
        if (absent || now != state) {
            throw Error(
                ErrorKind::kConflict, where,
                fmt::format("item {} on level {} has changed since this edit (now {}, expected {})",
                            id, level, absent ? "present" : now.dump(), state.dump()));
        }
    }
    // Links go after the items, whose removal drops theirs, so that the ends of every link exist.
    std::set<LinkKey> links;
    for (const json& state : target) {
        const std::string level = state["level"];
        const std::int64_t id = state["id"];
        auto it = find(a, level, id);
        if (state.value("absent", false) || state.contains("links")) {
            std::erase_if(a.links, [&](const schema::Link& l) { return touches(l, id); });
        }
        if (state.value("absent", false)) {
            if (it != a.items.end()) a.items.erase(it);
            continue;
        }
        if (it == a.items.end()) {
            schema::Item item;
            item.localId = id;
            item.level = level;
            setState(item, state);
            insertByTime(a, std::move(item));
        } else {
            setState(*it, state);
        }
        for (const json& l : state.value("links", json::array())) links.emplace(l[0], l[1], l[2]);
    }
    for (const auto& [from, to, label] : links) a.links.push_back({from, to, label});
}

}  // namespace prosodb::db::internal
