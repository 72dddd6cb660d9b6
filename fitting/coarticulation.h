// fitting/coarticulation.h: Cohen & Massaro (1993) dominance coarticulation, from phoneme timings
// to the 19 rig parameters' trajectories.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fitting/rig_definition.h"
#include "schema/viseme_table.h"

namespace prosodb::fitting {

// The table's values are schema types (schema/viseme_table.h), so that importers can read
// viseme-target files without fitting; the model names them as its own.
using schema::Dominance;
using schema::Viseme;
using schema::VisemeTable;

// kInvalidArgument ("viseme table") naming the phoneme and parameter for a non-finite target,
// a dominance outside the ranges of schema::Dominance, or a negative or non-finite scale.
void validateVisemeTable(const VisemeTable& table);

// A phoneme interval. stress: 0 unstressed, 1 primary, 2 secondary, −1 unmarked.
struct PhoneSegment {
    std::string label;   // Without the stress digit.
    double start = 0.0;  // Seconds.
    double end = 0.0;    // Seconds, > start.
    int stress = -1;
};

// Splits an ARPAbet label into phoneme and stress: "AH1" → ("AH", 1), "B" → ("B", −1).
// Surrounding spaces are dropped; only a final 0, 1 or 2 after a letter counts as stress.
PhoneSegment phoneSegment(std::string_view label, double start, double end);

struct CoarticulationOptions {
    double frameRate = 120.0;  // Hz, > 0: frame f is at segments.front().start + f / frameRate.
    double conditionScale =
        1.0;  // Factor on every deviation from rest (see VisemeTable::conditionScale).
};

// Parameter values per frame. Values are not clamped: with scales above 1 a target can pass
// a rig bound, which the caller clamps with FaceRig::clamp.
struct Trajectory {
    double startTime = 0.0;  // Seconds: the time of frame 0.
    double frameRate = 120.0;
    std::vector<RigParameters> values;

    double time(std::size_t frame) const {
        return startTime + static_cast<double>(frame) / frameRate;
    }
};

// The dominance model over a table. Each segment contributes its viseme's targets, scaled
// about the rest targets by its stress factor × the condition scale, weighted by its
// dominance at each frame; the value is Σ D_i T_i / Σ D_i, computed relative to the largest
// log-dominance so that long silences cannot underflow. Segments whose centre is further
// from t than the table's horizon (where every dominance has fallen e^−40 below the smallest
// alpha) are skipped, except the segment at t and its neighbours. Silence labels take the
// rest viseme.
class Coarticulation {
public:
    // Validates the table (see validateVisemeTable).
    explicit Coarticulation(VisemeTable table);

    const VisemeTable& table() const { return m_table; }
    // The viseme of a label without stress digit (a silence label or the empty label gives
    // the rest viseme), or nullptr when the table has none.
    const Viseme* find(std::string_view phoneme) const;

    // The scaled target of each segment: rest + stress factor × conditionScale × (target − rest).
    // kInvalidArgument naming the segment (its 1-based number, label and times) for an unknown
    // label, an end not after its start, a segment that starts before its predecessor ends
    // (beyond 1 µs), or non-finite times.
    std::vector<RigParameters> scaledTargets(const std::vector<PhoneSegment>& segments,
                                             double conditionScale) const;

    // The value at time t (seconds) of the blend over `segments` with their scaled targets;
    // the segments must be ones scaledTargets accepted (ordered, not overlapping).
    RigParameters valueAt(const std::vector<PhoneSegment>& segments,
                          const std::vector<RigParameters>& targets,
                          double t) const;

    // Frames from the first segment's start to the last one's end (inclusive of the last
    // frame at or before it). Errors as scaledTargets; kInvalidArgument for no segments, a
    // frame rate that is not positive, or more than 100 million frames.
    Trajectory trajectory(const std::vector<PhoneSegment>& segments,
                          const CoarticulationOptions& options = {}) const;

private:
    VisemeTable m_table;
    double m_horizon = 0.0;  // Seconds beyond which no segment matters.
};

}  // namespace prosodb::fitting
