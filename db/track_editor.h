// db/track_editor.h: hand corrections of F0 and formant tracks (frames deleted, a value moved),
// each stored as a new version of the track beside the original and logged for undo and redo.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "schema/edit.h"
#include "schema/session.h"

namespace prosodb::db {

class Corpus;

// What a track edit did: its edit-log entry, the version it made and the frames it changed.
struct TrackEdit {
    schema::RowId edit = 0;
    std::int64_t version = 0;     // >= 1.
    std::int64_t firstFrame = 0;  // Inclusive, 0-based.
    std::int64_t lastFrame = 0;
};

// Every edit is one transaction: the track's current version (TrackStore::find) is copied, the
// change made to the copy, which is stored as the next version, and an edit-log entry
// ("track-delete-frames", "track-set-value") records the versions before and after. The original
// (version 0) and earlier versions are never changed. Undo and redo go through
// AnnotationEditor::undo/redo, which replay track entries by switching the current version back
// and forth (kConflict when the track has changed since, e.g. replaced by analyse --force). A new
// edit discards the undone entries and their versions. Refusals (kNotFound for a missing track,
// kInvalidArgument for a time outside the track, a column out of range or a bad value) name the
// bundle and track and leave the corpus unchanged.
class TrackEditor {
public:
    // user names who edits (non-empty), as recorded in the log.
    TrackEditor(Corpus& corpus, std::string user);

    // Marks the frames whose times (start + k / rate) lie in [fromS, toS] seconds missing
    // (schema::missingTrackValue: 0 Hz for F0, NaN for prosodb's formants), in one 0-based column
    // (a spurious F3 is column 2 of fm) or, when column is nullopt, in all. Refused when
    // fromS > toS, either is not finite, or no frame lies in the range.
    TrackEdit deleteFrames(schema::RowId bundleId,
                           const std::string& track,
                           double fromS,
                           double toS,
                           std::optional<int> column = std::nullopt);
    // Sets the value of the frame nearest timeS in one 0-based column (a point moved). Refused
    // when timeS is more than half a frame outside the track, or the value is not finite, or is
    // not positive on an F0 track (0 Hz would mean unvoiced: delete the frame instead).
    TrackEdit setValue(schema::RowId bundleId,
                       const std::string& track,
                       double timeS,
                       double value,
                       int column = 0);

private:
    Corpus& m_corpus;
    std::string m_user;
};

// True for the edit-log entries TrackEditor writes (operations "track-...").
bool isTrackEdit(const schema::EditRecord& record);

// Undoes (undo) or redoes a track entry inside the caller's transaction: checks that the track's
// current version is the entry's after (undo) or before (redo) version, kConflict naming `where`
// when not. The caller then marks the entry undone or done, which makes the other version current.
void checkTrackReplay(Corpus& corpus,
                      const schema::EditRecord& record,
                      bool undo,
                      const std::string& where);

}  // namespace prosodb::db
