// tests/support/praat.h: runs Debian's praat headless for parity tests and benchmarks, and
// reads WAV files without the importers layer.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace prosodb::testing {

// The praat program: $PROSODB_PRAAT, else /usr/bin/praat; nullopt when neither is executable.
std::optional<std::filesystem::path> findPraat();

// Skips the calling test, saying so, when praat is missing.
#define PROSODB_REQUIRE_PRAAT(var)                                                              \
    const auto var##Found = ::prosodb::testing::findPraat();                                    \
    if (!var##Found) GTEST_SKIP() << "needs praat (apt install praat), which is not installed"; \
    const std::filesystem::path var = *var##Found

// Runs `praat --run` on a script whose body may use the string variable out$ (a file path)
// and writes lines of comma-separated numbers there ("--undefined--" reads as NaN). Returns
// the rows. Throws std::runtime_error when praat fails, with its stderr.
std::vector<std::vector<double>> runPraatTable(const std::filesystem::path& praat,
                                               const std::string& scriptBody,
                                               const std::filesystem::path& workDir);

// A WAV (or any libsndfile format) as interleaved floats, the way Praat scales 16-bit PCM.
struct WavData {
    std::vector<float> samples;
    int channels = 0;
    int rate = 0;
};
WavData readWav(const std::filesystem::path& path);

// A Sound as Praat's "Save as short text file" writes it: the time axis and the samples,
// channel after channel. Throws std::runtime_error when the file is not such a file.
struct PraatSound {
    double xmin = 0.0, xmax = 0.0, dx = 0.0, x1 = 0.0;  // Seconds.
    long nx = 0;
    int channels = 0;
    std::vector<double> samples;  // channels × nx, channel-major.
};
PraatSound readPraatShortTextSound(const std::filesystem::path& path);

// The string Praat's script language reads as this path: quoted, with doubled quotes.
std::string praatQuoted(const std::filesystem::path& path);

}  // namespace prosodb::testing
