// db/session_store.h: speakers, sessions and bundles of a corpus.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "schema/session.h"

namespace prosodb::db {

namespace internal {
class Database;
}

// Reached through Corpus::sessions(). Each write is atomic by itself and joins the enclosing
// Transaction when there is one.
class SessionStore {
public:
    explicit SessionStore(internal::Database& db) : m_db(db) {}

    // The speaker's id, adding the speaker when new. name must not be empty.
    schema::RowId ensureSpeaker(const std::string& name);
    std::vector<schema::Speaker> speakers() const;
    // Replaces the metadata (a JSON object's text, stored as given) of each named speaker, all
    // in one transaction. A name the corpus lacks is added when addUnknown is set; otherwise it
    // is refused (kNotFound naming it) and nothing changes. kInvalidArgument for an empty name
    // or metadata that does not start with '{'.
    void setSpeakerMetadata(std::span<const schema::Speaker> speakers, bool addUnknown);

    // Adds a session; kConflict when the name is taken, kInvalidArgument when the name is
    // empty or the repetition is below 1. speakerName, when set, names the speaker (added when
    // new).
    schema::RowId addSession(const schema::Session& session);
    std::optional<schema::Session> findSession(const std::string& name) const;
    std::vector<schema::Session> sessions() const;

    // Adds a bundle to bundle.sessionId. media.embedded requires `embeddedBytes` (the file's
    // bytes); otherwise media.path is stored. kConflict when the session has a bundle of
    // that name, kInvalidArgument for a non-positive rate or channel count.
    schema::RowId addBundle(const schema::Bundle& bundle,
                            std::span<const std::uint8_t> embeddedBytes = {});
    std::optional<schema::Bundle> findBundle(const std::string& session,
                                             const std::string& name) const;
    schema::Bundle bundle(schema::RowId id) const;  // kNotFound when there is none.
    // All bundles ordered by session and name; only the session's when sessionId is set.
    std::vector<schema::Bundle> bundles(
        std::optional<schema::RowId> sessionId = std::nullopt) const;
    // The embedded media bytes of a bundle; empty when its media is a file.
    std::vector<std::uint8_t> embeddedMedia(schema::RowId bundleId) const;
    // Sets the text the bundle's speaker read (schema::Bundle::prompt); empty clears it.
    // kNotFound when there is no such bundle.
    void setPrompt(schema::RowId bundleId, const std::string& prompt);
    // Removes a bundle with its items, tracks, takes and fits. kNotFound when there is none.
    void removeBundle(schema::RowId bundleId);

private:
    internal::Database& m_db;
};

}  // namespace prosodb::db
