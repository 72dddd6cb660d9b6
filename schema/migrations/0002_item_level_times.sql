-- 0002_item_level_times.sql: schema version 2, each level's items in order with every column a
-- query's result row needs, so that Start/Medial/End read their result items in the same range
-- scan that finds them, instead of a second read of each (docs/benchmarks.md, EQL queries).
-- The unique (level_id, bundle_id, seq_idx) of version 1 stays: it is the constraint.
CREATE INDEX item_level_times ON item (level_id, bundle_id, seq_idx, local_id, sample_start, sample_dur,
                                       sample_point, derived_start, derived_end);
