// schema/time.h: the one conversion between stored sample positions and seconds (emuR's).
#pragma once

#include <cstdint>

namespace prosodb::schema {

// emuR's convention for a SEGMENT of sampleDur samples starting at sampleStart, at rateHz > 0:
// start = (sampleStart - 0.5) / rate (0 when sampleStart is 0), end = (sampleStart + sampleDur +
// 0.5) / rate, in seconds; so a segment lasts (sampleDur + 1) / rate and is never empty.
double segmentStartSeconds(std::int64_t sampleStart, double rateHz);
double segmentEndSeconds(std::int64_t sampleStart, std::int64_t sampleDur, double rateHz);
// An EVENT at samplePoint is at samplePoint / rate seconds.
double eventSeconds(std::int64_t samplePoint, double rateHz);
// Nearest sample to a time in seconds (rounding half away from zero), never below 0.
std::int64_t secondsToSample(double seconds, double rateHz);

}  // namespace prosodb::schema
