// schema/track.h: a sampled track of a bundle (F0, intensity, an imported SSFF track).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "schema/session.h"

namespace prosodb::schema {

// Values are held as double whatever their stored type; valueType records the type of the
// source (SSFF's FLOAT, DOUBLE, SHORT, LONG, BYTE, CHAR) so that exports can restore it.
struct Track {
    RowId id = 0;
    RowId bundleId = 0;
    std::string name;          // "f0", "intensity", "fm"...
    double startTime = 0.0;    // Seconds, time of frame 0.
    double frameRate = 100.0;  // Hz, > 0.
    int columns = 1;           // >= 1.
    std::string valueType = "DOUBLE";
    std::string unit;             // "Hz", "dB"...
    std::string algorithm;        // What made it: "praat-ac", "ssff-import".
    std::string settings = "{}";  // JSON of the parameters that made it.
    std::string created;          // ISO 8601 UTC, set by the store.
    // 0: the values as computed or imported; n >= 1: the track's n-th hand correction
    // (db/track_editor.h), stored beside version 0, which stays as it was.
    std::int64_t version = 0;
    std::vector<double> values;  // frames × columns, row-major.

    std::int64_t frames() const {
        return columns > 0 ? static_cast<std::int64_t>(values.size()) / columns : 0;
    }
};

// True for a one-column F0 track: named f0 or pitch (any case), or made by Praat's
// autocorrelation pitch algorithms ("praat-ac...", "praat-filtered-ac...").
bool isPitchTrack(const Track& track);

// What a frame without a value holds: 0 for F0 (Praat's and wrassp's unvoiced frames) and for
// tracks of integer values (SSFF SHORT, LONG, BYTE, CHAR: emuR's forest writes 0 Hz for an absent
// formant), NaN otherwise (prosodb's own formant tracks). Readers treat both as missing.
double missingTrackValue(const Track& track);

}  // namespace prosodb::schema
