// db/annotation_editor.cpp: edits as before/after item states, replayed and written whole.
#include "db/annotation_editor.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "db/corpus.h"
#include "db/edit_log.h"
#include "db/hierarchy_store.h"
#include "db/internal/edit_state.h"
#include "db/schema_editor.h"
#include "db/session_store.h"
#include "db/track_editor.h"
#include "db/transaction.h"
#include "schema/error.h"

namespace prosodb::db {

using internal::absentState;
using internal::itemState;
using nlohmann::json;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

namespace {

// The smallest segment an edit may leave: two samples, so that it has a duration at all.
constexpr std::int64_t kMinSampleDur = 1;

std::string bundleName(Corpus& corpus, RowId bundleId) {
    const schema::Bundle b = corpus.sessions().bundle(bundleId);
    return fmt::format("{}/{}", b.sessionName, b.name);
}

std::string itemWhere(Corpus& corpus,
                      RowId bundleId,
                      const std::string& level,
                      std::int64_t localId) {
    return fmt::format("{}: {} item {}", bundleName(corpus, bundleId), level, localId);
}

schema::Item* findItem(schema::Annotation& a,
                       const std::string& level,
                       std::int64_t localId,
                       const std::string& where) {
    auto it = std::find_if(a.items.begin(), a.items.end(), [&](const schema::Item& i) {
        return i.level == level && i.localId == localId;
    });
    if (it == a.items.end()) {
        throw Error(ErrorKind::kNotFound, where,
                    fmt::format("no item {} on level {}", localId, level));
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

// The level's definition, refused unless it has the given type (what `edit` says it needs).
schema::LevelDef levelOfType(Corpus& corpus,
                             const std::string& level,
                             schema::LevelType type,
                             const std::string& edit,
                             const std::string& where) {
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    const schema::LevelDef* found = def.findLevel(level);
    if (!found) throw Error(ErrorKind::kNotFound, where, fmt::format("no level {}", level));
    if (found->type != type) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{} only on {} levels; {} is {}", edit, schema::levelTypeName(type),
                                level, schema::levelTypeName(found->type)));
    }
    return *found;
}

const schema::Item* itemById(const schema::Annotation& a, std::int64_t localId) {
    auto it = std::find_if(a.items.begin(), a.items.end(),
                           [&](const schema::Item& i) { return i.localId == localId; });
    return it == a.items.end() ? nullptr : &*it;
}

// The items on `relative` linked to `localId`: its parents (up) or children (down).
std::vector<std::int64_t> linked(const schema::Annotation& a,
                                 std::int64_t localId,
                                 const std::string& relative,
                                 bool up) {
    std::vector<std::int64_t> out;
    for (const schema::Link& l : a.links) {
        if ((up ? l.toId : l.fromId) != localId) continue;
        const std::int64_t other = up ? l.fromId : l.toId;
        if (const schema::Item* i = itemById(a, other); i && i->level == relative)
            out.push_back(other);
    }
    return out;
}

std::int64_t nextLocalId(const schema::Annotation& a) {
    std::int64_t id = 0;
    for (const auto& i : a.items) id = std::max(id, i.localId);
    return id + 1;
}

void relink(schema::Annotation& a,
            std::int64_t from,
            std::int64_t to,
            std::int64_t newFrom,
            std::int64_t newTo) {
    for (schema::Link& l : a.links) {
        if (l.fromId == from && l.toId == to) {
            l.fromId = newFrom;
            l.toId = newTo;
        }
    }
}

// The first and last sample an item spans, if it has a time.
std::optional<std::pair<std::int64_t, std::int64_t>> spanOf(const schema::Item& i) {
    if (i.sampleStart && i.sampleDur)
        return std::pair(*i.sampleStart, *i.sampleStart + *i.sampleDur);
    if (i.samplePoint) return std::pair(*i.samplePoint, *i.samplePoint);
    if (i.derivedStart && i.derivedEnd) return std::pair(*i.derivedStart, *i.derivedEnd);
    return std::nullopt;
}

json statesOf(const schema::Annotation& a,
              const std::vector<const schema::Item*>& items,
              bool withLinks) {
    json out = json::array();
    for (const auto* i : items) out.push_back(itemState(a, *i, withLinks));
    return out;
}

}  // namespace

AnnotationEditor::AnnotationEditor(Corpus& corpus, std::string user)
    : m_corpus(corpus), m_user(std::move(user)) {
    if (m_user.empty())
        throw Error(ErrorKind::kInvalidArgument, "edit", "an edit needs a user name");
}

RowId AnnotationEditor::moveBoundary(RowId bundleId,
                                     const std::string& level,
                                     std::int64_t localId,
                                     BoundarySide side,
                                     std::int64_t sample) {
    const std::string where = itemWhere(m_corpus, bundleId, level, localId);
    levelOfType(m_corpus, level, schema::LevelType::kSegment, "boundaries move", where);
    Transaction t = m_corpus.transaction();
    schema::Annotation a = m_corpus.hierarchy().readAnnotation(bundleId);
    std::vector<schema::Item*> items = levelItems(a, level);
    auto it =
        std::find_if(items.begin(), items.end(), [&](auto* i) { return i->localId == localId; });
    if (it == items.end())
        throw Error(ErrorKind::kNotFound, where,
                    fmt::format("no item {} on level {}", localId, level));
    schema::Item* left =
        side == BoundarySide::kEnd ? *it : (it == items.begin() ? nullptr : *(it - 1));
    schema::Item* right =
        side == BoundarySide::kStart ? *it : (it + 1 == items.end() ? nullptr : *(it + 1));
    const std::int64_t oldBoundary = side == BoundarySide::kEnd
                                         ? *left->sampleStart + *left->sampleDur + 1
                                         : *right->sampleStart;
    // A neighbour moves along only when the two share the boundary.
    if (side == BoundarySide::kEnd && right && *right->sampleStart != oldBoundary) right = nullptr;
    if (side == BoundarySide::kStart && left &&
        *left->sampleStart + *left->sampleDur + 1 != oldBoundary)
        left = nullptr;

    std::vector<const schema::Item*> touched;
    if (left) touched.push_back(left);
    if (right) touched.push_back(right);
    const json before = statesOf(a, touched, false);
    if (left) {
        const std::int64_t dur = sample - 1 - *left->sampleStart;
        if (dur < kMinSampleDur) {
            throw Error(
                ErrorKind::kInvalidArgument, where,
                fmt::format(
                    "a boundary at sample {} would cross or empty item {} (it starts at sample {}; "
                    "a segment keeps at least {} samples)",
                    sample, left->localId, *left->sampleStart, kMinSampleDur + 1));
        }
        left->sampleDur = dur;
    }
    if (right) {
        const std::int64_t end = *right->sampleStart + *right->sampleDur;
        if (end - sample < kMinSampleDur) {
            throw Error(
                ErrorKind::kInvalidArgument, where,
                fmt::format(
                    "a boundary at sample {} would cross or empty item {} (it ends at sample {}; "
                    "a segment keeps at least {} samples)",
                    sample, right->localId, end, kMinSampleDur + 1));
        }
        right->sampleStart = sample;
        right->sampleDur = end - sample;
        // A boundary a person placed is checked: it leaves the aligner's review list.
        right->confidence.reset();
    }
    const RowId id =
        apply(bundleId, "move-boundary", before.dump(), statesOf(a, touched, false).dump(), where);
    t.commit();
    return id;
}

RowId AnnotationEditor::moveEvent(RowId bundleId,
                                  const std::string& level,
                                  std::int64_t localId,
                                  std::int64_t samplePoint) {
    const std::string where = itemWhere(m_corpus, bundleId, level, localId);
    levelOfType(m_corpus, level, schema::LevelType::kEvent, "events move", where);
    Transaction t = m_corpus.transaction();
    schema::Annotation a = m_corpus.hierarchy().readAnnotation(bundleId);
    schema::Item* item = findItem(a, level, localId, where);
    const json before = statesOf(a, {item}, false);
    item->samplePoint = samplePoint;
    item->confidence.reset();
    const RowId id =
        apply(bundleId, "move-event", before.dump(), statesOf(a, {item}, false).dump(), where);
    t.commit();
    return id;
}

RowId AnnotationEditor::setLabel(RowId bundleId,
                                 const std::string& level,
                                 std::int64_t localId,
                                 const std::string& attribute,
                                 const std::string& value) {
    const std::string where = itemWhere(m_corpus, bundleId, level, localId);
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    const schema::LevelDef* levelDef = def.findLevel(level);
    if (!levelDef) throw Error(ErrorKind::kNotFound, where, fmt::format("no level {}", level));
    const std::string name = attribute.empty() ? level : attribute;
    if (std::none_of(levelDef->attributes.begin(), levelDef->attributes.end(),
                     [&](const auto& x) { return x.name == name; })) {
        throw Error(ErrorKind::kNotFound, where,
                    fmt::format("level {} has no attribute {}", level, name));
    }
    Transaction t = m_corpus.transaction();
    schema::Annotation a = m_corpus.hierarchy().readAnnotation(bundleId);
    schema::Item* item = findItem(a, level, localId, where);
    const json before = statesOf(a, {item}, false);
    auto label = std::find_if(item->labels.begin(), item->labels.end(),
                              [&](const auto& l) { return l.attribute == name; });
    if (label == item->labels.end()) {
        item->labels.push_back({name, value});
    } else {
        label->value = value;
    }
    const RowId id =
        apply(bundleId, "set-label", before.dump(), statesOf(a, {item}, false).dump(), where);
    t.commit();
    return id;
}

NewItem AnnotationEditor::splitSegment(RowId bundleId,
                                       const std::string& level,
                                       std::int64_t localId,
                                       std::int64_t sample,
                                       const std::string& label) {
    const std::string where = itemWhere(m_corpus, bundleId, level, localId);
    levelOfType(m_corpus, level, schema::LevelType::kSegment, "segments split", where);
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    Transaction t = m_corpus.transaction();
    schema::Annotation a = m_corpus.hierarchy().readAnnotation(bundleId);
    schema::Item* item = findItem(a, level, localId, where);
    const std::int64_t start = *item->sampleStart;
    const std::int64_t end = start + *item->sampleDur;
    if (sample - 1 - start < kMinSampleDur || end - sample < kMinSampleDur) {
        throw Error(
            ErrorKind::kInvalidArgument, where,
            fmt::format(
                "a split at sample {} would leave a part shorter than {} samples (the item spans "
                "samples {} to {})",
                sample, kMinSampleDur + 1, start, end));
    }
    schema::Item added;
    added.localId = nextLocalId(a);
    added.level = level;
    added.sampleStart = sample;
    added.sampleDur = end - sample;
    added.labels.push_back({level, label});
    const json before = json::array({itemState(a, *item, true), absentState(level, added.localId)});
    item->sampleDur = sample - 1 - start;
    for (const schema::LinkDef& link : def.links) {
        if (link.subLevel == level) {
            for (std::int64_t parent : linked(a, localId, link.superLevel, true)) {
                if (link.type == schema::LinkType::kOneToOne) {
                    throw Error(
                        ErrorKind::kInvalidArgument, where,
                        fmt::format(
                            "{} is linked ONE_TO_ONE below {}: a split would give {} item {} a "
                            "second child",
                            level, link.superLevel, link.superLevel, parent));
                }
                a.links.push_back({parent, added.localId, ""});
            }
        }
        if (link.superLevel == level) {
            for (std::int64_t child : linked(a, localId, link.subLevel, false)) {
                const auto span = spanOf(*itemById(a, child));
                if (span && span->first >= sample) relink(a, localId, child, added.localId, child);
            }
        }
    }
    a.items.push_back(added);
    const json after = json::array({itemState(a, *findItem(a, level, localId, where), true),
                                    itemState(a, a.items.back(), true)});
    const RowId id = apply(bundleId, "split", before.dump(), after.dump(), where);
    t.commit();
    return {id, added.localId};
}

RowId AnnotationEditor::mergeSegments(RowId bundleId,
                                      const std::string& level,
                                      std::int64_t localId,
                                      const std::optional<std::string>& label) {
    const std::string where = itemWhere(m_corpus, bundleId, level, localId);
    levelOfType(m_corpus, level, schema::LevelType::kSegment, "segments merge", where);
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    Transaction t = m_corpus.transaction();
    schema::Annotation a = m_corpus.hierarchy().readAnnotation(bundleId);
    std::vector<schema::Item*> items = levelItems(a, level);
    auto it =
        std::find_if(items.begin(), items.end(), [&](auto* i) { return i->localId == localId; });
    if (it == items.end())
        throw Error(ErrorKind::kNotFound, where,
                    fmt::format("no item {} on level {}", localId, level));
    schema::Item* left = *it;
    schema::Item* right = it + 1 == items.end() ? nullptr : *(it + 1);
    const std::int64_t leftEnd = *left->sampleStart + *left->sampleDur;
    if (!right || *right->sampleStart != leftEnd + 1) {
        throw Error(
            ErrorKind::kInvalidArgument, where,
            fmt::format(
                "no segment follows item {} without a gap (it ends at sample {}), so there is no "
                "boundary to delete",
                localId, leftEnd));
    }
    const json before = statesOf(a, {left, right}, true);
    const std::int64_t rightId = right->localId;
    for (const schema::LinkDef& link : def.links) {
        if (link.subLevel == level) {
            const auto mine = linked(a, localId, link.superLevel, true);
            for (std::int64_t parent : linked(a, rightId, link.superLevel, true)) {
                if (std::find(mine.begin(), mine.end(), parent) != mine.end()) continue;
                if (link.type != schema::LinkType::kManyToMany && !mine.empty()) {
                    throw Error(
                        ErrorKind::kInvalidArgument, where,
                        fmt::format("item {} belongs to {} item {} and item {} to {} item {}; a {} "
                                    "link allows "
                                    "one parent",
                                    localId, link.superLevel, mine.front(), rightId,
                                    link.superLevel, parent, schema::linkTypeName(link.type)));
                }
                a.links.push_back({parent, localId, ""});
            }
        }
        if (link.superLevel == level) {
            for (std::int64_t child : linked(a, rightId, link.subLevel, false))
                a.links.push_back({localId, child, ""});
        }
    }
    const std::string* leftLabel = left->label(level);
    const std::string* rightLabel = right->label(level);
    const std::string merged =
        label ? *label : (leftLabel ? *leftLabel : "") + (rightLabel ? *rightLabel : "");
    left->sampleDur = *right->sampleStart + *right->sampleDur - *left->sampleStart;
    auto own = std::find_if(left->labels.begin(), left->labels.end(),
                            [&](const auto& l) { return l.attribute == level; });
    if (own == left->labels.end()) {
        left->labels.push_back({level, merged});
    } else {
        own->value = merged;
    }
    std::erase_if(a.links,
                  [&](const schema::Link& l) { return l.fromId == rightId || l.toId == rightId; });
    const json after = json::array({itemState(a, *left, true), absentState(level, rightId)});
    const RowId id = apply(bundleId, "merge", before.dump(), after.dump(), where);
    t.commit();
    return id;
}

NewItem AnnotationEditor::addEvent(RowId bundleId,
                                   const std::string& level,
                                   std::int64_t samplePoint,
                                   const std::string& label) {
    const std::string where =
        fmt::format("{}: {} at sample {}", bundleName(m_corpus, bundleId), level, samplePoint);
    levelOfType(m_corpus, level, schema::LevelType::kEvent, "events are added", where);
    const schema::HierarchyDef def = m_corpus.hierarchy().definitions();
    Transaction t = m_corpus.transaction();
    schema::Annotation a = m_corpus.hierarchy().readAnnotation(bundleId);
    schema::Item added;
    added.localId = nextLocalId(a);
    added.level = level;
    added.samplePoint = samplePoint;
    added.labels.push_back({level, label});
    const json before = json::array({absentState(level, added.localId)});
    for (const schema::LinkDef& link : def.links) {
        if (link.subLevel != level) continue;
        auto parent = std::find_if(a.items.begin(), a.items.end(), [&](const schema::Item& i) {
            const auto span = spanOf(i);
            return i.level == link.superLevel && span && span->first <= samplePoint &&
                   samplePoint <= span->second;
        });
        if (parent != a.items.end()) a.links.push_back({parent->localId, added.localId, ""});
    }
    a.items.push_back(added);
    const json after = json::array({itemState(a, a.items.back(), true)});
    const RowId id = apply(bundleId, "add-event", before.dump(), after.dump(), where);
    t.commit();
    return {id, added.localId};
}

RowId AnnotationEditor::deleteEvent(RowId bundleId,
                                    const std::string& level,
                                    std::int64_t localId) {
    const std::string where = itemWhere(m_corpus, bundleId, level, localId);
    levelOfType(m_corpus, level, schema::LevelType::kEvent, "events are deleted", where);
    Transaction t = m_corpus.transaction();
    schema::Annotation a = m_corpus.hierarchy().readAnnotation(bundleId);
    const schema::Item* item = findItem(a, level, localId, where);
    const auto children = std::count_if(a.links.begin(), a.links.end(),
                                        [&](const auto& l) { return l.fromId == localId; });
    if (children > 0) {
        throw Error(
            ErrorKind::kInvalidArgument, where,
            fmt::format("the event dominates {} item(s); deleting it would orphan them", children));
    }
    const json before = statesOf(a, {item}, true);
    const json after = json::array({absentState(level, localId)});
    const RowId id = apply(bundleId, "delete-event", before.dump(), after.dump(), where);
    t.commit();
    return id;
}

std::optional<schema::EditRecord> AnnotationEditor::undo() {
    Transaction t = m_corpus.transaction();
    const auto it = m_corpus.editLog().newestDone();
    if (!it) return std::nullopt;
    const std::string where = fmt::format("edit {} ({})", it->id, it->operation);
    if (SchemaEditor::isSchemaOperation(it->operation)) {
        SchemaEditor(m_corpus, m_user).replay(*it, true);
    } else {
        if (!it->bundleId) throw Error(ErrorKind::kConflict, where, "the edit names no bundle");
        // A track edit's versions stay stored: flipping the entry's state switches between them.
        if (isTrackEdit(*it))
            checkTrackReplay(m_corpus, *it, true, where);
        else
            replay(*it->bundleId, it->after, it->before, where);
    }
    m_corpus.editLog().setUndone(it->id, true);
    t.commit();
    schema::EditRecord out = *it;
    out.undone = true;
    return out;
}

std::optional<schema::EditRecord> AnnotationEditor::redo() {
    Transaction t = m_corpus.transaction();
    const auto it = m_corpus.editLog().oldestUndone();
    if (!it) return std::nullopt;
    const std::string where = fmt::format("edit {} ({})", it->id, it->operation);
    if (SchemaEditor::isSchemaOperation(it->operation)) {
        SchemaEditor(m_corpus, m_user).replay(*it, false);
    } else {
        if (!it->bundleId) throw Error(ErrorKind::kConflict, where, "the edit names no bundle");
        // A track edit's versions stay stored: flipping the entry's state switches between them.
        if (isTrackEdit(*it))
            checkTrackReplay(m_corpus, *it, false, where);
        else
            replay(*it->bundleId, it->before, it->after, where);
    }
    m_corpus.editLog().setUndone(it->id, false);
    t.commit();
    schema::EditRecord out = *it;
    out.undone = false;
    return out;
}

void AnnotationEditor::replay(RowId bundleId,
                              const std::string& expected,
                              const std::string& target,
                              const std::string& where) {
    schema::Annotation a = m_corpus.hierarchy().readAnnotation(bundleId);
    const json from = json::parse(expected);
    const json to = json::parse(target);
    internal::replayStates(a, from, to, where);
    // Moves and relabellings keep every item and link: only their rows need writing.
    bool inPlace = true;
    std::vector<std::int64_t> changed;
    for (const json* states : {&from, &to}) {
        for (const json& state : *states) {
            inPlace = inPlace && !state.contains("absent") && !state.contains("links");
            changed.push_back(state["id"].get<std::int64_t>());
        }
    }
    try {
        if (inPlace) {
            m_corpus.hierarchy().updateItems(bundleId, a, changed);
        } else {
            m_corpus.hierarchy().writeAnnotation(bundleId, a);
        }
    } catch (const Error& e) {
        throw e.within(where);
    }
}

RowId AnnotationEditor::apply(RowId bundleId,
                              const std::string& operation,
                              const std::string& before,
                              const std::string& after,
                              const std::string& where) {
    replay(bundleId, before, after, where);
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
