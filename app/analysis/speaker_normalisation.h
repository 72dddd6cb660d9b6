// app/analysis/speaker_normalisation.h: speaker normalisation of formants (Lobanov, Nearey, Bark)
// and F0 (semitones re the speaker's median, z-scores), statistics per speaker over the corpus.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "app/analysis/track_extraction.h"
#include "app/analysis/track_source.h"
#include "db/corpus.h"

namespace prosodb::analysis {

enum class Normalisation {
    kNone,
    kLobanov,    // (v − mean) / sd per speaker and column (Lobanov 1971); unit "z".
    kNearey,     // ln v − mean of ln v per speaker and column (Nearey 1978, formant-intrinsic).
    kBark,       // Traunmüller's (1990) Bark of v in Hz; needs no statistics.
    kSemitones,  // 12 log2(v / median) per speaker and column; unit "st".
    kZScore,     // As kLobanov, named for F0.
};

// "none", "lobanov", "nearey", "bark", "semitones" (or "st"), "z" (or "zscore"); nullopt else.
std::optional<Normalisation> parseNormalisation(std::string_view name);
const char* normalisationName(Normalisation n);  // The first of the names above.
// The unit of normalised values: `unit` for kNone, else "z", "ln", "Bark", "st".
std::string normalisedUnit(Normalisation n, const std::string& unit);

// Traunmüller (1990): z = 26.81 f / (1960 + f) − 0.53, then z + 0.15 (2 − z) below 2 Bark and
// z + 0.22 (z − 20.1) above 20.1 Bark. hz in Hz (> 0); NaN stays NaN.
double barkFromHz(double hz);

// Statistics of one column's values, skipping NaN (and, for meanLog and median, values <= 0).
struct ColumnStatistics {
    std::size_t n = 0;     // Finite values.
    double mean = 0.0;     // NaN when n == 0.
    double sd = 0.0;       // Sample sd (n − 1); NaN when n < 2.
    double meanLog = 0.0;  // Mean of ln v over v > 0; NaN when there is none.
    double median = 0.0;   // Over v > 0; NaN when there is none.
};
ColumnStatistics columnStatistics(std::span<const double> values);

// One value normalised with its speaker's statistics of that column; NaN when the value or a
// statistic it needs is missing (or sd is 0).
double normaliseValue(Normalisation n, const ColumnStatistics& stats, double value);

// The speaker a bundle counts for: its session's speaker, or kNoSpeaker when the session has
// none (all such bundles then count as one speaker).
inline constexpr const char* kNoSpeaker = "(no speaker)";

// Normalises values of one track (a name TrackSource::get accepts: "fm", "F1", "f0", ...) by
// the statistics of that track per speaker, computed on first use over every frame of every
// bundle of the speaker's sessions. A bundle of the speaker without the track is skipped; a
// speaker with no frame at all gives NaN. Not thread-safe; `corpus` and `source` must outlive it.
class SpeakerNormaliser {
public:
    SpeakerNormaliser(db::Corpus& corpus,
                      TrackSource& source,
                      std::string track,
                      Normalisation normalisation);

    Normalisation normalisation() const { return m_normalisation; }
    const std::string& speakerOf(schema::RowId bundleId) const;  // kNotFound for no bundle.
    // `value` of column `column` (0-based in the track as named) of a frame of `bundleId`.
    double apply(schema::RowId bundleId, int column, double value);
    // Every value of `data` (extracted from `rows` with this normaliser's track), in place;
    // data.unit becomes the normalised unit.
    void apply(TrackData& data, const db::eql::ResultList& rows);
    // The statistics of a speaker (computed when needed); empty when it has no frame.
    const std::vector<ColumnStatistics>& statistics(const std::string& speaker);

private:
    db::Corpus& m_corpus;
    TrackSource& m_source;
    std::string m_track;
    Normalisation m_normalisation;
    std::map<schema::RowId, std::string> m_speakerOfBundle;
    std::map<std::string, std::vector<schema::RowId>> m_bundlesOfSpeaker;
    std::map<std::string, std::vector<ColumnStatistics>> m_statistics;
};

}  // namespace prosodb::analysis
