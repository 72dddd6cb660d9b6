// schema/viseme_table.h: a table of visemes (per-phoneme targets and dominances of the 19 rig
// parameters) with its prosodic scalings, as plain values; fitting::Coarticulation blends it.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "schema/rig.h"

namespace prosodb::schema {

// How strongly, and for how long around its centre, a segment pulls one parameter towards
// its target: D(τ) = alpha × exp(−theta × |τ|^exponent), τ in seconds from the segment's
// centre, thetaBefore while the centre is still ahead (anticipation), thetaAfter once it has
// passed (carry-over). alpha > 0 (dimensionless), theta > 0 (1/s^exponent), exponent in
// (0, 4].
struct Dominance {
    double alpha = 1.0;
    double thetaBefore = 12.0;
    double thetaAfter = 12.0;
    double exponent = 1.0;

    bool operator==(const Dominance&) const = default;
};

// One viseme: a target per parameter (in the parameter's own units, as the rig's bounds) and
// the dominance of each parameter's target.
struct Viseme {
    RigParameters target{};
    std::array<Dominance, kRigParameters> dominance{};

    bool operator==(const Viseme&) const = default;
};

// The per-phoneme visemes, the rest viseme that silences use, and the prosodic scalings.
// Phoneme keys are ARPAbet without the stress digit ("AH", "B"); lookup is case-sensitive.
// The ranges above are checked by fitting::validateVisemeTable.
struct VisemeTable {
    std::map<std::string, Viseme, std::less<>> phonemes;
    Viseme rest;                             // Its targets are the neutral pose.
    std::vector<std::string> silenceLabels;  // Labels that mean "rest" ("", "sil", "pau"...).
    // Factor on a segment's deviation from rest by its stress digit: [0], [1], [2]; unmarked
    // segments (consonants, silences) use unmarkedStress.
    std::array<double, 3> stressScale{0.8, 1.2, 1.0};
    double unmarkedStress = 1.0;
    std::map<std::string, double, std::less<>> conditionScale;  // "normal" → 1, "loud" → 1.25 ...

    bool operator==(const VisemeTable&) const = default;
};

}  // namespace prosodb::schema
