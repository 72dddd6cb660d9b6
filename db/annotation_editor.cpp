// db/annotation_editor.cpp: edits as before/after item states, applied through writeAnnotation.
#include "db/annotation_editor.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

#include "db/corpus.h"
#include "db/edit_log.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "schema/error.h"

namespace prosodb::db {

using nlohmann::json;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

namespace {

// The smallest segment an edit may leave: two samples, so that it has a duration at all.
constexpr std::int64_t kMinSampleDur = 1;
constexpr std::size_t kAllEntries = std::numeric_limits<std::int64_t>::max();

json itemState(const schema::Item& item) {
    json state{{"level", item.level}, {"id", item.localId}};
    if (item.sampleStart) state["start"] = *item.sampleStart;
    if (item.sampleDur) state["dur"] = *item.sampleDur;
    if (item.samplePoint) state["point"] = *item.samplePoint;
    json labels = json::object();
    for (const auto& l : item.labels) labels[l.attribute] = l.value;
    state["labels"] = labels;
    return state;
}

void setState(schema::Item& item, const json& state) {
    item.sampleStart = state.contains("start") ? std::optional(state["start"].get<std::int64_t>()) : std::nullopt;
    item.sampleDur = state.contains("dur") ? std::optional(state["dur"].get<std::int64_t>()) : std::nullopt;
    item.samplePoint = state.contains("point") ? std::optional(state["point"].get<std::int64_t>()) : std::nullopt;
    item.labels.clear();
    for (const auto& [attribute, value] : state["labels"].items()) {
        item.labels.push_back({attribute, value.get<std::string>()});
    }
}

std::string bundleName(Corpus& corpus, RowId bundleId) {
    const schema::Bundle b = corpus.sessions().bundle(bundleId);
    return fmt::format("{}/{}", b.sessionName, b.name);
}

schema::Item* findItem(schema::Annotation& a, const std::string& level, std::int64_t localId,
                       const std::string& where) {
    auto it = std::find_if(a.items.begin(), a.items.end(),
                           [&](const schema::Item& i) { return i.level == level && i.localId == localId; });
    if (it == a.items.end()) {
        throw Error(ErrorKind::kNotFound, where, fmt::format("no item {} on level {}", localId, level));
    }
    return &*it;
}

// The items of `level` in sequence order, as pointers into the annotation.
std::vector<schema::Item*> levelItems(schema::Annotation& a, const std::string& level) {
    std::vector<schema::Item*> out;
    for (auto& i : a.items) {
        if (i.level == level) out.push_back(&i);
    }
    std::sort(out.begin(), out.end(), [](auto* x, auto* y) { return x->seqIdx < y->seqIdx; });
    return out;
}

schema::LevelDef levelDef(Corpus& corpus, const std::string& level, const std::string& where) {
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    auto it = std::find_if(def.levels.begin(), def.levels.end(), [&](const auto& l) { return l.name == level; });
    if (it == def.levels.end()) {
        throw Error(ErrorKind::kNotFound, where, fmt::format("no level {}", level));
    }
    return *it;
}

// Checks that each item of `expected` is in that state now, then sets the states of `target`
// and writes the annotation back (which validates it whole).
void applyStates(Corpus& corpus, RowId bundleId, const json& expected, const json& target, const std::string& where) {
    schema::Annotation a = corpus.hierarchy().readAnnotation(bundleId);
    for (const auto& state : expected) {
        schema::Item* item = findItem(a, state["level"], state["id"], where);
        if (itemState(*item) != state) {
            throw Error(ErrorKind::kConflict, where,
                        fmt::format("item {} on level {} has changed since this edit (now {}, expected {})",
                                    item->localId, item->level, itemState(*item).dump(), state.dump()));
        }
    }
    for (const auto& state : target) {
        setState(*findItem(a, state["level"], state["id"], where), state);
    }
    try {
        corpus.hierarchy().writeAnnotation(bundleId, a);
    } catch (const Error& e) {
        throw e.within(where);
    }
}

json statesOf(const std::vector<schema::Item*>& items) {
    json out = json::array();
    for (const auto* i : items) out.push_back(itemState(*i));
    return out;
}

}  // namespace

AnnotationEditor::AnnotationEditor(Corpus& corpus, std::string user) : m_corpus(corpus), m_user(std::move(user)) {
    if (m_user.empty()) throw Error(ErrorKind::kInvalidArgument, "edit", "an edit needs a user name");
}

RowId AnnotationEditor::moveBoundary(RowId bundleId, const std::string& level, std::int64_t localId,
                                     BoundarySide side, std::int64_t sample) {
    const std::string where = fmt::format("{}: {} item {}", bundleName(m_corpus, bundleId), level, localId);
    if (levelDef(m_corpus, level, where).type != schema::LevelType::kSegment) {
        throw Error(ErrorKind::kInvalidArgument, where, "boundaries move only on SEGMENT levels");
    }
    Transaction t = m_corpus.transaction();
    schema::Annotation a = m_corpus.hierarchy().readAnnotation(bundleId);
    std::vector<schema::Item*> items = levelItems(a, level);
    auto it = std::find_if(items.begin(), items.end(), [&](auto* i) { return i->localId == localId; });
    if (it == items.end()) throw Error(ErrorKind::kNotFound, where, fmt::format("no item {} on level {}", localId, level));
    schema::Item* left = side == BoundarySide::kEnd ? *it : (it == items.begin() ? nullptr : *(it - 1));
    schema::Item* right = side == BoundarySide::kStart ? *it : (it + 1 == items.end() ? nullptr : *(it + 1));
    const std::int64_t oldBoundary = side == BoundarySide::kEnd ? *left->sampleStart + *left->sampleDur + 1
                                                                : *right->sampleStart;
    // A neighbour moves along only when the two share the boundary.
    if (side == BoundarySide::kEnd && right && *right->sampleStart != oldBoundary) right = nullptr;
    if (side == BoundarySide::kStart && left && *left->sampleStart + *left->sampleDur + 1 != oldBoundary) left = nullptr;

    std::vector<schema::Item*> touched;
    if (left) touched.push_back(left);
    if (right) touched.push_back(right);
    const json before = statesOf(touched);
    if (left) {
        const std::int64_t dur = sample - 1 - *left->sampleStart;
        if (dur < kMinSampleDur) {
            throw Error(ErrorKind::kInvalidArgument, where,
                        fmt::format("a boundary at sample {} would cross or empty item {} (it starts at sample {}; "
                                    "a segment keeps at least {} samples)",
                                    sample, left->localId, *left->sampleStart, kMinSampleDur + 1));
        }
        left->sampleDur = dur;
    }
    if (right) {
        const std::int64_t end = *right->sampleStart + *right->sampleDur;
        if (end - sample < kMinSampleDur) {
            throw Error(ErrorKind::kInvalidArgument, where,
                        fmt::format("a boundary at sample {} would cross or empty item {} (it ends at sample {}; "
                                    "a segment keeps at least {} samples)",
                                    sample, right->localId, end, kMinSampleDur + 1));
        }
        right->sampleStart = sample;
        right->sampleDur = end - sample;
    }
    const json after = statesOf(touched);
    applyStates(m_corpus, bundleId, before, after, where);
    const RowId id = record(bundleId, "move-boundary", before.dump(), after.dump());
    t.commit();
    return id;
}

RowId AnnotationEditor::moveEvent(RowId bundleId, const std::string& level, std::int64_t localId,
                                  std::int64_t samplePoint) {
    const std::string where = fmt::format("{}: {} item {}", bundleName(m_corpus, bundleId), level, localId);
    if (levelDef(m_corpus, level, where).type != schema::LevelType::kEvent) {
        throw Error(ErrorKind::kInvalidArgument, where, "events move only on EVENT levels");
    }
    Transaction t = m_corpus.transaction();
    schema::Annotation a = m_corpus.hierarchy().readAnnotation(bundleId);
    schema::Item* item = findItem(a, level, localId, where);
    const json before = statesOf({item});
    item->samplePoint = samplePoint;
    const json after = statesOf({item});
    applyStates(m_corpus, bundleId, before, after, where);
    const RowId id = record(bundleId, "move-event", before.dump(), after.dump());
    t.commit();
    return id;
}

RowId AnnotationEditor::setLabel(RowId bundleId, const std::string& level, std::int64_t localId,
                                 const std::string& attribute, const std::string& value) {
    const std::string where = fmt::format("{}: {} item {}", bundleName(m_corpus, bundleId), level, localId);
    const schema::LevelDef def = levelDef(m_corpus, level, where);
    const std::string name = attribute.empty() ? level : attribute;
    if (std::none_of(def.attributes.begin(), def.attributes.end(), [&](const auto& x) { return x.name == name; })) {
        throw Error(ErrorKind::kNotFound, where, fmt::format("level {} has no attribute {}", level, name));
    }
    Transaction t = m_corpus.transaction();
    schema::Annotation a = m_corpus.hierarchy().readAnnotation(bundleId);
    schema::Item* item = findItem(a, level, localId, where);
    const json before = statesOf({item});
    auto label = std::find_if(item->labels.begin(), item->labels.end(), [&](const auto& l) { return l.attribute == name; });
    if (label == item->labels.end()) {
        item->labels.push_back({name, value});
    } else {
        label->value = value;
    }
    const json after = statesOf({item});
    applyStates(m_corpus, bundleId, before, after, where);
    const RowId id = record(bundleId, "set-label", before.dump(), after.dump());
    t.commit();
    return id;
}

std::optional<schema::EditRecord> AnnotationEditor::undo() {
    Transaction t = m_corpus.transaction();
    const auto entries = m_corpus.editLog().entries(std::nullopt, kAllEntries);
    auto it = std::find_if(entries.rbegin(), entries.rend(), [](const auto& e) { return !e.undone; });
    if (it == entries.rend()) return std::nullopt;
    const std::string where = fmt::format("edit {} ({})", it->id, it->operation);
    if (!it->bundleId) throw Error(ErrorKind::kConflict, where, "the edit names no bundle");
    applyStates(m_corpus, *it->bundleId, json::parse(it->after), json::parse(it->before), where);
    m_corpus.editLog().setUndone(it->id, true);
    t.commit();
    schema::EditRecord out = *it;
    out.undone = true;
    return out;
}

std::optional<schema::EditRecord> AnnotationEditor::redo() {
    Transaction t = m_corpus.transaction();
    const auto entries = m_corpus.editLog().entries(std::nullopt, kAllEntries);
    auto it = std::find_if(entries.begin(), entries.end(), [](const auto& e) { return e.undone; });
    if (it == entries.end()) return std::nullopt;
    const std::string where = fmt::format("edit {} ({})", it->id, it->operation);
    if (!it->bundleId) throw Error(ErrorKind::kConflict, where, "the edit names no bundle");
    applyStates(m_corpus, *it->bundleId, json::parse(it->before), json::parse(it->after), where);
    m_corpus.editLog().setUndone(it->id, false);
    t.commit();
    schema::EditRecord out = *it;
    out.undone = false;
    return out;
}

RowId AnnotationEditor::record(RowId bundleId, const std::string& operation, const std::string& before,
                               const std::string& after) {
    m_corpus.editLog().discardUndone();
    schema::EditRecord r;
    r.user = m_user;
    r.bundleId = bundleId;
    r.operation = operation;
    r.before = before;
    r.after = after;
    return m_corpus.editLog().append(r);
}

}  // namespace prosodb::db
