// app/analysis/synthetic_mark.h: whether a take, a fit or a compared curve comes from synthetic
// motion capture (prosodb synth-mocap), so that whatever shows it can say so.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/analysis/group_comparison.h"
#include "app/analysis/viseme_library.h"
#include "db/corpus.h"
#include "db/take_store.h"

namespace prosodb::analysis {

// Every point description of a synthetic C3D starts with this word, so that readers can tell
// a synthesised take from a capture (see pipeline::syntheticNote).
inline constexpr const char* kSyntheticMark = "SYNTHETIC";

// The settings member that marks a synthetic take or fit; its value is the synthesis note
// (syntheticNote of the C3D: "SYNTHETIC: prosodb synth-mocap, rig …, seed …").
inline constexpr const char* kSyntheticSetting = "synthetic";

// Every marker put on synthetic data (text outputs, figures, the studio's banners) starts with
// these words, so that a reader (and a test) finds them.
inline constexpr const char* kSyntheticDataMarker = "SYNTHETIC motion capture";

// "SYNTHETIC motion capture (prosodb synth-mocap, rig default, …), not a recording": the
// marker with `note` (a synthesis note, settingsSyntheticNote) less its leading "SYNTHETIC:";
// without details left, "SYNTHETIC motion capture, not a recording".
std::string syntheticMarkerText(const std::string& note);

// The note of a take's or fit's settings JSON; nullopt without one, or for settings that are
// not a JSON object.
std::optional<std::string> settingsSyntheticNote(const std::string& settings);

// `settings` (a JSON object; anything else is taken as {}) with the note set, or unchanged
// without a note.
std::string withSyntheticNote(const std::string& settings, const std::optional<std::string>& note);

// The note of take `takeId` among `takes`: its own, else that of the take it was derived from,
// and so on up the sources (derived takes of corpora made before align kept the mark carry it
// only on their raw take). nullopt for a capture, and for a take not among `takes`.
std::optional<std::string> takeSyntheticNote(const std::vector<db::TakeSummary>& takes,
                                             schema::RowId takeId);
// The same over all the corpus's takes.
std::optional<std::string> takeSyntheticNote(db::Corpus& corpus, schema::RowId takeId);
// The note of the first of a bundle's takes that is synthetic; nullopt when none is.
std::optional<std::string> bundleSyntheticNote(db::Corpus& corpus, schema::RowId bundleId);
// The note of the first of the library's fits that is synthetic: its settings', else its
// take's (takeSyntheticNote); nullopt when none is. Corpus errors propagate.
std::optional<std::string> visemeLibrarySyntheticNote(db::Corpus& corpus,
                                                      const VisemeLibrary& library);

// True when the curve or measure `name` (a TrackSource name as compareGroups takes it, with an
// optional column or ":STAT") is read from motion capture: fitted parameters (param:), marker
// coordinates (marker:), fit tracks (fit:), the derived measures (lip_aperture …, their
// aliases), and `takeTracks`, the names of stored tracks made from takes.
bool readsMotionCapture(const std::string& name, const std::vector<std::string>& takeTracks = {});

// What of a comparison was read from synthetic takes.
struct SyntheticComparison {
    std::string note;                   // The first synthetic take's note.
    std::vector<std::string> curves;    // CurveBand::track of those curves.
    std::vector<std::string> measures;  // MeasureComparison::name of those measures.
};

// Runs the groups' queries again for their hits' bundles; a curve or measure that
// readsMotionCapture is synthetic when a bundle with a hit has a synthetic take (its
// fits and aligned takes are made from that). nullopt when nothing shown is. Errors of the
// corpus and the queries propagate.
std::optional<SyntheticComparison> syntheticPartOf(const std::filesystem::path& corpusFile,
                                                   const std::vector<ComparisonGroup>& groups,
                                                   const ComparisonOptions& options,
                                                   const Comparison& comparison);

}  // namespace prosodb::analysis
