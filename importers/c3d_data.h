// importers/c3d_data.h: the contents of a C3D file (points, analog channels, events) as read or to
// write.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace prosodb::importers {

// The processor type byte of the parameter section: it fixes byte order and float format.
enum class C3dProcessor {
    kIntel = 84,  // Little-endian integers, IEEE-754 floats.
    kDec = 85,    // Little-endian integers, VAX F-floats.
    kMips = 86,   // Big-endian integers and IEEE-754 floats (SGI/MIPS).
};

// "intel", "dec", "mips".
const char* c3dProcessorName(C3dProcessor processor);

// An event from the EVENT group or from the header's event table.
struct C3dEvent {
    std::string label;
    std::string context;       // EVENT:CONTEXTS ("Left", "RHS"...); "" for header events.
    double timeSeconds = 0.0;  // From the start of the trial (EVENT:TIMES minutes × 60 + seconds).
};

// Analog channels, stored as the file's raw samples with the calibration needed to make them
// physical: value = (raw − offset[c]) × scale[c] × genScale.
struct C3dAnalog {
    std::vector<std::string> labels;  // One per channel.
    std::vector<std::string> units;   // One per channel ("" when the file has none).
    std::vector<float> scale;         // One per channel; 1 when absent.
    std::vector<float> offset;        // One per channel; 0 when absent.
    float genScale = 1.0f;            // ANALOG:GEN_SCALE.
    double rate = 0.0;                // Hz; samplesPerFrame × the point rate.
    int samplesPerFrame = 0;          // Per channel and point frame.
    bool unsignedFormat = false;      // ANALOG:FORMAT "UNSIGNED": integer samples read as uint16.
    std::vector<float> raw;           // (frames × samplesPerFrame) × channels, sample-major.

    std::size_t channels() const { return labels.size(); }
    // Physical value of sample s (0-based, at analog rate) of channel c.
    double value(std::size_t sample, std::size_t channel) const {
        return (raw[sample * channels() + channel] - offset[channel]) * scale[channel] * genScale;
    }
};

// One C3D file. Point coordinates are in the file's units (`units`, usually "mm").
struct C3dData {
    C3dProcessor processor = C3dProcessor::kIntel;
    bool floatStorage = true;               // POINT:SCALE < 0 in the file.
    float scale = 0.1f;                     // |POINT:SCALE|: integer step and residual unit.
    double frameRate = 0.0;                 // POINT:RATE, Hz, > 0.
    std::int64_t firstFrame = 1;            // 1-based number of the first frame (TRIAL or header).
    std::int64_t frames = 0;                // Frames held in `positions`.
    std::vector<std::string> labels;        // One per point (LABELS, LABELS2, ... concatenated).
    std::vector<std::string> descriptions;  // One per point, "" when absent.
    std::string units = "mm";               // POINT:UNITS; "mm" when absent.
    std::vector<float> positions;           // frames × points × 3, file units; 0 where invalid.
    std::vector<std::uint8_t> valid;        // frames × points: 1 when the residual word is ≥ 0.
    std::vector<float> residuals;           // frames × points, file units; −1 where invalid.
    std::vector<std::uint8_t> cameraMasks;  // frames × points, 7 bits of cameras that saw it.
    std::vector<C3dEvent> headerEvents;     // The header's event table (≤ 18).
    std::vector<C3dEvent> events;           // The EVENT group.
    C3dAnalog analog;
    int maxInterpolationGap = 0;  // Header word 6, frames.

    std::size_t points() const { return labels.size(); }
    std::size_t invalidSamples() const;  // Point samples (frame, point) not valid.
};

}  // namespace prosodb::importers
