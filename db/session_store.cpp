// db/session_store.cpp: speakers, sessions and bundles in SQL.
#include "db/session_store.h"

#include <fmt/format.h>

#include "db/internal/sqlite.h"
#include "schema/error.h"

namespace prosodb::db {

using internal::Statement;
using schema::Error;
using schema::ErrorKind;
using schema::RowId;

namespace {

constexpr const char* kSessionColumns =
    "SELECT s.id, s.name, s.speaker_id, ifnull(p.name, ''), s.condition, s.repetition, s.metadata "
    "FROM session s LEFT JOIN speaker p ON p.id = s.speaker_id ";

schema::Session readSession(const Statement& q) {
    schema::Session s;
    s.id = q.int64(0);
    s.name = q.text(1);
    s.speakerId = q.optInt64(2);
    s.speakerName = q.text(3);
    s.condition = q.text(4);
    s.repetition = static_cast<int>(q.int64(5));
    s.metadata = q.text(6);
    return s;
}

constexpr const char* kBundleColumns =
    "SELECT b.id, b.session_id, s.name, b.name, ifnull(b.media_path, ''), b.media_blob IS NOT "
    "NULL, "
    "b.media_format, b.media_size, b.media_sha256, b.sample_rate, b.samples, b.channels, "
    "ifnull(b.prompt, '') FROM bundle b JOIN session s ON s.id = b.session_id ";

schema::Bundle readBundle(const Statement& q) {
    schema::Bundle b;
    b.id = q.int64(0);
    b.sessionId = q.int64(1);
    b.sessionName = q.text(2);
    b.name = q.text(3);
    b.media.path = q.text(4);
    b.media.embedded = q.int64(5) != 0;
    b.media.format = q.text(6);
    b.media.size = q.int64(7);
    b.media.sha256 = q.text(8);
    b.sampleRate = q.real(9);
    b.samples = q.int64(10);
    b.channels = static_cast<int>(q.int64(11));
    b.prompt = q.text(12);
    return b;
}

}  // namespace

RowId SessionStore::ensureSpeaker(const std::string& name) {
    if (name.empty())
        throw Error(ErrorKind::kInvalidArgument, m_db.label(), "speaker name is empty");
    Statement find(m_db, "SELECT id FROM speaker WHERE name = ?");
    if (find.bind(1, name).step()) return find.int64(0);
    Statement insert(m_db, "INSERT INTO speaker (name) VALUES (?)");
    insert.bind(1, name).run();
    return sqlite3_last_insert_rowid(m_db.handle());
}

std::vector<schema::Speaker> SessionStore::speakers() const {
    Statement q(m_db, "SELECT id, name, metadata FROM speaker ORDER BY name");
    std::vector<schema::Speaker> out;
    while (q.step()) out.push_back({q.int64(0), q.text(1), q.text(2)});
    return out;
}

void SessionStore::setSpeakerMetadata(std::span<const schema::Speaker> speakers, bool addUnknown) {
    internal::Scope scope(m_db);
    for (const schema::Speaker& speaker : speakers) {
        if (speaker.name.empty())
            throw Error(ErrorKind::kInvalidArgument, m_db.label(), "speaker name is empty");
        if (speaker.metadata.empty() || speaker.metadata.front() != '{')
            throw Error(ErrorKind::kInvalidArgument, m_db.label(),
                        fmt::format("speaker {}: metadata {:?} is not a JSON object", speaker.name,
                                    speaker.metadata));
        Statement find(m_db, "SELECT id FROM speaker WHERE name = ?");
        RowId id = 0;
        if (find.bind(1, speaker.name).step())
            id = find.int64(0);
        else if (addUnknown)
            id = ensureSpeaker(speaker.name);
        else
            throw Error(ErrorKind::kNotFound, m_db.label(),
                        fmt::format("no speaker {} in the corpus", speaker.name));
        Statement update(m_db, "UPDATE speaker SET metadata = ? WHERE id = ?");
        update.bind(1, speaker.metadata).bind(2, id).run();
    }
    scope.commit();
}

RowId SessionStore::addSession(const schema::Session& session) {
    if (session.name.empty()) {
        throw Error(ErrorKind::kInvalidArgument, m_db.label(), "session name is empty");
    }
    if (session.repetition < 1) {
        throw Error(
            ErrorKind::kInvalidArgument, m_db.label(),
            fmt::format("session {}: repetition {} is below 1", session.name, session.repetition));
    }
    if (findSession(session.name)) {
        throw Error(ErrorKind::kConflict, m_db.label(),
                    fmt::format("session {} exists already", session.name));
    }
    internal::Scope scope(m_db);
    std::optional<RowId> speaker = session.speakerId;
    if (!session.speakerName.empty()) speaker = ensureSpeaker(session.speakerName);
    Statement insert(m_db,
                     "INSERT INTO session (name, speaker_id, condition, repetition, metadata) "
                     "VALUES (?, ?, ?, ?, ?)");
    insert.bind(1, session.name)
        .bind(2, speaker)
        .bind(3, session.condition.empty() ? std::string("normal") : session.condition)
        .bind(4, session.repetition)
        .bind(5, session.metadata)
        .run();
    const RowId id = sqlite3_last_insert_rowid(m_db.handle());
    scope.commit();
    return id;
}

std::optional<schema::Session> SessionStore::findSession(const std::string& name) const {
    Statement q(m_db, std::string(kSessionColumns) + "WHERE s.name = ?");
    if (!q.bind(1, name).step()) return std::nullopt;
    return readSession(q);
}

std::vector<schema::Session> SessionStore::sessions() const {
    Statement q(m_db, std::string(kSessionColumns) + "ORDER BY s.name");
    std::vector<schema::Session> out;
    while (q.step()) out.push_back(readSession(q));
    return out;
}

RowId SessionStore::addBundle(const schema::Bundle& b,
                              std::span<const std::uint8_t> embeddedBytes) {
    const std::string where = fmt::format("{}: bundle {}", m_db.label(), b.name);
    if (b.name.empty())
        throw Error(ErrorKind::kInvalidArgument, m_db.label(), "bundle name is empty");
    if (!(b.sampleRate > 0)) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("sample rate {} Hz is not positive", b.sampleRate));
    }
    if (b.channels < 1) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{} channels; a bundle needs at least 1", b.channels));
    }
    if (b.samples < 0) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    fmt::format("{} samples is negative", b.samples));
    }
    if (!b.media.embedded && b.media.path.empty()) {
        throw Error(ErrorKind::kInvalidArgument, where,
                    "media has neither a path nor embedded bytes");
    }
    Statement owner(m_db, "SELECT name FROM session WHERE id = ?");
    if (!owner.bind(1, b.sessionId).step()) {
        throw Error(ErrorKind::kNotFound, where, fmt::format("no session with id {}", b.sessionId));
    }
    const std::string sessionName = owner.text(0);
    Statement dup(m_db, "SELECT 1 FROM bundle WHERE session_id = ? AND name = ?");
    if (dup.bind(1, b.sessionId).bind(2, b.name).step()) {
        throw Error(ErrorKind::kConflict, where,
                    fmt::format("session {} has a bundle {} already", sessionName, b.name));
    }
    Statement insert(m_db,
                     "INSERT INTO bundle (session_id, name, media_path, media_format, media_size, "
                     "media_sha256, media_blob, sample_rate, samples, channels, prompt) "
                     "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    insert.bind(1, b.sessionId).bind(2, b.name);
    if (b.media.embedded) {
        insert.bindNull(3).bindBlob(7, embeddedBytes);
    } else {
        insert.bind(3, b.media.path).bindNull(7);
    }
    insert.bind(4, b.media.format)
        .bind(5, b.media.size)
        .bind(6, b.media.sha256)
        .bind(8, b.sampleRate)
        .bind(9, b.samples)
        .bind(10, b.channels);
    if (b.prompt.empty()) {
        insert.bindNull(11);
    } else {
        insert.bind(11, b.prompt);
    }
    insert.run();
    return sqlite3_last_insert_rowid(m_db.handle());
}

void SessionStore::setPrompt(RowId bundleId, const std::string& prompt) {
    Statement update(m_db, "UPDATE bundle SET prompt = ? WHERE id = ?");
    if (prompt.empty()) {
        update.bindNull(1);
    } else {
        update.bind(1, prompt);
    }
    update.bind(2, bundleId).run();
    if (sqlite3_changes(m_db.handle()) == 0) {
        throw Error(ErrorKind::kNotFound, m_db.label(),
                    fmt::format("no bundle with id {}", bundleId));
    }
}

std::optional<schema::Bundle> SessionStore::findBundle(const std::string& session,
                                                       const std::string& name) const {
    Statement q(m_db, std::string(kBundleColumns) + "WHERE s.name = ? AND b.name = ?");
    if (!q.bind(1, session).bind(2, name).step()) return std::nullopt;
    return readBundle(q);
}

schema::Bundle SessionStore::bundle(RowId id) const {
    Statement q(m_db, std::string(kBundleColumns) + "WHERE b.id = ?");
    if (!q.bind(1, id).step()) {
        throw Error(ErrorKind::kNotFound, m_db.label(), fmt::format("no bundle with id {}", id));
    }
    return readBundle(q);
}

std::vector<schema::Bundle> SessionStore::bundles(std::optional<RowId> sessionId) const {
    Statement q(m_db, std::string(kBundleColumns) +
                          "WHERE ?1 IS NULL OR b.session_id = ?1 ORDER BY s.name, b.name");
    q.bind(1, sessionId);
    std::vector<schema::Bundle> out;
    while (q.step()) out.push_back(readBundle(q));
    return out;
}

std::vector<std::uint8_t> SessionStore::embeddedMedia(RowId bundleId) const {
    Statement q(m_db, "SELECT media_blob FROM bundle WHERE id = ?");
    if (!q.bind(1, bundleId).step()) {
        throw Error(ErrorKind::kNotFound, m_db.label(),
                    fmt::format("no bundle with id {}", bundleId));
    }
    return q.blob(0);
}

void SessionStore::removeBundle(RowId bundleId) {
    internal::Scope scope(m_db);
    Statement del(m_db, "DELETE FROM bundle WHERE id = ?");
    del.bind(1, bundleId).run();
    if (sqlite3_changes(m_db.handle()) == 0) {
        throw Error(ErrorKind::kNotFound, m_db.label(),
                    fmt::format("no bundle with id {}", bundleId));
    }
    scope.commit();
}

}  // namespace prosodb::db
