// db/internal/eql/item_reader.cpp: the item and label rows of a sorted id list.
#include "db/internal/eql/item_reader.h"

#include <algorithm>
#include <iterator>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::db::eql {

std::string itemColumnsSql(schema::LevelType type, const char* alias) {
    static constexpr const char* kTimes[] = {"{0}.derived_start, {0}.derived_end",
                                             "{0}.sample_start, {0}.sample_dur",
                                             "{0}.sample_point, NULL"};
    return fmt::format(
        fmt::runtime(std::string("{0}.id, {0}.bundle_id, {0}.local_id, {0}.seq_idx, ") +
                     kTimes[static_cast<std::size_t>(type)]),
        alias);
}

void readItemColumns(const internal::Statement& q,
                     int first,
                     schema::LevelType type,
                     ItemColumns& item) {
    item.id = q.int64(first);
    item.bundleId = q.int64(first + 1);
    item.localId = q.int64(first + 2);
    item.seqIdx = q.int64(first + 3);
    switch (type) {
        case schema::LevelType::kItem:
            item.derivedStart = q.optInt64(first + 4);
            item.derivedEnd = q.optInt64(first + 5);
            break;
        case schema::LevelType::kSegment:
            item.sampleStart = q.optInt64(first + 4);
            item.sampleDur = q.optInt64(first + 5);
            break;
        case schema::LevelType::kEvent:
            item.samplePoint = q.optInt64(first + 4);
            break;
    }
}

std::string idArray(std::span<const schema::RowId> ids) {
    std::string out;
    out.reserve(ids.size() * 8 + 2);
    out += '[';
    for (std::size_t i = 0; i < ids.size(); ++i) {
        if (i > 0) out += ',';
        fmt::format_to(std::back_inserter(out), "{}", ids[i]);
    }
    out += ']';
    return out;
}

IdRuns idRunArray(std::span<const schema::RowId> ids, schema::RowId maxGap) {
    constexpr int kLengthBits = 20;
    constexpr schema::RowId kMaxLength = schema::RowId{1} << kLengthBits;
    constexpr schema::RowId kMaxId = (schema::RowId{1} << (63 - kLengthBits)) - 1;
    if (!ids.empty() && (ids.front() < 0 || ids.back() > kMaxId)) {
        throw schema::Error(
            schema::ErrorKind::kUnsupported, "query",
            fmt::format("item row ids from {} to {}: the engine reads ids below 2^43", ids.front(),
                        ids.back()));
    }
    IdRuns runs;
    std::string& out = runs.array;
    out.reserve(ids.size() * 4 + 2);
    out += '[';
    for (std::size_t first = 0; first < ids.size(); ++runs.runs) {
        std::size_t last = first;
        while (last + 1 < ids.size() && ids[last + 1] - ids[last] <= maxGap + 1 &&
               ids[last + 1] - ids[first] < kMaxLength) {
            ++last;
        }
        if (first > 0) out += ',';
        fmt::format_to(std::back_inserter(out), "{}",
                       (ids[first] << kLengthBits) | (ids[last] - ids[first]));
        first = last + 1;
    }
    out += ']';
    return runs;
}

void sortUnique(std::vector<schema::RowId>& ids) {
    // A level's ids mostly come in order already (they were written level by level).
    if (!std::is_sorted(ids.begin(), ids.end())) std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

IdIndex::IdIndex(std::span<const schema::RowId> ids) {
    if (ids.empty()) return;
    const auto [low, high] = std::minmax_element(ids.begin(), ids.end());
    const schema::RowId range = *high - *low + 1;
    if (range <= 32 * static_cast<schema::RowId>(ids.size()) + 1024) {
        m_base = *low;
        m_dense.assign(static_cast<std::size_t>(range), -1);
        for (std::size_t i = 0; i < ids.size(); ++i) {
            m_dense[static_cast<std::size_t>(ids[i] - m_base)] = static_cast<std::int32_t>(i);
        }
        return;
    }
    m_sorted.reserve(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i)
        m_sorted.emplace_back(ids[i], static_cast<std::int32_t>(i));
    std::sort(m_sorted.begin(), m_sorted.end());
}

std::int64_t IdIndex::find(schema::RowId id) const {
    if (!m_dense.empty()) {
        if (id < m_base || id - m_base >= static_cast<schema::RowId>(m_dense.size())) return -1;
        return m_dense[static_cast<std::size_t>(id - m_base)];
    }
    const auto it =
        std::lower_bound(m_sorted.begin(), m_sorted.end(), std::make_pair(id, std::int32_t{-1}));
    return it != m_sorted.end() && it->first == id ? it->second : -1;
}

std::vector<ItemColumns> ItemReader::items(std::span<const schema::RowId> ids,
                                           schema::LevelType type) {
    const auto typeIndex = static_cast<std::size_t>(type);
    IdRuns runs = idRunArray(ids, kRunGap);
    // A range seek costs more than a seek of one rowid: runs pay when they are much fewer.
    const bool byRuns = runs.runs * 3 < ids.size() * 2;
    std::optional<internal::Statement>& statement =
        byRuns ? m_items[typeIndex] : m_itemsById[typeIndex];
    if (!statement) {
        statement.emplace(
            m_db, fmt::format("SELECT {} FROM json_each(?1) r CROSS JOIN item i ON i.id {}",
                              itemColumnsSql(type, "i"), byRuns ? kIdRunJoin : "= r.value"));
    }
    internal::Statement& q = *statement;
    q.reset();
    q.bind(1, byRuns ? std::move(runs.array) : idArray(ids));
    std::vector<ItemColumns> out;
    out.reserve(ids.size());
    std::size_t at = 0;
    while (q.step()) {
        const schema::RowId id = q.int64(0);
        while (at < ids.size() && ids[at] < id) ++at;
        if (at == ids.size()) break;
        if (ids[at] != id) continue;  // A row between two ids of a run.
        readItemColumns(q, 0, type, out.emplace_back());
    }
    if (out.size() != ids.size()) {
        std::size_t i = 0;
        while (i < out.size() && out[i].id == ids[i]) ++i;
        throw schema::Error(schema::ErrorKind::kCorrupt, m_db.label(),
                            fmt::format("no item with row id {}", ids[i]));
    }
    return out;
}

std::vector<std::string> ItemReader::labels(std::span<const schema::RowId> ids,
                                            std::int64_t attributeId,
                                            std::int64_t attributeItems) {
    std::vector<std::string> out(ids.size());
    // A seek costs about four rows of a scan.
    if (static_cast<std::int64_t>(ids.size()) * 4 < attributeItems) {
        if (!m_labelSeek) {
            m_labelSeek.emplace(m_db,
                                "SELECT l.item_id, l.value FROM json_each(?1) j CROSS JOIN label l "
                                "ON l.item_id = j.value AND l.attribute_id = ?2");
        }
        internal::Statement& q = *m_labelSeek;
        q.reset();
        q.bind(1, idArray(ids)).bind(2, attributeId);
        std::size_t at = 0;
        while (q.step()) {
            const schema::RowId id = q.int64(0);
            while (at < ids.size() && ids[at] < id) ++at;
            if (at < ids.size() && ids[at] == id) out[at] = q.text(1);
        }
        return out;
    }
    if (!m_labelScan)
        m_labelScan.emplace(m_db, "SELECT item_id, value FROM label WHERE attribute_id = ?1");
    internal::Statement& q = *m_labelScan;
    q.reset();
    q.bind(1, attributeId);
    const IdIndex index(ids);
    while (q.step()) {
        const std::int64_t at = index.find(q.int64(0));
        if (at >= 0) out[static_cast<std::size_t>(at)] = q.text(1);
    }
    return out;
}

}  // namespace prosodb::db::eql
