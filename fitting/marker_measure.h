// fitting/marker_measure.h: articulatory distances (lip aperture, mouth width, jaw opening, lip
// protrusion) from markers.
#pragma once

#include <string>
#include <vector>

#include "schema/mocap.h"

namespace prosodb::fitting {

// A measure: the distance between two points, each a marker or the midpoint of several
// ("sk:ULIP+sk:LLIP"). With `relativeToMedian` the take's median is subtracted, so that the
// value is a change from the speaker's usual position (lip protrusion).
struct MarkerMeasure {
    std::string name;               // "lip_aperture"...
    std::vector<std::string> from;  // Marker names averaged into the first point.
    std::vector<std::string> to;    // ... and into the second.
    bool relativeToMedian = false;
};

// Parses "NAME=A,B" where A and B are markers or '+'-joined markers; NAME "lip_protrusion"
// is relative to its median. kInvalidArgument for another shape.
MarkerMeasure parseMarkerMeasure(const std::string& text);

// The measure per frame of a (head-aligned) take, mm; NaN where any marker it needs is
// missing. kNotFound naming a marker the take lacks.
std::vector<double> computeMeasure(const schema::MocapTake& take, const MarkerMeasure& measure);

}  // namespace prosodb::fitting
