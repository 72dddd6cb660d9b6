-- 0004_track_corrections.sql: hand corrections of tracks kept beside the original (schema version 4).

-- A hand-corrected version of a track: all its values after one edit (frames deleted, a value
-- moved), made by the edit-log entry edit_id. The row in `track` (version 0) is never changed by
-- an edit. A track's current version is its highest whose edit is not undone, else 0; discarding
-- undone edits (a new edit after undo) deletes their versions with them, and replacing the track
-- (analyse --force, a re-import) deletes all its versions.
CREATE TABLE track_version (
    id        INTEGER PRIMARY KEY,
    track_id  INTEGER NOT NULL REFERENCES track(id) ON DELETE CASCADE,
    version   INTEGER NOT NULL CHECK (version >= 1),
    edit_id   INTEGER NOT NULL REFERENCES edit_log(id) ON DELETE CASCADE,
    data      BLOB NOT NULL,          -- frames × columns little-endian float64, as track.data
    created   TEXT NOT NULL,          -- ISO 8601 UTC
    UNIQUE (track_id, version)
);
CREATE INDEX track_version_edit ON track_version(edit_id);
