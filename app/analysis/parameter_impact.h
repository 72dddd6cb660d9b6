// app/analysis/parameter_impact.h: ranks the 19 rig parameters by the marker movement each causes
// over the hits of a query (the thesis's Figures 4.8 and 4.9).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "db/eql/query_engine.h"
#include "fitting/statistics.h"

namespace prosodb::analysis {

struct ParameterImpactOptions {
    std::string fit;  // As VisemeLibraryOptions::fit: "" latest, a method or a fit id.
    db::eql::QueryOptions query;
};

struct ParameterImpactEntry {
    int parameter = 0;  // k0 … k18.
    std::string name;
    // RMS over the hits' frames of the marker displacement (mm, RMS over the rig's moving
    // markers) between the fitted pose and the pose with this parameter held at its mean.
    double impactMm = 0.0;
    double sharePercent = 0.0;      // impact² / Σ impact² × 100.
    double rank = 0.0;              // 1 = most impact; ties share their average rank.
    fitting::SampleSummary values;  // The parameter over the frames.
    double min = 0.0;
    double max = 0.0;
    std::vector<double> labelRanks;  // The rank within each label's frames (same order as labels).
    double averageRank = 0.0;        // Mean of labelRanks (Figure 4.9).
};

struct ParameterImpact {
    std::string method;  // The method in words, for the output.
    std::string query;
    std::size_t hits = 0;  // Hits with times and a fit.
    std::size_t hitsWithoutFit = 0;
    std::size_t frames = 0;           // Frames with all 19 fitted values.
    std::size_t markers = 0;          // Moving markers of the (first) rig.
    std::vector<std::string> labels;  // Distinct hit labels, sorted (the words of Figure 4.8).
    std::vector<ParameterImpactEntry> parameters;  // By rank.
};

// Frames of each hit by emuR's frame rule on the fit's frame grid, parameters read as
// TrackSource's param:NAME[@fit], markers rendered through the fit's stored rig.
// kNotFound when no hit has a fitted frame (naming the query); query errors propagate.
ParameterImpact parameterImpact(const std::filesystem::path& corpusFile,
                                const std::string& eql,
                                const ParameterImpactOptions& options = {});

}  // namespace prosodb::analysis
