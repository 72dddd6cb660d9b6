// schema/track.cpp: which tracks mark a missing frame with 0 and which with NaN.
#include "schema/track.h"

#include <cctype>

namespace prosodb::schema {

namespace {

bool trackNameIs(const std::string& name, const char* lower) {
    std::string folded = name;
    for (char& c : folded) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return folded == lower;
}

}  // namespace

bool isPitchTrack(const Track& t) {
    return t.columns == 1 && (trackNameIs(t.name, "f0") || trackNameIs(t.name, "pitch") ||
                              t.algorithm.rfind("praat-ac", 0) == 0 ||
                              t.algorithm.rfind("praat-filtered-ac", 0) == 0);
}

double missingTrackValue(const Track& t) {
    const bool integral = t.valueType == "SHORT" || t.valueType == "LONG" ||
                          t.valueType == "BYTE" || t.valueType == "CHAR";
    return isPitchTrack(t) || integral ? 0.0 : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace prosodb::schema
