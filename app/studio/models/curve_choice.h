// app/studio/models/curve_choice.h: which of a bundle's stored tracks the signal view draws as
// curves: F0 and intensity, derived articulatory measures (lip aperture, jaw opening), fitted rig
// parameters (param:OPEN_JAW …) and other tracks, any chosen set of them, each in a fixed colour.
#pragma once

#include <QColor>
#include <string>
#include <vector>

#include "schema/track.h"

namespace prosodb::studio {

class TimeAxis;
class TrackLayer;

enum class CurveKind {
    kAcoustic,  // f0, intensity.
    kMeasure,   // A derived measure of a take ("<take>.<measure>", algorithm "mocap-distance"), mm.
    kParameter,  // A fitted rig parameter ("param:<NAME>") or the fit's error ("fit:error_mm").
    kOther,      // Any other track (an imported SSFF track), one curve per column.
};

// One drawable curve: column `column` of track `track`.
struct CurveSpec {
    std::string track;
    int column = 0;
    CurveKind kind = CurveKind::kOther;
    QColor colour;
    double gap = 0.0;  // Values equal to it are gaps: F0's 0 Hz; NaN (nothing) for the others.
    // "f0", "param:OPEN_JAW", "fm[1]" for column 1 of a track with several columns: what a
    // choice pattern is matched against.
    std::string label;
};

// Every curve `tracks` can give, in the order the signal view stacks them: f0, intensity, then
// the measures by name, the parameters in the rig's order k0…k18 then fit:error_mm, then the
// other tracks by name, each of their columns. Colours: F0 and intensity keep the studio's blue
// and orange; the others take the charts palette in their kind's order. Tracks without frames
// are left out.
std::vector<CurveSpec> availableCurves(const std::vector<schema::Track>& tracks);

// The curves of `available` whose label matches one of `patterns`, in `available`'s order.
// A pattern is a label with `*` matching any run of characters ("param:*", "*.lip_aperture",
// "f0"); matching is case-sensitive. An empty `patterns` chooses f0 and intensity.
std::vector<CurveSpec> chooseCurves(const std::vector<CurveSpec>& available,
                                    const std::vector<std::string>& patterns);

// Whether `label` matches `pattern` as chooseCurves matches them.
bool curvePatternMatches(const std::string& pattern, const std::string& label);

// A track layer per curve of `chosen` on `axis`, drawn from `tracks` (the ones availableCurves
// was given); the caller owns the layers (parent them or delete them). A curve whose track is
// no longer in `tracks` is skipped.
std::vector<TrackLayer*> makeCurveLayers(TimeAxis* axis,
                                         const std::vector<schema::Track>& tracks,
                                         const std::vector<CurveSpec>& chosen);

}  // namespace prosodb::studio
