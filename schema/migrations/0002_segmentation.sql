-- 0002_segmentation.sql: what segmenting recordings from their prompts keeps (schema version 2).

-- The text a bundle's speaker read (a prompt list's line); NULL when none is known.
ALTER TABLE bundle ADD COLUMN prompt TEXT;

-- How sure the aligner was of the boundary at an item's start (SEGMENT) or point (EVENT), in
-- [0, 1]; NULL for boundaries no aligner placed, or that a person has since moved.
ALTER TABLE item ADD COLUMN confidence REAL CHECK (confidence IS NULL OR (confidence >= 0 AND confidence <= 1));
