// schema/time.cpp: sample and second conversions.
#include "schema/time.h"

#include <cmath>

namespace prosodb::schema {

double segmentStartSeconds(std::int64_t sampleStart, double rateHz) {
    if (sampleStart == 0) return 0.0;
    return (static_cast<double>(sampleStart) - 0.5) / rateHz;
}

double segmentEndSeconds(std::int64_t sampleStart, std::int64_t sampleDur, double rateHz) {
    return (static_cast<double>(sampleStart + sampleDur) + 0.5) / rateHz;
}

double eventSeconds(std::int64_t samplePoint, double rateHz) {
    return static_cast<double>(samplePoint) / rateHz;
}

std::int64_t secondsToSample(double seconds, double rateHz) {
    const double s = std::round(seconds * rateHz);
    return s < 0 ? 0 : static_cast<std::int64_t>(s);
}

}  // namespace prosodb::schema
