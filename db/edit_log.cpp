// db/edit_log.cpp: the edit log in SQL.
#include "db/edit_log.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "db/internal/sqlite.h"
#include "schema/error.h"

namespace prosodb::db {

using internal::Statement;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

namespace {

using nlohmann::json;

std::string logItemName(const json& state) {
    return fmt::format("{} {}", state.value("level", std::string("?")),
                       state.value("id", std::int64_t{0}));
}

// The state's member `key`, or null when it has none.
const json& member(const json& state, const char* key) {
    static const json kNone;
    const auto it = state.find(key);
    return it == state.end() ? kNone : *it;
}

std::string labelText(const json& state) {
    std::string out;
    const json& labels = member(state, "labels");
    if (!labels.is_object()) return out;
    for (auto it = labels.begin(); it != labels.end(); ++it) {
        out += fmt::format("{}'{}'", out.empty() ? "" : " ", it.value().get<std::string>());
    }
    return out;
}

// What changed between two states of one item.
std::string describeItem(const json& before, const json& after) {
    if (before.value("absent", false)) {
        const std::string at = after.contains("point")
                                   ? fmt::format("at {}", after["point"].get<std::int64_t>())
                                   : fmt::format("at {}+{}", after.value("start", std::int64_t{0}),
                                                 after.value("dur", std::int64_t{0}));
        return fmt::format("added {} {} {}", logItemName(after), at, labelText(after));
    }
    if (after.value("absent", false))
        return fmt::format("deleted {} {}", logItemName(before), labelText(before));
    std::vector<std::string> changes;
    for (const char* key : {"start", "dur", "point"}) {
        if (before.contains(key) && after.contains(key) && before[key] != after[key]) {
            changes.push_back(fmt::format("{} {} -> {}", key, before[key].get<std::int64_t>(),
                                          after[key].get<std::int64_t>()));
        }
    }
    if (member(before, "labels") != member(after, "labels")) {
        changes.push_back(fmt::format("label {} -> {}", labelText(before), labelText(after)));
    }
    if (member(before, "links") != member(after, "links")) changes.push_back("links");
    if (changes.empty()) return {};
    return fmt::format("{}: {}", logItemName(before), fmt::join(changes, ", "));
}

// "f0 of 0000/b1: 12 frames 0.512–0.633 s deleted", "fm:2 of 0000/b1: frame 40 at 0.405 s
// 2510 -> 2380 Hz": the track (and column) first, as `prosodb tracks` names it.
std::string describeTrackEdit(const json& after) {
    std::string track = after.value("track", std::string("?"));
    if (after.contains("column") && after["column"].is_number_integer())
        track += fmt::format(":{}", after["column"].get<int>());
    const std::string head = fmt::format("{} of {}", track, after.value("bundle", std::string()));
    const auto first = after.value("first_frame", std::int64_t{0});
    const auto last = after.value("last_frame", std::int64_t{0});
    const double from = after.value("from_s", 0.0);
    const double to = after.value("to_s", 0.0);
    if (after.contains("value")) {
        const json& old = member(after, "old_value");
        return fmt::format("{}: frame {} at {:.3f} s {} -> {:g}", head, first, from,
                           old.is_number() ? fmt::format("{:g}", old.get<double>()) : "missing",
                           after["value"].get<double>());
    }
    const auto n = last - first + 1;
    return fmt::format("{}: {} frame{} {:.3f}–{:.3f} s deleted", head, n, n == 1 ? "" : "s", from,
                       to);
}

}  // namespace

std::string describeEdit(const schema::EditRecord& record) {
    const json before = json::parse(record.before, nullptr, false);
    const json after = json::parse(record.after, nullptr, false);
    if (record.operation.rfind("track-", 0) == 0 && after.is_object())
        return describeTrackEdit(after);
    // Schema edits (db/schema_editor.h) say what they changed themselves.
    if (after.is_object() && after.contains("summary") && after["summary"].is_string())
        return after["summary"].get<std::string>();
    if (!before.is_array() || !after.is_array() || before.size() != after.size())
        return record.operation;
    std::vector<std::string> parts;
    for (std::size_t i = 0; i < before.size(); ++i) {
        if (std::string part = describeItem(before[i], after[i]); !part.empty())
            parts.push_back(std::move(part));
    }
    return parts.empty() ? record.operation : fmt::format("{}", fmt::join(parts, "; "));
}

RowId EditLog::append(const schema::EditRecord& r) {
    if (r.operation.empty() || r.user.empty()) {
        throw Error(ErrorKind::kInvalidArgument, m_db.label(),
                    "an edit needs an operation and a user");
    }
    Statement insert(
        m_db,
        "INSERT INTO edit_log (time, user, bundle_id, operation, before, after, undone) "
        "VALUES (?, ?, ?, ?, ?, ?, ?)");
    insert.bind(1, internal::nowUtc())
        .bind(2, r.user)
        .bind(3, r.bundleId)
        .bind(4, r.operation)
        .bind(5, r.before)
        .bind(6, r.after)
        .bind(7, r.undone ? 1 : 0)
        .run();
    return sqlite3_last_insert_rowid(m_db.handle());
}

namespace {

constexpr const char* kEntryColumns =
    "SELECT id, time, user, bundle_id, operation, before, after, undone FROM edit_log ";

schema::EditRecord readEntry(const Statement& q) {
    return {q.int64(0), q.text(1), q.text(2), q.optInt64(3),
            q.text(4),  q.text(5), q.text(6), q.int64(7) != 0};
}

std::optional<schema::EditRecord> firstEntry(internal::Database& db, const std::string& condition) {
    Statement q(db, kEntryColumns + condition + " LIMIT 1");
    if (!q.step()) return std::nullopt;
    return readEntry(q);
}

}  // namespace

std::optional<schema::EditRecord> EditLog::newestDone() const {
    return firstEntry(m_db, "WHERE undone = 0 ORDER BY id DESC");
}

std::optional<schema::EditRecord> EditLog::oldestUndone() const {
    return firstEntry(m_db, "WHERE undone = 1 ORDER BY id");
}

std::vector<schema::EditRecord> EditLog::entries(std::optional<RowId> bundleId,
                                                 std::size_t limit) const {
    Statement q(m_db,
                std::string("SELECT * FROM (") + kEntryColumns +
                    "WHERE ?1 IS NULL OR bundle_id = ?1 ORDER BY id DESC LIMIT ?2) ORDER BY id");
    q.bind(1, bundleId).bind(2, static_cast<std::int64_t>(limit));
    std::vector<schema::EditRecord> out;
    while (q.step()) out.push_back(readEntry(q));
    return out;
}

void EditLog::setUndone(RowId id, bool undone) {
    Statement update(m_db, "UPDATE edit_log SET undone = ? WHERE id = ?");
    update.bind(1, undone ? 1 : 0).bind(2, id).run();
    if (sqlite3_changes(m_db.handle()) == 0) {
        throw Error(ErrorKind::kNotFound, m_db.label(), fmt::format("no edit with id {}", id));
    }
}

void EditLog::discardUndone() {
    m_db.exec("DELETE FROM edit_log WHERE undone = 1");
}

}  // namespace prosodb::db
