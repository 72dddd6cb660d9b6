// db/corpus_checker.cpp: each check is one SQL pass or one recomputation per bundle.
#include "db/corpus_checker.h"

#include <set>

#include <fmt/format.h>

#include "db/hierarchy_store.h"
#include "db/internal/derived_hierarchy.h"
#include "db/internal/sqlite.h"
#include "schema/migrations.h"

namespace prosodb::db {

using internal::Statement;

namespace {

constexpr const char* kItemPlace =
    "'bundle ' || s.name || '/' || b.name || ': ' || l.name || ' item ' || i.local_id";

void collect(internal::Database& db,
             const std::string& sql,
             Severity severity,
             std::vector<CheckProblem>& out,
             bool repairable = false) {
    Statement q(db, sql);
    while (q.step()) out.push_back({severity, q.text(0), q.text(1), repairable});
}

}  // namespace

std::vector<CheckProblem> CorpusChecker::run() const {
    std::vector<CheckProblem> out;
    Statement version(m_db, "PRAGMA user_version");
    version.step();
    if (version.int64(0) != schema::currentSchemaVersion()) {
        out.push_back({Severity::kError, "corpus",
                       fmt::format("schema version {}, where this build writes {}",
                                   version.int64(0), schema::currentSchemaVersion())});
    }
    Statement integrity(m_db, "PRAGMA integrity_check");
    while (integrity.step()) {
        if (integrity.text(0) != "ok")
            out.push_back({Severity::kError, "sqlite", integrity.text(0)});
    }
    Statement keys(m_db, "PRAGMA foreign_key_check");
    while (keys.step()) {
        out.push_back({Severity::kError,
                       fmt::format("table {} row {}", keys.text(0), keys.int64(1)),
                       fmt::format("refers to a missing row of {}", keys.text(2))});
    }
    checkLinks(out);
    checkTimes(out);
    checkDerived(out);
    checkBlobs(out);
    return out;
}

void CorpusChecker::checkLinks(std::vector<CheckProblem>& out) const {
    collect(m_db,
            "SELECT 'bundle ' || s.name || '/' || b.name || ': link ' || f.local_id || ' -> ' || "
            "t.local_id, "
            "  'no link is defined from ' || fl.name || ' to ' || tl.name "
            "FROM link k JOIN item f ON f.id = k.from_id JOIN item t ON t.id = k.to_id "
            "JOIN level_def fl ON fl.id = f.level_id JOIN level_def tl ON tl.id = t.level_id "
            "JOIN bundle b ON b.id = f.bundle_id JOIN session s ON s.id = b.session_id "
            "WHERE NOT EXISTS (SELECT 1 FROM link_def d WHERE d.super_level_id = f.level_id "
            "  AND d.sub_level_id = t.level_id)",
            Severity::kError, out);
    collect(m_db,
            "SELECT 'bundle ' || s.name || '/' || b.name || ': link ' || f.local_id || ' -> ' || "
            "t.local_id, "
            "  'joins items of two bundles' "
            "FROM link k JOIN item f ON f.id = k.from_id JOIN item t ON t.id = k.to_id "
            "JOIN bundle b ON b.id = f.bundle_id JOIN session s ON s.id = b.session_id "
            "WHERE f.bundle_id <> t.bundle_id",
            Severity::kError, out);
    collect(m_db,
            std::string("SELECT ") + kItemPlace +
                ", 'has ' || count(*) || ' parents on ' || pl.name || "
                "  ' but the link is ' || d.type "
                "FROM link k JOIN item p ON p.id = k.from_id JOIN item i ON i.id = k.to_id "
                "JOIN link_def d ON d.super_level_id = p.level_id AND d.sub_level_id = i.level_id "
                "JOIN level_def l ON l.id = i.level_id JOIN level_def pl ON pl.id = p.level_id "
                "JOIN bundle b ON b.id = i.bundle_id JOIN session s ON s.id = b.session_id "
                "WHERE d.type <> 'MANY_TO_MANY' GROUP BY i.id, p.level_id HAVING count(*) > 1",
            Severity::kError, out);
    collect(m_db,
            std::string("SELECT ") + kItemPlace +
                ", 'has ' || count(*) || ' children on ' || cl.name || "
                "  ' but the link is ONE_TO_ONE' "
                "FROM link k JOIN item i ON i.id = k.from_id JOIN item c ON c.id = k.to_id "
                "JOIN link_def d ON d.super_level_id = i.level_id AND d.sub_level_id = c.level_id "
                "JOIN level_def l ON l.id = i.level_id JOIN level_def cl ON cl.id = c.level_id "
                "JOIN bundle b ON b.id = i.bundle_id JOIN session s ON s.id = b.session_id "
                "WHERE d.type = 'ONE_TO_ONE' GROUP BY i.id, c.level_id HAVING count(*) > 1",
            Severity::kError, out);
}

void CorpusChecker::checkTimes(std::vector<CheckProblem>& out) const {
    const std::string from =
        " FROM item i JOIN level_def l ON l.id = i.level_id JOIN bundle b ON b.id = i.bundle_id "
        "JOIN session s ON s.id = b.session_id ";
    collect(m_db,
            std::string("SELECT ") + kItemPlace + ", 'a SEGMENT without a start and a duration'" +
                from +
                "WHERE l.type = 'SEGMENT' AND (i.sample_start IS NULL OR i.sample_dur IS NULL)",
            Severity::kError, out);
    collect(m_db,
            std::string("SELECT ") + kItemPlace +
                ", 'ends at sample ' || (i.sample_start + i.sample_dur) || ', past the end of the "
                "audio (' "
                "|| b.samples || ')'" +
                from + "WHERE l.type = 'SEGMENT' AND i.sample_start + i.sample_dur > b.samples",
            Severity::kError, out);
    const std::string ordered =
        "SELECT i.*, s.name AS session_name, b.name AS bundle_name, l.name AS level_name, "
        "  lag(i.sample_start) OVER w AS prev_start, lag(i.sample_dur) OVER w AS prev_dur, "
        "  lag(i.sample_point) OVER w AS prev_point, lag(i.local_id) OVER w AS prev_id, l.type AS "
        "level_type" +
        from + "WINDOW w AS (PARTITION BY i.bundle_id, i.level_id ORDER BY i.seq_idx)";
    const std::string place =
        "'bundle ' || session_name || '/' || bundle_name || ': ' || level_name || ' item ' || "
        "local_id";
    collect(m_db,
            "SELECT " + place +
                ", 'starts at sample ' || sample_start || ', inside the previous segment (item ' "
                "|| prev_id || ', ends at ' || (prev_start + prev_dur) || ')' FROM (" +
                ordered +
                ") WHERE level_type = 'SEGMENT' AND sample_start <= prev_start + prev_dur",
            Severity::kError, out);
    collect(m_db,
            "SELECT " + place +
                ", 'leaves a gap of ' || (sample_start - prev_start - prev_dur - 1) || "
                "' samples after item ' || prev_id FROM (" +
                ordered +
                ") WHERE level_type = 'SEGMENT' AND sample_start > prev_start + prev_dur + 1",
            Severity::kWarning, out);
    collect(m_db,
            "SELECT " + place +
                ", 'at sample ' || sample_point || ' comes before the previous event (item ' "
                "|| prev_id || ', sample ' || prev_point || ')' FROM (" +
                ordered + ") WHERE level_type = 'EVENT' AND sample_point < prev_point",
            Severity::kError, out);
}

void CorpusChecker::checkDerived(std::vector<CheckProblem>& out) const {
    const schema::HierarchyDef def = m_hierarchy.definitions();
    Statement bundles(m_db,
                      "SELECT b.id, s.name || '/' || b.name FROM bundle b JOIN session s ON s.id = "
                      "b.session_id ORDER BY 2");
    std::vector<std::pair<schema::RowId, std::string>> all;
    while (bundles.step()) all.emplace_back(bundles.int64(0), bundles.text(1));
    Statement stored(
        m_db,
        "SELECT a.local_id, d.local_id FROM dominance x JOIN item a ON a.id = x.ancestor_id "
        "JOIN item d ON d.id = x.descendant_id WHERE a.bundle_id = ?");
    for (const auto& [id, name] : all) {
        const schema::Annotation annotation = m_hierarchy.readAnnotation(id);
        const internal::DerivedHierarchy derived = internal::deriveHierarchy(def, annotation);
        std::set<std::pair<std::int64_t, std::int64_t>> expected;
        for (const auto& [a, d] : derived.dominance)
            expected.insert({annotation.items[a].localId, annotation.items[d].localId});
        std::set<std::pair<std::int64_t, std::int64_t>> actual;
        stored.bind(1, id);
        while (stored.step()) actual.insert({stored.int64(0), stored.int64(1)});
        stored.reset();
        if (expected != actual) {
            out.push_back({Severity::kError, "bundle " + name,
                           fmt::format("dominance closure holds {} pairs where its links give {}",
                                       actual.size(), expected.size()),
                           true});
        }
        for (std::size_t i = 0; i < annotation.items.size(); ++i) {
            const schema::Item& item = annotation.items[i];
            const auto& t = derived.times[i];
            if (t.has_value() != item.derivedStart.has_value() ||
                (t && (*item.derivedStart != t->first || item.derivedEnd != t->second))) {
                out.push_back({Severity::kError,
                               fmt::format("bundle {}: {} item {}", name, item.level, item.localId),
                               "derived times disagree with its timed descendants", true});
            }
        }
    }
}

void CorpusChecker::checkBlobs(std::vector<CheckProblem>& out) const {
    const std::string bundle = "' of bundle ' || s.name || '/' || b.name";
    collect(m_db,
            "SELECT 'track ' || t.name || " + bundle +
                ", 'holds ' || length(t.data) || ' bytes where ' || "
                "t.frames || ' frames of ' || t.columns || ' columns need ' || (t.frames * "
                "t.columns * 8) "
                "FROM track t JOIN bundle b ON b.id = t.bundle_id JOIN session s ON s.id = "
                "b.session_id "
                "WHERE length(t.data) <> t.frames * t.columns * 8",
            Severity::kError, out);
    collect(m_db,
            "SELECT 'take ' || t.name || " + bundle +
                ", 'positions hold ' || length(t.positions) || "
                "' bytes where ' || t.frames || ' frames of ' || json_array_length(t.marker_names) "
                "|| ' markers need ' || "
                "(t.frames * json_array_length(t.marker_names) * 12) "
                "FROM mocap_take t JOIN bundle b ON b.id = t.bundle_id JOIN session s ON s.id = "
                "b.session_id "
                "WHERE length(t.positions) <> t.frames * json_array_length(t.marker_names) * 12 "
                "   OR length(t.validity) <> t.frames * json_array_length(t.marker_names)",
            Severity::kError, out);
    collect(
        m_db,
        "SELECT 'fit ' || f.id, 'data does not match ' || f.frames || ' frames of ' || "
        "f.parameters || "
        "' parameters and ' || f.stages || ' stages' FROM fit f "
        "WHERE length(f.values_blob) <> f.frames * f.parameters * 8 "
        "   OR length(f.errors_blob) <> f.frames * f.stages * 8 OR length(f.outcomes) <> f.frames",
        Severity::kError, out);
}

std::size_t CorpusChecker::repair() {
    internal::Scope scope(m_db);
    Statement bundles(m_db, "SELECT id FROM bundle ORDER BY id");
    std::vector<schema::RowId> ids;
    while (bundles.step()) ids.push_back(bundles.int64(0));
    for (const schema::RowId id : ids) m_hierarchy.rebuildDerived(id);
    scope.commit();
    return ids.size();
}

}  // namespace prosodb::db
