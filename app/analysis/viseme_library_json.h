// app/analysis/viseme_library_json.h: a viseme library as its versioned JSON document
// (docs/viseme-library.md) and as CSV rows.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/analysis/viseme_evaluation.h"
#include "app/analysis/viseme_library.h"

namespace prosodb::analysis {

// The layout's name and version, written as "format" and "version".
inline constexpr const char* kVisemeLibraryFormat = "prosodb-viseme-library";
inline constexpr int kVisemeLibraryVersion = 1;

// The library document: provenance (corpus, fits, rigs, date), the parameter names, and per
// group n, duration, midpoint mean/sd/n, the mean and sd trajectory, the covariance. Per
// parameter values are arrays in the order of "parameters"; a missing value is null.
nlohmann::json visemeLibraryJson(const VisemeLibrary& library);

// One header row, then one row per group × parameter: key, phoneme, stress, condition, n,
// parameter, mid_mean, mid_sd, mid_n, traj_0 … traj_{N−1} (trajectory means), cov_<PARAM> for
// the 19 parameters (that parameter's row of the covariance). Missing values are "NA".
std::vector<std::vector<std::string>> visemeLibraryCsvRows(const VisemeLibrary& library);

// The evaluation as JSON: grouping, stress choice, what was compared, the markers, and per word,
// per phoneme key and overall: counts, parameter RMS (all and each), marker RMS (mm) of the
// prediction and of the fit.
nlohmann::json visemeEvaluationJson(const VisemeEvaluation& evaluation);

// One header row, then one row per word ("word"), per phoneme key ("phoneme") and the total
// ("all"): section, name, tokens, segments, frames, pooled_fallbacks, table_fallbacks,
// param_rms, marker_samples, marker_rms_mm, fit_marker_rms_mm, rms_<PARAM> × 19.
std::vector<std::vector<std::string>> visemeEvaluationCsvRows(const VisemeEvaluation& evaluation);

// The "synthetic_note" member `prosodb visemes` (and the studio's export) puts beside a library
// or its evaluation: syntheticMarkerText of `note` (visemeLibrarySyntheticNote), null without one.
nlohmann::json visemeSyntheticNoteJson(const std::optional<std::string>& note);

// `rows` (a header row, then data rows) with a last column "synthetic": `synthetic` ("true" or
// "false") on every data row, for tables whose every row pools the same takes (a viseme
// library's groups pool all of its fits).
std::vector<std::vector<std::string>> withSyntheticColumn(
    std::vector<std::vector<std::string>> rows, bool synthetic);

// A number as CSV data: the shortest text that reads back as the same double, "NA" for NaN.
std::string visemeCsvNumber(double value);

}  // namespace prosodb::analysis
