// dsp/resample.h: Praat's "Sound: Resample..." (anti-alias by FFT, then windowed-sinc
// interpolation).
#pragma once

#include "dsp/sound.h"

namespace prosodb::dsp {

// The sound at `rateHz`, sample for sample as Praat's Sound_resample makes it (Praat 6.3):
//  - a rate within 1e-6 of the sound's gives a copy; exactly twice it, Praat's upsampler (the
//    spectrum zero-padded by FFT, its top 5 % tapered);
//  - below the sound's rate, first a low-pass by FFT (the signal padded by 1000 zeros each side
//    to a power of two, every FFT value from rateHz / sound rate of the way up zeroed), then
//  - each new sample read off the old ones by Praat's windowed sinc reaching `precision`
//    samples to each side (precision <= 1: linear interpolation, 0 outside the sound).
// The result keeps the domain [0, sound.endTime()]: its round(endTime * rateHz) samples are
// centred in it (firstSampleTime() as Praat's x1), so its frame times come out as Praat's.
// Every channel is resampled. kInvalidArgument (schema::Error) for a rate that is not positive
// and finite, or one so low that no sample would remain; `precision` is clipped to [0, 10000].
Sound resample(const Sound& sound, double rateHz, int precision = 50);

}  // namespace prosodb::dsp
