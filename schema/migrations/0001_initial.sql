-- 0001_initial.sql: the whole prosodb data model (DESIGN.md §3), schema version 1.
-- Times are integer sample positions at the bundle's audio rate, as in emuDB.

CREATE TABLE corpus_meta (
    key   TEXT PRIMARY KEY,          -- name, uuid, created, tool_version
    value TEXT NOT NULL
) WITHOUT ROWID;

CREATE TABLE speaker (
    id       INTEGER PRIMARY KEY,
    name     TEXT NOT NULL UNIQUE,
    metadata TEXT NOT NULL DEFAULT '{}' -- free JSON object
);

CREATE TABLE session (
    id         INTEGER PRIMARY KEY,
    name       TEXT NOT NULL UNIQUE,
    speaker_id INTEGER REFERENCES speaker(id) ON DELETE RESTRICT,
    condition  TEXT NOT NULL DEFAULT 'normal', -- normal, loud, soft, fast, slow, or any other word
    repetition INTEGER NOT NULL DEFAULT 1 CHECK (repetition >= 1),
    metadata   TEXT NOT NULL DEFAULT '{}'
);

CREATE TABLE bundle (
    id           INTEGER PRIMARY KEY,
    session_id   INTEGER NOT NULL REFERENCES session(id) ON DELETE CASCADE,
    name         TEXT NOT NULL,
    media_path   TEXT,                -- relative to the corpus file's folder; NULL when embedded
    media_format TEXT NOT NULL,       -- "WAV (Microsoft) / Signed 16 bit PCM"
    media_size   INTEGER NOT NULL CHECK (media_size >= 0),   -- bytes
    media_sha256 TEXT NOT NULL,       -- lower-case hex
    media_blob   BLOB,                -- the file's bytes when imported with --embed
    sample_rate  REAL NOT NULL CHECK (sample_rate > 0),      -- Hz
    samples      INTEGER NOT NULL CHECK (samples >= 0),      -- frames per channel
    channels     INTEGER NOT NULL CHECK (channels >= 1),
    UNIQUE (session_id, name),
    CHECK ((media_path IS NULL) <> (media_blob IS NULL))
);

-- The hierarchy's definitions, as in emuDB's _DBconfig.json.
CREATE TABLE level_def (
    id       INTEGER PRIMARY KEY,
    name     TEXT NOT NULL UNIQUE,
    type     TEXT NOT NULL CHECK (type IN ('ITEM', 'SEGMENT', 'EVENT')),
    position INTEGER NOT NULL UNIQUE
);

CREATE TABLE attribute_def (
    id       INTEGER PRIMARY KEY,
    level_id INTEGER NOT NULL REFERENCES level_def(id) ON DELETE CASCADE,
    name     TEXT NOT NULL,
    type     TEXT NOT NULL DEFAULT 'STRING' CHECK (type IN ('STRING')),
    position INTEGER NOT NULL,       -- 0 is the level's own attribute, named as the level
    UNIQUE (level_id, name),
    UNIQUE (level_id, position)
);

CREATE TABLE legal_label (
    attribute_id INTEGER NOT NULL REFERENCES attribute_def(id) ON DELETE CASCADE,
    value        TEXT NOT NULL,
    PRIMARY KEY (attribute_id, value)
);  -- a rowid table: its rowid keeps the definition's order

-- A label group belongs to one attribute, or to the whole database when attribute_id is NULL.
CREATE TABLE label_group (
    id           INTEGER PRIMARY KEY,
    attribute_id INTEGER REFERENCES attribute_def(id) ON DELETE CASCADE,
    name         TEXT NOT NULL
);
CREATE UNIQUE INDEX label_group_name ON label_group (ifnull(attribute_id, 0), name);

CREATE TABLE label_group_value (
    group_id INTEGER NOT NULL REFERENCES label_group(id) ON DELETE CASCADE,
    value    TEXT NOT NULL,
    PRIMARY KEY (group_id, value)
);  -- a rowid table: its rowid keeps the group's order

CREATE TABLE link_def (
    id             INTEGER PRIMARY KEY,
    super_level_id INTEGER NOT NULL REFERENCES level_def(id) ON DELETE CASCADE,
    sub_level_id   INTEGER NOT NULL REFERENCES level_def(id) ON DELETE CASCADE,
    type           TEXT NOT NULL CHECK (type IN ('ONE_TO_MANY', 'MANY_TO_MANY', 'ONE_TO_ONE')),
    UNIQUE (super_level_id, sub_level_id),
    CHECK (super_level_id <> sub_level_id)
);

-- Items: sample_start/sample_dur for SEGMENT, sample_point for EVENT; for ITEM levels
-- derived_start/derived_end (inclusive first and last sample) are kept from the time-bearing
-- descendants, NULL when there are none.
CREATE TABLE item (
    id            INTEGER PRIMARY KEY,
    bundle_id     INTEGER NOT NULL REFERENCES bundle(id) ON DELETE CASCADE,
    level_id      INTEGER NOT NULL REFERENCES level_def(id) ON DELETE RESTRICT,
    local_id      INTEGER NOT NULL,  -- the bundle-local id kept from the source (_annot.json "id")
    seq_idx       INTEGER NOT NULL CHECK (seq_idx >= 0),
    sample_start  INTEGER CHECK (sample_start >= 0),
    sample_dur    INTEGER CHECK (sample_dur >= 0),
    sample_point  INTEGER CHECK (sample_point >= 0),
    derived_start INTEGER,
    derived_end   INTEGER,
    UNIQUE (bundle_id, local_id),
    UNIQUE (level_id, bundle_id, seq_idx)
);

CREATE TABLE label (
    item_id      INTEGER NOT NULL REFERENCES item(id) ON DELETE CASCADE,
    attribute_id INTEGER NOT NULL REFERENCES attribute_def(id) ON DELETE RESTRICT,
    value        TEXT NOT NULL,
    PRIMARY KEY (item_id, attribute_id)
) WITHOUT ROWID;
CREATE INDEX label_value ON label (attribute_id, value);

CREATE TABLE link (
    from_id INTEGER NOT NULL REFERENCES item(id) ON DELETE CASCADE,  -- the dominating item
    to_id   INTEGER NOT NULL REFERENCES item(id) ON DELETE CASCADE,
    label   TEXT,
    PRIMARY KEY (from_id, to_id)
) WITHOUT ROWID;
CREATE INDEX link_to ON link (to_id, from_id);

-- The transitive closure of link, kept by db/ so that domination across levels is one join.
CREATE TABLE dominance (
    ancestor_id   INTEGER NOT NULL REFERENCES item(id) ON DELETE CASCADE,
    descendant_id INTEGER NOT NULL REFERENCES item(id) ON DELETE CASCADE,
    PRIMARY KEY (ancestor_id, descendant_id)
) WITHOUT ROWID;
CREATE INDEX dominance_descendant ON dominance (descendant_id, ancestor_id);

-- Tracks: F0, intensity, imported SSFF tracks. data holds frames × columns little-endian
-- values of the given type, row-major.
CREATE TABLE track (
    id          INTEGER PRIMARY KEY,
    bundle_id   INTEGER NOT NULL REFERENCES bundle(id) ON DELETE CASCADE,
    name        TEXT NOT NULL,
    start_time  REAL NOT NULL,        -- seconds, time of frame 0
    frame_rate  REAL NOT NULL CHECK (frame_rate > 0),  -- Hz
    frames      INTEGER NOT NULL CHECK (frames >= 0),
    columns     INTEGER NOT NULL CHECK (columns >= 1),
    value_type  TEXT NOT NULL CHECK (value_type IN ('FLOAT', 'DOUBLE', 'SHORT', 'LONG', 'BYTE', 'CHAR')),
    unit        TEXT NOT NULL DEFAULT '',
    algorithm   TEXT NOT NULL DEFAULT '',  -- "praat-ac", "ssff-import"
    settings    TEXT NOT NULL DEFAULT '{}', -- JSON of the parameters that made it
    data        BLOB NOT NULL,
    created     TEXT NOT NULL,
    UNIQUE (bundle_id, name)
);

-- Motion-capture takes: frames × markers × 3 float32 in mm, validity one byte per frame × marker.
CREATE TABLE mocap_take (
    id             INTEGER PRIMARY KEY,
    bundle_id      INTEGER NOT NULL REFERENCES bundle(id) ON DELETE CASCADE,
    name           TEXT NOT NULL,
    source_file    TEXT NOT NULL DEFAULT '',
    source_take_id INTEGER REFERENCES mocap_take(id) ON DELETE CASCADE, -- for derived takes
    derivation     TEXT NOT NULL DEFAULT '',   -- "", "head-aligned", "filtered", ...
    frame_rate     REAL NOT NULL CHECK (frame_rate > 0),
    frames         INTEGER NOT NULL CHECK (frames >= 0),
    marker_names   TEXT NOT NULL,               -- JSON array
    audio_offset   REAL NOT NULL DEFAULT 0,     -- seconds; frame f is at offset + f / rate
    positions      BLOB NOT NULL,
    validity       BLOB NOT NULL,
    transforms     BLOB,                        -- frames × 12 float64 (R row-major, t) for derived takes
    residuals      BLOB,                        -- frames float32, mm
    settings       TEXT NOT NULL DEFAULT '{}',
    created        TEXT NOT NULL,
    UNIQUE (bundle_id, name)
);

CREATE TABLE rig (
    id      INTEGER PRIMARY KEY,
    name    TEXT NOT NULL UNIQUE,
    json    TEXT NOT NULL,
    sha256  TEXT NOT NULL,
    created TEXT NOT NULL
);

-- Fits: per-frame parameters (frames × parameters float64) and per-frame error after each solver
-- stage (frames × stages float64, mm), the solver outcome per frame (one byte each).
CREATE TABLE fit (
    id          INTEGER PRIMARY KEY,
    take_id     INTEGER NOT NULL REFERENCES mocap_take(id) ON DELETE CASCADE,
    rig_id      INTEGER NOT NULL REFERENCES rig(id) ON DELETE RESTRICT,
    method      TEXT NOT NULL,           -- "lm", "grid"
    settings    TEXT NOT NULL DEFAULT '{}',
    frames      INTEGER NOT NULL CHECK (frames >= 0),
    parameters  INTEGER NOT NULL CHECK (parameters >= 1),
    stages      INTEGER NOT NULL CHECK (stages >= 1),
    values_blob BLOB NOT NULL,
    errors_blob BLOB NOT NULL,
    outcomes    BLOB NOT NULL,
    noise_floor REAL,                    -- mm
    created     TEXT NOT NULL
);

-- Every boundary or label edit, so that undo and redo survive a restart.
CREATE TABLE edit_log (
    id        INTEGER PRIMARY KEY,
    time      TEXT NOT NULL,             -- ISO 8601 UTC
    user      TEXT NOT NULL,
    bundle_id INTEGER REFERENCES bundle(id) ON DELETE CASCADE,
    operation TEXT NOT NULL,             -- "move-boundary", "set-label", ...
    before    TEXT NOT NULL,             -- JSON
    after     TEXT NOT NULL,             -- JSON
    undone    INTEGER NOT NULL DEFAULT 0 CHECK (undone IN (0, 1))
);
