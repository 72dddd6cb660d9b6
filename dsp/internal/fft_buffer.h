// dsp/internal/fft_buffer.h: memory for FFTW's transforms, large buffers on huge pages.
#pragma once

#include <cstddef>

namespace prosodb::dsp {

// `bytes` of memory aligned for FFTW's SIMD code (fftw_malloc below 4 MB). From 4 MB on the
// block is 2 MB-aligned and offered to the kernel for transparent huge pages, and the buffer
// starts `skew` bytes (a multiple of 64) into it, so that two such buffers do not map element
// for element onto the same cache sets. Throws std::bad_alloc.
void* allocateFftBuffer(std::size_t bytes, std::size_t skew = 0);
// Frees what allocateFftBuffer returned for the same `bytes`.
void freeFftBuffer(void* p, std::size_t bytes);

}  // namespace prosodb::dsp
