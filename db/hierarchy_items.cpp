// db/hierarchy_items.cpp: HierarchyStore's items, labels and links, with the closure and
// derived times rebuilt inside the same transaction as every write.
#include <algorithm>
#include <unordered_map>

#include <fmt/format.h>

#include "db/hierarchy_store.h"
#include "db/internal/annotation_validator.h"
#include "db/internal/derived_hierarchy.h"
#include "db/internal/sqlite.h"
#include "schema/error.h"

namespace prosodb::db {

using internal::Statement;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

namespace {

struct BundleRef {
    std::string where;  // "c.prosodb: bundle 0000/msajc003"
    std::int64_t samples = 0;
};

BundleRef bundleRef(internal::Database& db, RowId bundleId) {
    Statement q(db,
                "SELECT s.name, b.name, b.samples FROM bundle b JOIN session s ON s.id = b.session_id "
                "WHERE b.id = ?");
    if (!q.bind(1, bundleId).step()) {
        throw Error(ErrorKind::kNotFound, db.label(), fmt::format("no bundle with id {}", bundleId));
    }
    return {fmt::format("{}: bundle {}/{}", db.label(), q.text(0), q.text(1)), q.int64(2)};
}

// Reads items of a query whose columns are: id, local_id, level name, seq_idx, sample_start,
// sample_dur, sample_point, derived_start, derived_end; labels are added by the caller.
schema::Item readItem(const Statement& q) {
    schema::Item item;
    item.id = q.int64(0);
    item.localId = q.int64(1);
    item.level = q.text(2);
    item.seqIdx = q.int64(3);
    item.sampleStart = q.optInt64(4);
    item.sampleDur = q.optInt64(5);
    item.samplePoint = q.optInt64(6);
    item.derivedStart = q.optInt64(7);
    item.derivedEnd = q.optInt64(8);
    return item;
}

constexpr const char* kItemColumns =
    "SELECT i.id, i.local_id, l.name, i.seq_idx, i.sample_start, i.sample_dur, i.sample_point, "
    "i.derived_start, i.derived_end FROM item i JOIN level_def l ON l.id = i.level_id ";

void attachLabels(internal::Database& db, RowId bundleId, std::vector<schema::Item>& items) {
    std::unordered_map<RowId, schema::Item*> byRow;
    for (schema::Item& item : items) byRow[item.id] = &item;
    Statement q(db,
                "SELECT lb.item_id, a.name, lb.value FROM label lb "
                "JOIN item i ON i.id = lb.item_id JOIN attribute_def a ON a.id = lb.attribute_id "
                "WHERE i.bundle_id = ? ORDER BY lb.item_id, a.position");
    q.bind(1, bundleId);
    while (q.step()) {
        auto it = byRow.find(q.int64(0));
        if (it != byRow.end()) it->second->labels.push_back({q.text(1), q.text(2)});
    }
}

}  // namespace

void HierarchyStore::writeAnnotation(RowId bundleId, const schema::Annotation& annotation) {
    const BundleRef bundle = bundleRef(m_db, bundleId);
    const schema::HierarchyDef& def = cachedDefinitions();
    internal::validateAnnotation(def, annotation, bundle.samples, bundle.where);
    const internal::DerivedHierarchy derived = internal::deriveHierarchy(def, annotation);

    internal::Scope scope(m_db);
    Statement clear(m_db, "DELETE FROM item WHERE bundle_id = ?");
    clear.bind(1, bundleId).run();

    std::unordered_map<std::string, RowId> levelIds;
    std::unordered_map<std::string, RowId> attributeIds;  // "level\x1fattribute"
    Statement levels(m_db, "SELECT l.id, l.name, a.id, a.name FROM level_def l JOIN attribute_def a ON a.level_id = l.id");
    while (levels.step()) {
        levelIds[levels.text(1)] = levels.int64(0);
        attributeIds[levels.text(1) + '\x1f' + levels.text(3)] = levels.int64(2);
    }

    Statement insertItem(m_db,
                         "INSERT INTO item (bundle_id, level_id, local_id, seq_idx, sample_start, "
                         "sample_dur, sample_point, derived_start, derived_end) "
                         "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
    Statement insertLabel(m_db, "INSERT INTO label (item_id, attribute_id, value) VALUES (?, ?, ?)");
    std::unordered_map<std::string, std::int64_t> nextSeq;
    std::unordered_map<std::int64_t, RowId> rowOf;
    rowOf.reserve(annotation.items.size());
    for (const schema::Item& item : annotation.items) {
        insertItem.bind(1, bundleId)
            .bind(2, levelIds.at(item.level))
            .bind(3, item.localId)
            .bind(4, nextSeq[item.level]++)
            .bind(5, item.sampleStart)
            .bind(6, item.sampleDur)
            .bind(7, item.samplePoint);
        if (auto t = derived.times.find(item.localId); t != derived.times.end()) {
            insertItem.bind(8, t->second.first).bind(9, t->second.second);
        }
        insertItem.run();
        const RowId row = sqlite3_last_insert_rowid(m_db.handle());
        rowOf[item.localId] = row;
        for (const schema::Label& label : item.labels) {
            insertLabel.bind(1, row)
                .bind(2, attributeIds.at(item.level + '\x1f' + label.attribute))
                .bind(3, label.value)
                .run();
        }
    }
    Statement insertLink(m_db, "INSERT INTO link (from_id, to_id, label) VALUES (?, ?, ?)");
    for (const schema::Link& link : annotation.links) {
        insertLink.bind(1, rowOf.at(link.fromId)).bind(2, rowOf.at(link.toId));
        if (link.label.empty()) {
            insertLink.bindNull(3);
        } else {
            insertLink.bind(3, link.label);
        }
        insertLink.run();
    }
    Statement insertDominance(m_db, "INSERT INTO dominance (ancestor_id, descendant_id) VALUES (?, ?)");
    for (const auto& [ancestor, descendant] : derived.dominance) {
        insertDominance.bind(1, rowOf.at(ancestor)).bind(2, rowOf.at(descendant)).run();
    }
    scope.commit();
}

void HierarchyStore::updateItems(RowId bundleId, const schema::Annotation& annotation,
                                 const std::vector<std::int64_t>& changed) {
    const BundleRef bundle = bundleRef(m_db, bundleId);
    const schema::HierarchyDef& def = cachedDefinitions();
    internal::validateAnnotation(def, annotation, bundle.samples, bundle.where);
    const internal::DerivedHierarchy derived = internal::deriveHierarchy(def, annotation);

    internal::Scope scope(m_db);
    std::unordered_map<std::string, RowId> attributeIds;  // "level\x1fattribute"
    Statement attributes(m_db, "SELECT l.name, a.id, a.name FROM level_def l JOIN attribute_def a ON a.level_id = l.id");
    while (attributes.step()) attributeIds[attributes.text(0) + '\x1f' + attributes.text(2)] = attributes.int64(1);
    Statement times(m_db, "UPDATE item SET sample_start = ?, sample_dur = ?, sample_point = ? WHERE id = ?");
    Statement clearLabels(m_db, "DELETE FROM label WHERE item_id = ?");
    Statement insertLabel(m_db, "INSERT INTO label (item_id, attribute_id, value) VALUES (?, ?, ?)");
    Statement derivedTimes(m_db, "UPDATE item SET derived_start = ?, derived_end = ? WHERE id = ?");
    for (const schema::Item& item : annotation.items) {
        if (std::find(changed.begin(), changed.end(), item.localId) != changed.end()) {
            times.bind(1, item.sampleStart).bind(2, item.sampleDur).bind(3, item.samplePoint).bind(4, item.id).run();
            clearLabels.bind(1, item.id).run();
            for (const schema::Label& label : item.labels) {
                insertLabel.bind(1, item.id).bind(2, attributeIds.at(item.level + '\x1f' + label.attribute)).bind(3, label.value).run();
            }
        }
        const auto t = derived.times.find(item.localId);
        const std::optional<std::int64_t> start = t == derived.times.end() ? std::nullopt : std::optional(t->second.first);
        const std::optional<std::int64_t> end = t == derived.times.end() ? std::nullopt : std::optional(t->second.second);
        if (start != item.derivedStart || end != item.derivedEnd) derivedTimes.bind(1, start).bind(2, end).bind(3, item.id).run();
    }
    scope.commit();
}

void HierarchyStore::rebuildDerived(RowId bundleId) {
    const schema::Annotation annotation = readAnnotation(bundleId);
    const internal::DerivedHierarchy derived = internal::deriveHierarchy(cachedDefinitions(), annotation);
    std::unordered_map<std::int64_t, RowId> rowOf;
    for (const schema::Item& item : annotation.items) rowOf[item.localId] = item.id;

    internal::Scope scope(m_db);
    Statement clear(m_db,
                    "DELETE FROM dominance WHERE ancestor_id IN (SELECT id FROM item WHERE bundle_id = ?)");
    clear.bind(1, bundleId).run();
    Statement insertDominance(m_db, "INSERT INTO dominance (ancestor_id, descendant_id) VALUES (?, ?)");
    for (const auto& [ancestor, descendant] : derived.dominance) {
        insertDominance.bind(1, rowOf.at(ancestor)).bind(2, rowOf.at(descendant)).run();
    }
    Statement times(m_db, "UPDATE item SET derived_start = ?, derived_end = ? WHERE id = ?");
    for (const schema::Item& item : annotation.items) {
        if (auto t = derived.times.find(item.localId); t != derived.times.end()) {
            times.bind(1, t->second.first).bind(2, t->second.second);
        }
        times.bind(3, item.id).run();
    }
    scope.commit();
}

schema::Annotation HierarchyStore::readAnnotation(RowId bundleId) const {
    bundleRef(m_db, bundleId);
    schema::Annotation annotation;
    Statement q(m_db, std::string(kItemColumns) + "WHERE i.bundle_id = ? ORDER BY l.position, i.seq_idx");
    q.bind(1, bundleId);
    while (q.step()) annotation.items.push_back(readItem(q));
    attachLabels(m_db, bundleId, annotation.items);
    Statement links(m_db,
                    "SELECT f.local_id, t.local_id, ifnull(k.label, '') FROM link k "
                    "JOIN item f ON f.id = k.from_id JOIN item t ON t.id = k.to_id "
                    "WHERE f.bundle_id = ? ORDER BY f.local_id, t.seq_idx");
    links.bind(1, bundleId);
    while (links.step()) annotation.links.push_back({links.int64(0), links.int64(1), links.text(2)});
    return annotation;
}

std::vector<schema::Item> HierarchyStore::items(RowId bundleId, const std::string& level) const {
    Statement q(m_db, std::string(kItemColumns) + "WHERE i.bundle_id = ? AND l.name = ? ORDER BY i.seq_idx");
    q.bind(1, bundleId).bind(2, level);
    std::vector<schema::Item> out;
    while (q.step()) out.push_back(readItem(q));
    attachLabels(m_db, bundleId, out);
    return out;
}

}  // namespace prosodb::db
