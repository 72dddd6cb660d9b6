// db/eql/query_engine.cpp: compiling, running and turning hits into emuR's rows.
#include "db/eql/query_engine.h"

#include <algorithm>
#include <map>
#include <regex>
#include <tuple>

#include <fmt/format.h>
#include <sqlite3.h>

#include "db/corpus.h"
#include "db/internal/eql/engine_impl.h"
#include "db/internal/eql/hit_sets.h"
#include "db/internal/eql/parser.h"
#include "schema/error.h"
#include "schema/time.h"

namespace prosodb::db::eql {

using schema::ErrorKind;

namespace {

// The columns every row reader below expects, over item i1 (first) and item i2 (last).
constexpr const char* kRowColumns =
    "i1.id, i2.id, i1.bundle_id, i1.local_id, i2.local_id, i1.seq_idx, i2.seq_idx, "
    "i1.sample_start, "
    "i1.sample_point, i1.derived_start, i2.sample_start, i2.sample_dur, i2.sample_point, "
    "i2.derived_end";
constexpr int kLabelColumn = 14;

// The first and last item of a row read with kRowColumns (the columns the row needs of each).
std::pair<ItemColumns, ItemColumns> chainEnds(const internal::Statement& q) {
    ItemColumns first{q.int64(0), q.int64(2),    q.int64(3),    q.int64(5), q.optInt64(7),
                      {},         q.optInt64(8), q.optInt64(9), {}};
    ItemColumns last{q.int64(1),     q.int64(2),     q.int64(4), q.int64(6),    q.optInt64(10),
                     q.optInt64(11), q.optInt64(12), {},         q.optInt64(13)};
    return {first, last};
}

const std::filesystem::path& existing(const std::filesystem::path& file) {
    if (!std::filesystem::is_regular_file(file)) {
        throw schema::Error(ErrorKind::kNotFound, file.string(), "no such corpus file");
    }
    return file;
}

}  // namespace

QueryEngine::Impl::Impl(const std::filesystem::path& file)
    // One engine per thread (query_engine.h), so the connection needs no mutex of its own.
    : db(existing(file).string(),
         SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX,
         file.filename().string()) {
    // The query needs no locks beyond a read transaction; the schema check is the catalog read.
    internal::Statement id(db, "PRAGMA application_id");
    if (!id.step() || id.int64(0) != kApplicationId) {
        throw schema::Error(ErrorKind::kCorrupt, file.string(), "not a prosodb corpus");
    }
    // Reads go through the OS page cache without copies; a query touches a few percent of a
    // large corpus, scattered, so a big cache pays off.
    db.exec(
        "PRAGMA mmap_size = 4294967296; PRAGMA cache_size = -131072; PRAGMA temp_store = MEMORY;");
}

ReadTransaction::ReadTransaction(internal::Database& db) : m_db(db) {
    m_db.exec("BEGIN");
}

ReadTransaction::~ReadTransaction() {
    // A statement left mid-way by an exception would keep the transaction open: finish them all.
    for (sqlite3_stmt* s = sqlite3_next_stmt(m_db.handle(), nullptr); s;
         s = sqlite3_next_stmt(m_db.handle(), s)) {
        sqlite3_reset(s);
    }
    sqlite3_exec(m_db.handle(), "COMMIT", nullptr, nullptr, nullptr);
}

const Catalog& QueryEngine::Impl::catalog() {
    internal::Statement version(db, "PRAGMA data_version");
    version.step();
    const std::int64_t now = version.int64(0);
    if (!m_catalog || now != m_catalogVersion) {
        m_catalog = Catalog::load(db);
        m_catalogVersion = now;
        m_bundles.clear();
        internal::Statement all(db,
                                "SELECT b.id, b.name, se.name, b.sample_rate FROM bundle b "
                                "JOIN session se ON se.id = b.session_id ORDER BY se.name, b.name");
        while (all.step()) {
            m_bundles[all.int64(0)] =
                BundleInfo{all.text(1), all.text(2), all.real(3), m_bundles.size()};
        }
    }
    return *m_catalog;
}

const BundleInfo& QueryEngine::Impl::bundle(schema::RowId id) {
    const auto it = m_bundles.find(id);
    if (it == m_bundles.end()) {
        throw schema::Error(ErrorKind::kCorrupt, db.label(),
                            fmt::format("item of a bundle {} that does not exist", id));
    }
    return it->second;
}

std::vector<bool> QueryEngine::Impl::bundleFilter(const QueryOptions& options) {
    catalog();
    std::vector<bool> keep(m_bundles.size(), true);
    if (options.sessionPattern.empty() && options.bundlePattern.empty()) return keep;
    auto compile = [](const std::string& pattern, const char* what) {
        try {
            return std::regex(pattern.empty() ? std::string(".*") : pattern,
                              std::regex::ECMAScript);
        } catch (const std::regex_error& e) {
            throw schema::Error(ErrorKind::kInvalidArgument,
                                fmt::format("{} pattern '{}'", what, pattern),
                                fmt::format("not a valid regular expression: {}", e.what()));
        }
    };
    const std::regex session = compile(options.sessionPattern, "session");
    const std::regex bundleName = compile(options.bundlePattern, "bundle");
    for (const auto& [id, b] : m_bundles) {
        keep[b.rank] =
            std::regex_search(b.name, bundleName) && std::regex_search(b.session, session);
    }
    return keep;
}

TimeSource QueryEngine::Impl::timeSource(std::size_t level,
                                         const std::optional<std::string>& timeRef,
                                         bool calcTimes) {
    const Catalog& c = catalog();
    TimeSource source;
    if (c.levels[level].type != schema::LevelType::kItem) return source;
    if (!calcTimes) {
        source.none = true;
        return source;
    }
    const std::vector<std::size_t> below = c.segmentLevelsBelow(level);
    if (timeRef) {
        const CatalogLevel* ref = c.findLevel(*timeRef);
        if (!ref || ref->type != schema::LevelType::kSegment ||
            !c.dominates(level, c.levelIndex(*ref))) {
            std::string names;
            for (std::size_t i : below) names += (names.empty() ? "" : ", ") + c.levels[i].name;
            throw schema::Error(
                ErrorKind::kInvalidArgument, fmt::format("time reference level '{}'", *timeRef),
                fmt::format("not a SEGMENT level below {}; the SEGMENT levels below it are: {}",
                            c.levels[level].name, names.empty() ? "none" : names));
        }
        if (below.size() > 1) source.refLevelId = ref->id;
        return source;
    }
    if (below.size() > 1) {
        std::string names;
        for (std::size_t i : below) names += (names.empty() ? "" : ", ") + c.levels[i].name;
        throw schema::Error(
            ErrorKind::kInvalidArgument, fmt::format("level {}", c.levels[level].name),
            fmt::format("the level is linked to several SEGMENT levels ({}): choose the one "
                        "its times come from with a time reference level (--time-ref)",
                        names));
    }
    return source;
}

void QueryEngine::Impl::readRow(const ItemColumns& first,
                                const ItemColumns& last,
                                std::size_t attribute,
                                const TimeSource& times,
                                ResultRow& row) {
    const Catalog& c = *m_catalog;
    const CatalogAttribute& a = c.attributes[attribute];
    const CatalogLevel& level = c.levels[a.level];
    row.startRowId = first.id;
    row.endRowId = last.id;
    row.bundleId = first.bundleId;
    row.startItemId = first.localId;
    row.endItemId = last.localId;
    row.startItemSeqIdx = first.seqIdx + kEmuRSeqIdxBase;
    row.endItemSeqIdx = last.seqIdx + kEmuRSeqIdxBase;
    const BundleInfo& b = bundle(row.bundleId);
    row.bundle = b.name;
    row.session = b.session;
    row.sampleRate = b.sampleRate;
    row.level = level.name;
    row.attribute = a.name;
    row.type = schema::levelTypeName(level.type);
    const double rate = row.sampleRate;
    switch (level.type) {
        case schema::LevelType::kSegment:
            if (first.sampleStart && last.sampleStart && last.sampleDur) {
                row.sampleStart = *first.sampleStart;
                row.sampleEnd = *last.sampleStart + *last.sampleDur;
            }
            break;
        case schema::LevelType::kEvent:
            // emuR's sample_end of an event chain is its first event's point, as is its start.
            row.sampleStart = first.samplePoint;
            row.sampleEnd = first.samplePoint;
            if (row.sampleStart)
                row.startMs = schema::eventSeconds(*row.sampleStart, rate) * 1000.0;
            row.endMs = 0.0;
            break;
        case schema::LevelType::kItem:
            if (times.none) break;
            if (times.refLevelId) {
                row.sampleStart = spanOn(row.startRowId, *times.refLevelId, false);
                row.sampleEnd = spanOn(row.endRowId, *times.refLevelId, true);
                if (!row.sampleStart || !row.sampleEnd)
                    row.sampleStart = row.sampleEnd = std::nullopt;
            } else if (first.derivedStart && last.derivedEnd) {
                row.sampleStart = *first.derivedStart;
                row.sampleEnd = *last.derivedEnd;
            }
            break;
    }
    if (level.type != schema::LevelType::kEvent && row.sampleStart && row.sampleEnd) {
        row.startMs = schema::segmentStartSeconds(*row.sampleStart, rate) * 1000.0;
        row.endMs = schema::segmentEndSeconds(*row.sampleEnd, 0, rate) * 1000.0;
    }
}

ResultList QueryEngine::Impl::planRows(const std::vector<schema::RowId>& ids,
                                       std::size_t attribute,
                                       const TimeSource& times,
                                       const std::vector<bool>& keep) {
    const Catalog& c = *m_catalog;
    const CatalogAttribute& a = c.attributes[attribute];
    const std::vector<ItemColumns> items = m_reader.items(ids, c.levels[a.level].type);
    std::vector<std::string> labels = m_reader.labels(ids, a.id, c.levelItems(db, a.level));
    return itemRows(items, labels, attribute, times, keep);
}

ResultList QueryEngine::Impl::itemRows(const std::vector<ItemColumns>& items,
                                       std::vector<std::string>& labels,
                                       std::size_t attribute,
                                       const TimeSource& times,
                                       const std::vector<bool>& keep) {
    // Ordered before the rows are made, so that each row is written once, in place.
    std::vector<std::pair<std::size_t, std::uint32_t>> order;
    order.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
        const std::size_t rank = bundle(items[i].bundleId).rank;
        if (keep[rank]) order.emplace_back(rank, static_cast<std::uint32_t>(i));
    }
    std::sort(order.begin(), order.end(), [&](const auto& x, const auto& y) {
        return std::tie(x.first, items[x.second].seqIdx) <
               std::tie(y.first, items[y.second].seqIdx);
    });
    ResultList rows(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        const ItemColumns& item = items[order[k].second];
        readRow(item, item, attribute, times, rows[k]);
        rows[k].labels = std::move(labels[order[k].second]);
    }
    return rows;
}

std::optional<std::int64_t> QueryEngine::Impl::spanOn(schema::RowId item,
                                                      std::int64_t levelId,
                                                      bool end) {
    auto& q = end ? m_spanEnd : m_spanStart;
    if (!q) {
        q = std::make_unique<internal::Statement>(
            db, end ? "SELECT max(c.sample_start + c.sample_dur) FROM dominance d JOIN item c ON "
                      "c.id = d.descendant_id "
                      "WHERE d.ancestor_id = ?1 AND c.level_id = ?2"
                    : "SELECT min(c.sample_start) FROM dominance d JOIN item c ON c.id = "
                      "d.descendant_id "
                      "WHERE d.ancestor_id = ?1 AND c.level_id = ?2");
    }
    q->reset();
    q->bind(1, item).bind(2, levelId);
    if (!q->step() || q->isNull(0)) return std::nullopt;
    return q->int64(0);
}

std::string QueryEngine::Impl::chainLabels(schema::RowId bundleId,
                                           std::int64_t levelId,
                                           std::int64_t attributeId,
                                           std::int64_t firstSeq,
                                           std::int64_t lastSeq) {
    if (!m_chainLabels) {
        m_chainLabels =
            std::make_unique<internal::Statement>(db,
                                                  "SELECT l.value FROM item i LEFT JOIN label l ON "
                                                  "l.item_id = i.id AND l.attribute_id = ?3 "
                                                  "WHERE i.level_id = ?1 AND i.bundle_id = ?2 AND "
                                                  "i.seq_idx BETWEEN ?4 AND ?5 ORDER BY i.seq_idx");
    }
    auto& q = *m_chainLabels;
    q.reset();
    q.bind(1, levelId).bind(2, bundleId).bind(3, attributeId).bind(4, firstSeq).bind(5, lastSeq);
    std::string labels;
    bool first = true;
    while (q.step()) {
        if (!first) labels += "->";
        first = false;
        if (!q.isNull(0)) labels += q.text(0);
    }
    return labels;
}

ResultList QueryEngine::Impl::run(std::string_view eql, const QueryOptions& options) {
    const Query parsed = parseQuery(eql);
    const Catalog& c = catalog();
    const CompiledQuery compiled = compileQuery(parsed, c, db);
    const CatalogAttribute& attribute = c.attributes[compiled.resultAttribute];
    const TimeSource times = timeSource(attribute.level, options.timeRefLevel, options.calcTimes);
    const std::vector<bool> keep = bundleFilter(options);
    const schema::LevelType type = c.levels[attribute.level].type;
    // A single item needs only its own columns, and its rows are made as a plan's are.
    std::string columns =
        compiled.singleItems ? itemColumnsSql(type, "i1") : std::string(kRowColumns);
    const std::string label = fmt::format(
        "(SELECT value FROM label WHERE item_id = i1.id AND attribute_id = {})", attribute.id);
    if (compiled.labelledRoot) {
        lastSql = fmt::format("{}\nSELECT {}, r.v FROM {} r JOIN item i1 ON i1.id = r.s",
                              compiled.ctes, columns, compiled.root);
    } else if (compiled.singleItems) {
        lastSql = fmt::format(
            "{}\nSELECT {}, {} FROM (SELECT DISTINCT coalesce(p, s) AS rs FROM {}) r "
            "JOIN item i1 ON i1.id = r.rs",
            compiled.ctes, columns, label, compiled.root);
    } else {
        lastSql = fmt::format(
            "{}\nSELECT {}, {} FROM (SELECT DISTINCT coalesce(p, s) AS rs, coalesce(p, e) AS re "
            "FROM {}) r JOIN item i1 ON i1.id = r.rs JOIN item i2 ON i2.id = r.re",
            compiled.ctes, columns, label, compiled.root);
    }
    if (compiled.plan) {
        lastSql =
            "-- not run: the engine evaluates this query itself (db/eql/hit_sets.cpp), with the "
            "same hits "
            "as\n" +
            lastSql;
        return planRows(planItems(db, c, *compiled.plan), compiled.resultAttribute, times, keep);
    }
    if (compiled.singleItems) {
        internal::Statement q(db, lastSql);
        for (std::size_t i = 0; i < compiled.params.size(); ++i)
            q.bind(static_cast<int>(i + 1), compiled.params[i]);
        std::vector<ItemColumns> items;
        std::vector<std::string> labels;
        items.reserve(m_lastHits);
        labels.reserve(m_lastHits);
        constexpr int kLabel = 6;  // After itemColumnsSql's six.
        while (q.step()) {
            readItemColumns(q, 0, type, items.emplace_back());
            labels.push_back(q.isNull(kLabel) ? std::string() : q.text(kLabel));
        }
        m_lastHits = items.size();
        return itemRows(items, labels, compiled.resultAttribute, times, keep);
    }
    // (bundle rank, row)
    std::vector<std::pair<std::size_t, ResultRow>> hits;
    hits.reserve(m_lastHits);
    {
        internal::Statement q(db, lastSql);
        for (std::size_t i = 0; i < compiled.params.size(); ++i)
            q.bind(static_cast<int>(i + 1), compiled.params[i]);
        const std::int64_t levelId = c.levels[attribute.level].id;
        while (q.step()) {
            const std::size_t rank = bundle(q.int64(2)).rank;
            if (!keep[rank]) continue;
            ResultRow& row = hits.emplace_back(rank, ResultRow{}).second;
            const auto [first, last] = chainEnds(q);
            readRow(first, last, compiled.resultAttribute, times, row);
            if (row.startRowId == row.endRowId) {
                row.labels = q.isNull(kLabelColumn) ? std::string() : q.text(kLabelColumn);
            } else {
                row.labels =
                    chainLabels(row.bundleId, levelId, attribute.id, first.seqIdx, last.seqIdx);
            }
        }
    }
    m_lastHits = hits.size();
    // emuR's order: session, bundle, then the hit's place in its level. Sorting indexes moves
    // each row once.
    std::vector<std::uint32_t> order(hits.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
    std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
        const auto& [ra, a] = hits[x];
        const auto& [rb, b] = hits[y];
        return std::tie(ra, a.startItemSeqIdx, a.endItemSeqIdx) <
               std::tie(rb, b.startItemSeqIdx, b.endItemSeqIdx);
    });
    ResultList rows;
    rows.reserve(hits.size());
    for (std::uint32_t i : order) rows.push_back(std::move(hits[i].second));
    return rows;
}

ResultRow QueryEngine::Impl::rowFor(schema::RowId first,
                                    schema::RowId last,
                                    std::size_t attribute,
                                    const TimeSource& times) {
    if (!m_rowFor) {
        m_rowFor = std::make_unique<internal::Statement>(
            db, fmt::format("SELECT {} FROM item i1, item i2 WHERE i1.id = ?1 AND i2.id = ?2",
                            kRowColumns));
    }
    auto& q = *m_rowFor;
    q.reset();
    q.bind(1, first).bind(2, last);
    if (!q.step())
        throw schema::Error(ErrorKind::kNotFound, "requery",
                            fmt::format("no item with row id {}", first));
    ResultRow row;
    const auto [firstItem, lastItem] = chainEnds(q);
    readRow(firstItem, lastItem, attribute, times, row);
    const Catalog& c = catalog();
    row.labels = chainLabels(row.bundleId, c.levels[c.attributes[attribute].level].id,
                             c.attributes[attribute].id, firstItem.seqIdx, lastItem.seqIdx);
    return row;
}

QueryEngine::QueryEngine(const std::filesystem::path& corpusFile)
    : m_impl(std::make_unique<Impl>(corpusFile)) {}
QueryEngine::~QueryEngine() = default;
QueryEngine::QueryEngine(QueryEngine&&) noexcept = default;
QueryEngine& QueryEngine::operator=(QueryEngine&&) noexcept = default;

ResultList QueryEngine::query(std::string_view eql, const QueryOptions& options) {
    const ReadTransaction read(m_impl->db);
    return m_impl->run(eql, options);
}

const std::string& QueryEngine::lastSql() const {
    return m_impl->lastSql;
}

}  // namespace prosodb::db::eql
