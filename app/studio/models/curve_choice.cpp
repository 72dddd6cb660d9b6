// app/studio/models/curve_choice.cpp: sorting a bundle's tracks into curves.
#include "app/studio/models/curve_choice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "app/charts/palette.h"
#include "app/studio/views/layers/track_layer.h"
#include "fitting/rig_definition.h"

namespace prosodb::studio {

namespace {

const QColor kF0Colour(20, 110, 200);
const QColor kIntensityColour(200, 120, 20);
constexpr const char* kParameterPrefix = "param:";
constexpr const char* kFitError = "fit:error_mm";

CurveKind kindOf(const schema::Track& t) {
    if (t.name == "f0" || t.name == "intensity") return CurveKind::kAcoustic;
    if (t.algorithm == "mocap-distance") return CurveKind::kMeasure;
    if (t.name.rfind(kParameterPrefix, 0) == 0 || t.name == kFitError) return CurveKind::kParameter;
    return CurveKind::kOther;
}

// Sort key within a kind: f0 before intensity; parameters in the rig's order, the fit error last,
// unknown parameter names after the known ones by name; everything else by name.
std::pair<int, std::string> orderOf(const schema::Track& t, CurveKind kind) {
    if (kind == CurveKind::kAcoustic) return {t.name == "f0" ? 0 : 1, t.name};
    if (kind == CurveKind::kParameter) {
        if (t.name == kFitError) return {fitting::kRigParameters + 1, t.name};
        const auto index = fitting::findRigParameter(
            t.name.substr(std::char_traits<char>::length(kParameterPrefix)));
        return {index ? *index : fitting::kRigParameters, t.name};
    }
    return {0, t.name};
}

QColor paletteQColor(std::size_t index) {
    const charts::Rgb c = charts::paletteColour(index);
    return QColor(c.r, c.g, c.b);
}

}  // namespace

std::vector<CurveSpec> availableCurves(const std::vector<schema::Track>& tracks) {
    std::vector<const schema::Track*> sorted;
    for (const schema::Track& t : tracks)
        if (t.columns >= 1 && t.frames() > 0) sorted.push_back(&t);
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const schema::Track* a, const schema::Track* b) {
                         const CurveKind ka = kindOf(*a);
                         const CurveKind kb = kindOf(*b);
                         if (ka != kb) return static_cast<int>(ka) < static_cast<int>(kb);
                         return orderOf(*a, ka) < orderOf(*b, kb);
                     });
    std::vector<CurveSpec> out;
    std::map<CurveKind, std::size_t> nextColour;
    for (const schema::Track* t : sorted) {
        const CurveKind kind = kindOf(*t);
        for (int c = 0; c < t->columns; ++c) {
            CurveSpec spec;
            spec.track = t->name;
            spec.column = c;
            spec.kind = kind;
            spec.label = t->columns > 1 ? t->name + "[" + std::to_string(c) + "]" : t->name;
            spec.gap = std::numeric_limits<double>::quiet_NaN();
            if (t->name == "f0") {
                spec.colour = kF0Colour;
                spec.gap = 0.0;
            } else if (t->name == "intensity") {
                spec.colour = kIntensityColour;
            } else {
                spec.colour = paletteQColor(nextColour[kind]++);
            }
            out.push_back(std::move(spec));
        }
    }
    return out;
}

bool curvePatternMatches(const std::string& pattern, const std::string& label) {
    // Greedy wildcard match with backtracking to the last '*': linear in practice.
    std::size_t p = 0;
    std::size_t s = 0;
    std::size_t star = std::string::npos;
    std::size_t resume = 0;
    while (s < label.size()) {
        if (p < pattern.size() && pattern[p] == '*') {
            star = p++;
            resume = s;
        } else if (p < pattern.size() && pattern[p] == label[s]) {
            ++p;
            ++s;
        } else if (star != std::string::npos) {
            p = star + 1;
            s = ++resume;
        } else {
            return false;
        }
    }
    while (p < pattern.size() && pattern[p] == '*') ++p;
    return p == pattern.size();
}

std::vector<CurveSpec> chooseCurves(const std::vector<CurveSpec>& available,
                                    const std::vector<std::string>& patterns) {
    static const std::vector<std::string> kDefault{"f0", "intensity"};
    const std::vector<std::string>& chosen = patterns.empty() ? kDefault : patterns;
    std::vector<CurveSpec> out;
    for (const CurveSpec& spec : available) {
        if (std::any_of(chosen.begin(), chosen.end(),
                        [&](const std::string& p) { return curvePatternMatches(p, spec.label); }))
            out.push_back(spec);
    }
    return out;
}

std::vector<TrackLayer*> makeCurveLayers(TimeAxis* axis,
                                         const std::vector<schema::Track>& tracks,
                                         const std::vector<CurveSpec>& chosen) {
    std::vector<TrackLayer*> layers;
    for (const CurveSpec& spec : chosen) {
        const auto t = std::find_if(tracks.begin(), tracks.end(),
                                    [&](const schema::Track& x) { return x.name == spec.track; });
        if (t == tracks.end() || spec.column >= t->columns) continue;
        layers.push_back(new TrackLayer(axis, *t, spec.column, spec.colour, spec.gap));
    }
    return layers;
}

}  // namespace prosodb::studio
