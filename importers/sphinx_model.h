// importers/sphinx_model.h: reads a CMU Sphinx acoustic model directory (pocketsphinx's en-us).
#pragma once

#include <filesystem>
#include <optional>

#include "schema/acoustic_model.h"

namespace prosodb::importers {

// Reads the model in `dir`: mdef (binary "BMDF" or text 0.3 form), means, variances (Sphinx-3
// binary with their "s3" header, byte-order magic and checksum), sendump (pocketsphinx's 8-bit
// quantised mixture weights) or else mixture_weights (floats, normalised and floored at 1e-7),
// transition_matrices (normalised, floored at 1e-4), feat.params (over sphinxbase's defaults;
// optional) and noisedict (optional). Variances are floored at 1e-4 as pocketsphinx floors them.
// Errors (schema::Error): kNotFound for a missing directory or file; kParse "file: offset N:
// problem" (binary) or "file:line: problem" (text) for a damaged or truncated file or files that
// disagree on sizes; kUnsupported for models this reader does not handle (LDA/MLLT, 4-bit
// clustered sendump, heterogeneous topologies, a codebook count that is neither 1, the CI phone
// count nor the senone count).
schema::AcousticModel readSphinxModel(const std::filesystem::path& dir);

// $PROSODB_SPHINX_MODEL when set and a directory, else Debian's pocketsphinx-en-us
// (/usr/share/pocketsphinx/model/en-us/en-us) when it holds an mdef; else nothing.
std::optional<std::filesystem::path> findSphinxModel();

}  // namespace prosodb::importers
