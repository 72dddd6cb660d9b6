// dsp/internal/fft_buffer.cpp: FFT buffers; large ones on transparent huge pages.
#include "dsp/internal/fft_buffer.h"

#include <cstdlib>
#include <cstring>
#include <new>

#include <fftw3.h>
#include <sys/mman.h>

namespace prosodb::dsp {

namespace {

// Buffers from this size on (a whole recording's low-pass in dsp/resample.cpp, 16-64 MB) are
// aligned to 2 MB and offered to the kernel for transparent huge pages: first touching them
// page by page cost more than the FFTs themselves (36 ms against 11 ms at 2^20 points).
constexpr std::size_t kHugeBytes = std::size_t{4} << 20;
constexpr std::size_t kHugeAlignment = std::size_t{2} << 20;

}  // namespace

void* allocateFftBuffer(std::size_t bytes, std::size_t skew) {
    if (bytes < kHugeBytes) return fftw_malloc(bytes);
    const std::size_t total = bytes + skew + kHugeAlignment;
    const std::size_t rounded = (total + kHugeAlignment - 1) / kHugeAlignment * kHugeAlignment;
    // Two buffers both 2 MB-aligned mapped element for element onto the same cache sets, which
    // made the FFT 1.5x slower: hence the skew.
    auto* base = static_cast<char*>(std::aligned_alloc(kHugeAlignment, rounded));
    if (!base) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    ::madvise(base, rounded, MADV_HUGEPAGE);  // Advice only: failure leaves ordinary pages.
#endif
    // The block's start is kept just before the buffer, for freeing.
    char* buffer = base + 64 + skew;
    std::memcpy(buffer - sizeof base, &base, sizeof base);
    return buffer;
}

void freeFftBuffer(void* p, std::size_t bytes) {
    if (bytes < kHugeBytes) {
        fftw_free(p);
        return;
    }
    char* base = nullptr;
    std::memcpy(&base, static_cast<char*>(p) - sizeof base, sizeof base);
    std::free(base);
}

}  // namespace prosodb::dsp
