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

// What an edit that creates an item returns: the edit-log entry and the new item's local id
// (one more than the bundle's largest).
struct NewItem {
    schema::RowId edit = 0;
    std::int64_t localId = 0;
};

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
    schema::RowId moveBoundary(schema::RowId bundleId,
                               const std::string& level,
                               std::int64_t localId,
                               BoundarySide side,
                               std::int64_t sample);
    // Moves an EVENT to samplePoint; refused when it would pass a neighbouring event or leave the
    // audio.
    schema::RowId moveEvent(schema::RowId bundleId,
                            const std::string& level,
                            std::int64_t localId,
                            std::int64_t samplePoint);
    // Sets one label; attribute defaults to the level's own. Legal labels are enforced.
    schema::RowId setLabel(schema::RowId bundleId,
                           const std::string& level,
                           std::int64_t localId,
                           const std::string& attribute,
                           const std::string& value);

    // Splits a SEGMENT at `sample`, which becomes the first sample of a new item after it,
    // labelled `label` on the level's own attribute. The new item gets the parents of the split
    // one (per link definition), and the split item's time-bearing children from `sample` on.
    // Refused when either part would last less than 2 samples, or a ONE_TO_ONE link would give a
    // parent a second child.
    NewItem splitSegment(schema::RowId bundleId,
                         const std::string& level,
                         std::int64_t localId,
                         std::int64_t sample,
                         const std::string& label);
    // Deletes the boundary between a SEGMENT and the next one, which must be contiguous: the item
    // grows over its neighbour, which is deleted, and takes its children and (MANY_TO_MANY) its
    // parents. label (default: the two labels joined, as the EMU-webApp does) is the merged
    // item's. Refused when there is no contiguous next item or the two have different parents
    // on a ONE_TO_MANY or ONE_TO_ONE link.
    schema::RowId mergeSegments(schema::RowId bundleId,
                                const std::string& level,
                                std::int64_t localId,
                                const std::optional<std::string>& label = std::nullopt);
    // Adds an EVENT at samplePoint labelled `label`, linked per link definition to the item of
    // the level above whose span holds the point. Refused outside the audio.
    NewItem addEvent(schema::RowId bundleId,
                     const std::string& level,
                     std::int64_t samplePoint,
                     const std::string& label);
    // Deletes an EVENT with its links; refused when it dominates other items.
    schema::RowId deleteEvent(schema::RowId bundleId,
                              const std::string& level,
                              std::int64_t localId);

    // Reverts the newest edit not yet undone, or returns nullopt when there is none. The log is
    // one history for the whole corpus: the edit may be a track correction (db/track_editor.h).
    std::optional<schema::EditRecord> undo();
    // Re-applies the oldest undone edit, or returns nullopt when there is none.
    std::optional<schema::EditRecord> redo();

private:
    // Replays expected -> target (edit-log JSON) onto the bundle and writes it, validated whole.
    void replay(schema::RowId bundleId,
                const std::string& expected,
                const std::string& target,
                const std::string& where);
    // Replays before -> after and logs the edit, dropping the undone entries.
    schema::RowId apply(schema::RowId bundleId,
                        const std::string& operation,
                        const std::string& before,
                        const std::string& after,
                        const std::string& where);

    Corpus& m_corpus;
    std::string m_user;
};

}  // namespace prosodb::db
