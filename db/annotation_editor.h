// db/annotation_editor.h: validated boundary, event and label edits with a persistent undo/redo.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "schema/edit.h"
#include "schema/hierarchy.h"

namespace prosodb::db {

class Corpus;

enum class BoundarySide { kStart, kEnd };

// Every edit is one transaction holding both the change and its edit-log entry, so a crash
// leaves the corpus before or after the edit, never between. The entry's before and after
// are the states of the items the edit touched (level, id, times, labels), so that undo and
// redo replay them and refuse (kConflict) when the items have changed since. A new edit
// discards the undone entries, as in every editor. ITEM-level times and the dominance
// closure follow from the store's own maintenance. Refusals (kInvalidArgument, kNotFound)
// name the bundle, level and item and leave the corpus unchanged.
class AnnotationEditor {
public:
    // user names who edits (non-empty), as recorded in the log.
    AnnotationEditor(Corpus& corpus, std::string user);

    // Moves the start or end boundary of a SEGMENT to `sample`, the first sample after the
    // boundary (so a segment ending there has its last sample at sample - 1). A neighbour
    // sharing the boundary (contiguous: no gap between the two) moves with it. Refused when a
    // segment would last less than 2 samples, cross a neighbour, or leave the audio.
    schema::RowId moveBoundary(schema::RowId bundleId, const std::string& level, std::int64_t localId,
                               BoundarySide side, std::int64_t sample);
    // Moves an EVENT to samplePoint; refused when it would pass a neighbouring event or leave the audio.
    schema::RowId moveEvent(schema::RowId bundleId, const std::string& level, std::int64_t localId,
                            std::int64_t samplePoint);
    // Sets one label; attribute defaults to the level's own. Legal labels are enforced.
    schema::RowId setLabel(schema::RowId bundleId, const std::string& level, std::int64_t localId,
                           const std::string& attribute, const std::string& value);

    // Reverts the newest edit not yet undone, or returns nullopt when there is none.
    std::optional<schema::EditRecord> undo();
    // Re-applies the oldest undone edit, or returns nullopt when there is none.
    std::optional<schema::EditRecord> redo();

private:
    schema::RowId record(schema::RowId bundleId, const std::string& operation, const std::string& before,
                         const std::string& after);

    Corpus& m_corpus;
    std::string m_user;
};

}  // namespace prosodb::db
