// db/hierarchy_items.cpp: HierarchyStore's items, labels and links, with the closure and
// derived times rebuilt inside the same transaction as every write.
#include <algorithm>
#include <string_view>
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
    Statement q(
        db,
        "SELECT s.name, b.name, b.samples FROM bundle b JOIN session s ON s.id = b.session_id "
        "WHERE b.id = ?");
    if (!q.bind(1, bundleId).step()) {
        throw Error(ErrorKind::kNotFound, db.label(),
                    fmt::format("no bundle with id {}", bundleId));
    }
    return {fmt::format("{}: bundle {}/{}", db.label(), q.text(0), q.text(1)), q.int64(2)};
}

// Reads items of a query whose columns are: id, local_id, level name, seq_idx, sample_start,
// sample_dur, sample_point, derived_start, derived_end, confidence; labels are added by the caller.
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
    if (!q.isNull(9)) item.confidence = q.real(9);
    return item;
}

constexpr const char* kItemColumns =
    "SELECT i.id, i.local_id, l.name, i.seq_idx, i.sample_start, i.sample_dur, i.sample_point, "
    "i.derived_start, i.derived_end, i.confidence FROM item i JOIN level_def l ON l.id = "
    "i.level_id ";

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

PreparedAnnotation prepareAnnotation(const schema::HierarchyDef& def,
                                     schema::Annotation annotation,
                                     std::int64_t samples,
                                     const std::string& where) {
    internal::validateAnnotation(def, annotation, samples, where);
    internal::DerivedHierarchy derived = internal::deriveHierarchy(def, annotation);
    PreparedAnnotation p;
    p.samples = samples;
    std::unordered_map<std::string_view, std::uint16_t> levelOf;
    for (std::size_t l = 0; l < def.levels.size(); ++l)
        levelOf[def.levels[l].name] = static_cast<std::uint16_t>(l);
    std::vector<std::int64_t> nextSeq(def.levels.size(), 0);
    std::unordered_map<std::int64_t, std::uint32_t> indexOf;
    indexOf.reserve(annotation.items.size());
    p.levels.reserve(annotation.items.size());
    p.seqIdx.reserve(annotation.items.size());
    for (std::size_t i = 0; i < annotation.items.size(); ++i) {
        const schema::Item& item = annotation.items[i];
        const std::uint16_t level = levelOf.at(item.level);
        p.levels.push_back(level);
        p.seqIdx.push_back(nextSeq[level]++);
        indexOf[item.localId] = static_cast<std::uint32_t>(i);
        const auto& attributes = def.levels[level].attributes;
        for (const schema::Label& label : item.labels) {
            std::size_t a = 0;
            while (attributes[a].name != label.attribute) ++a;  // The validator found it.
            p.attributes.push_back(static_cast<std::uint16_t>(a));
        }
    }
    // Sorted links go into the link table's primary key in order.
    std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, std::size_t>> order;
    order.reserve(annotation.links.size());
    for (std::size_t k = 0; k < annotation.links.size(); ++k) {
        order.push_back(
            {{indexOf.at(annotation.links[k].fromId), indexOf.at(annotation.links[k].toId)}, k});
    }
    std::sort(order.begin(), order.end());
    std::vector<schema::Link> links;
    links.reserve(order.size());
    for (const auto& [pair, k] : order) {
        p.links.push_back(pair);
        links.push_back(std::move(annotation.links[k]));
    }
    annotation.links = std::move(links);
    p.annotation = std::move(annotation);
    p.dominance = std::move(derived.dominance);
    p.times = std::move(derived.times);
    return p;
}

struct HierarchyStore::Writer {
    explicit Writer(internal::Database& db)
        : bundle(db, "SELECT samples FROM bundle WHERE id = ?"),
          clear(db, "DELETE FROM item WHERE bundle_id = ?"),
          any(db, "SELECT 1 FROM item WHERE bundle_id = ? LIMIT 1"),
          item(db,
               "INSERT INTO item (bundle_id, level_id, local_id, seq_idx, sample_start, "
               "sample_dur, sample_point, derived_start, derived_end, confidence) "
               "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
          label(db, "INSERT INTO label (item_id, attribute_id, value) VALUES (?, ?, ?)"),
          link(db, "INSERT INTO link (from_id, to_id, label) VALUES (?, ?, ?)"),
          dominance(db, "INSERT INTO dominance (ancestor_id, descendant_id) VALUES (?, ?)") {}

    Statement bundle, clear, any, item, label, link, dominance;
    // Row ids of the definitions in their order: levelIds[level], attributeIds[level][attribute].
    std::vector<RowId> levelIds;
    std::vector<std::vector<RowId>> attributeIds;
    std::uint64_t generation = 0;  // The definitions' read these ids belong to.
};

HierarchyStore::HierarchyStore(internal::Database& db) : m_db(db) {}
HierarchyStore::~HierarchyStore() = default;

HierarchyStore::Writer& HierarchyStore::writer() {
    if (!m_writer) m_writer = std::make_unique<Writer>(m_db);
    cachedDefinitions();
    if (m_writer->generation == m_cacheGeneration) return *m_writer;
    m_writer->levelIds.clear();
    m_writer->attributeIds.clear();
    Statement levels(m_db, "SELECT id FROM level_def ORDER BY position");
    Statement attributes(m_db, "SELECT id FROM attribute_def WHERE level_id = ? ORDER BY position");
    while (levels.step()) m_writer->levelIds.push_back(levels.int64(0));
    for (const RowId level : m_writer->levelIds) {
        std::vector<RowId>& ids = m_writer->attributeIds.emplace_back();
        attributes.bind(1, level);
        while (attributes.step()) ids.push_back(attributes.int64(0));
        attributes.reset();
    }
    m_writer->generation = m_cacheGeneration;
    return *m_writer;
}

void HierarchyStore::writeAnnotation(RowId bundleId, const schema::Annotation& annotation) {
    const BundleRef bundle = bundleRef(m_db, bundleId);
    writePrepared(bundleId,
                  prepareAnnotation(cachedDefinitions(), annotation, bundle.samples, bundle.where));
}

void HierarchyStore::writePrepared(RowId bundleId, const PreparedAnnotation& p) {
    Writer& w = writer();
    const schema::HierarchyDef& def = *m_cache;
    if (!w.bundle.bind(1, bundleId).step()) {
        w.bundle.reset();
        throw Error(ErrorKind::kNotFound, m_db.label(),
                    fmt::format("no bundle with id {}", bundleId));
    }
    const std::int64_t samples = w.bundle.int64(0);
    w.bundle.reset();
    const auto stale = [&](const std::string& what) {
        throw Error(ErrorKind::kInvalidArgument, bundleRef(m_db, bundleId).where,
                    fmt::format("the annotation was prepared against {} than the corpus's", what));
    };
    if (samples != p.samples)
        stale(fmt::format("a length of {} samples, not {},", p.samples, samples));

    internal::Scope scope(m_db);
    if (m_db.bulk()) {
        // Without ON DELETE CASCADE a replaced item would leave its labels and links behind.
        if (w.any.bind(1, bundleId).step()) {
            w.any.reset();
            throw Error(ErrorKind::kConflict, bundleRef(m_db, bundleId).where,
                        "holds items already, which a bulk load does not replace");
        }
        w.any.reset();
    } else {
        w.clear.bind(1, bundleId).run();
    }
    const std::vector<schema::Item>& items = p.annotation.items;
    std::vector<RowId> rows(items.size());
    std::size_t labelIndex = 0;
    for (std::size_t i = 0; i < items.size(); ++i) {
        const schema::Item& item = items[i];
        const std::uint16_t level = p.levels[i];
        if (level >= def.levels.size() || def.levels[level].name != item.level)
            stale("other level definitions");
        w.item.bind(1, bundleId)
            .bind(2, w.levelIds[level])
            .bind(3, item.localId)
            .bind(4, p.seqIdx[i])
            .bind(5, item.sampleStart)
            .bind(6, item.sampleDur)
            .bind(7, item.samplePoint)
            .bind(10, item.confidence);
        if (const auto& t = p.times[i]) w.item.bind(8, t->first).bind(9, t->second);
        w.item.run();
        rows[i] = sqlite3_last_insert_rowid(m_db.handle());
        const auto& attributes = def.levels[level].attributes;
        for (const schema::Label& label : item.labels) {
            const std::uint16_t a = p.attributes[labelIndex++];
            if (a >= attributes.size() || attributes[a].name != label.attribute)
                stale("other attribute definitions");
            w.label.bind(1, rows[i]).bind(2, w.attributeIds[level][a]).bind(3, label.value).run();
        }
    }
    for (std::size_t k = 0; k < p.links.size(); ++k) {
        w.link.bind(1, rows[p.links[k].first]).bind(2, rows[p.links[k].second]);
        const std::string& label = p.annotation.links[k].label;
        if (label.empty()) {
            w.link.bindNull(3);
        } else {
            w.link.bind(3, label);
        }
        w.link.run();
    }
    for (const auto& [ancestor, descendant] : p.dominance)
        w.dominance.bind(1, rows[ancestor]).bind(2, rows[descendant]).run();
    scope.commit();
}

void HierarchyStore::updateItems(RowId bundleId,
                                 const schema::Annotation& annotation,
                                 const std::vector<std::int64_t>& changed) {
    const BundleRef bundle = bundleRef(m_db, bundleId);
    const schema::HierarchyDef& def = cachedDefinitions();
    internal::validateAnnotation(def, annotation, bundle.samples, bundle.where);
    const internal::DerivedHierarchy derived = internal::deriveHierarchy(def, annotation);

    internal::Scope scope(m_db);
    std::unordered_map<std::string, RowId> attributeIds;  // "level\x1fattribute"
    Statement attributes(
        m_db,
        "SELECT l.name, a.id, a.name FROM level_def l JOIN attribute_def a ON a.level_id = l.id");
    while (attributes.step())
        attributeIds[attributes.text(0) + '\x1f' + attributes.text(2)] = attributes.int64(1);
    Statement times(
        m_db,
        "UPDATE item SET sample_start = ?, sample_dur = ?, sample_point = ?, confidence = ? "
        "WHERE id = ?");
    Statement clearLabels(m_db, "DELETE FROM label WHERE item_id = ?");
    Statement insertLabel(m_db,
                          "INSERT INTO label (item_id, attribute_id, value) VALUES (?, ?, ?)");
    Statement derivedTimes(m_db, "UPDATE item SET derived_start = ?, derived_end = ? WHERE id = ?");
    for (std::size_t i = 0; i < annotation.items.size(); ++i) {
        const schema::Item& item = annotation.items[i];
        if (std::find(changed.begin(), changed.end(), item.localId) != changed.end()) {
            times.bind(1, item.sampleStart)
                .bind(2, item.sampleDur)
                .bind(3, item.samplePoint)
                .bind(4, item.confidence)
                .bind(5, item.id)
                .run();
            clearLabels.bind(1, item.id).run();
            for (const schema::Label& label : item.labels) {
                insertLabel.bind(1, item.id)
                    .bind(2, attributeIds.at(item.level + '\x1f' + label.attribute))
                    .bind(3, label.value)
                    .run();
            }
        }
        const auto& t = derived.times[i];
        const std::optional<std::int64_t> start = t ? std::optional(t->first) : std::nullopt;
        const std::optional<std::int64_t> end = t ? std::optional(t->second) : std::nullopt;
        if (start != item.derivedStart || end != item.derivedEnd)
            derivedTimes.bind(1, start).bind(2, end).bind(3, item.id).run();
    }
    scope.commit();
}

void HierarchyStore::rebuildDerived(RowId bundleId) {
    const schema::Annotation annotation = readAnnotation(bundleId);
    const internal::DerivedHierarchy derived =
        internal::deriveHierarchy(cachedDefinitions(), annotation);

    internal::Scope scope(m_db);
    Statement clear(
        m_db,
        "DELETE FROM dominance WHERE ancestor_id IN (SELECT id FROM item WHERE bundle_id = ?)");
    clear.bind(1, bundleId).run();
    Statement insertDominance(m_db,
                              "INSERT INTO dominance (ancestor_id, descendant_id) VALUES (?, ?)");
    const std::vector<schema::Item>& items = annotation.items;
    for (const auto& [ancestor, descendant] : derived.dominance) {
        insertDominance.bind(1, items[ancestor].id).bind(2, items[descendant].id).run();
    }
    Statement times(m_db, "UPDATE item SET derived_start = ?, derived_end = ? WHERE id = ?");
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (const auto& t = derived.times[i]) times.bind(1, t->first).bind(2, t->second);
        times.bind(3, items[i].id).run();
    }
    scope.commit();
}

schema::Annotation HierarchyStore::readAnnotation(RowId bundleId) const {
    bundleRef(m_db, bundleId);
    schema::Annotation annotation;
    Statement q(m_db,
                std::string(kItemColumns) + "WHERE i.bundle_id = ? ORDER BY l.position, i.seq_idx");
    q.bind(1, bundleId);
    while (q.step()) annotation.items.push_back(readItem(q));
    attachLabels(m_db, bundleId, annotation.items);
    Statement links(m_db,
                    "SELECT f.local_id, t.local_id, ifnull(k.label, '') FROM link k "
                    "JOIN item f ON f.id = k.from_id JOIN item t ON t.id = k.to_id "
                    "WHERE f.bundle_id = ? ORDER BY f.local_id, t.seq_idx");
    links.bind(1, bundleId);
    while (links.step())
        annotation.links.push_back({links.int64(0), links.int64(1), links.text(2)});
    return annotation;
}

std::vector<schema::Item> HierarchyStore::items(RowId bundleId, const std::string& level) const {
    Statement q(m_db, std::string(kItemColumns) +
                          "WHERE i.bundle_id = ? AND l.name = ? ORDER BY i.seq_idx");
    q.bind(1, bundleId).bind(2, level);
    std::vector<schema::Item> out;
    while (q.step()) out.push_back(readItem(q));
    attachLabels(m_db, bundleId, out);
    return out;
}

}  // namespace prosodb::db
