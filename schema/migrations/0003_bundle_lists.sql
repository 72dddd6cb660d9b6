-- 0003_bundle_lists.sql: who annotates which bundle, how far they are, and their comments
-- (schema version 3), as emuR's bundle lists keep them.

-- The annotator a bundle is assigned to (NULL: nobody) and its state of work.
ALTER TABLE bundle ADD COLUMN annotator TEXT CHECK (annotator IS NULL OR annotator <> '');
ALTER TABLE bundle ADD COLUMN status TEXT NOT NULL DEFAULT 'todo'
    CHECK (status IN ('todo', 'in progress', 'finished'));

-- Comments on a bundle, oldest first; position_s is where in the bundle it points (seconds), if
-- anywhere.
CREATE TABLE bundle_comment (
    id         INTEGER PRIMARY KEY,
    bundle_id  INTEGER NOT NULL REFERENCES bundle(id) ON DELETE CASCADE,
    time       TEXT NOT NULL,     -- ISO 8601 UTC
    author     TEXT NOT NULL CHECK (author <> ''),
    text       TEXT NOT NULL CHECK (text <> ''),
    position_s REAL CHECK (position_s IS NULL OR position_s >= 0)
);
CREATE INDEX bundle_comment_bundle ON bundle_comment (bundle_id, id);
