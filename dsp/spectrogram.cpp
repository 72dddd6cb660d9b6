// dsp/spectrogram.cpp: Praat's Sound_to_Spectrogram (fon/Sound_and_Spectrogram.cpp) on FFTW.
#include "dsp/spectrogram.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

#include <fmt/format.h>

#include "dsp/internal/real_fft.h"
#include "schema/error.h"

namespace prosodb::dsp {

using schema::Error;
using schema::ErrorKind;

namespace {

// Beyond these a setting is a mistake, not a wish: a 2^24-point FFT is a 17-minute window at
// 16 kHz, and 2^28 doubles are 2 GiB.
constexpr long kMaximumFftSize = 1L << 24;
constexpr std::int64_t kMaximumValues = std::int64_t{1} << 28;

const char* windowName(SpectrogramWindow w) {
    switch (w) {
        case SpectrogramWindow::kSquare:
            return "square";
        case SpectrogramWindow::kHamming:
            return "Hamming";
        case SpectrogramWindow::kBartlett:
            return "Bartlett";
        case SpectrogramWindow::kWelch:
            return "Welch";
        case SpectrogramWindow::kHanning:
            return "Hanning";
        case SpectrogramWindow::kGaussian:
            return "Gaussian";
    }
    return "unknown";
}

// Praat's window formulas, 1-based i as in its loop; `samplesPerWindow` is the physical width
// in (fractional) samples, so the Hanning & co. do not quite reach zero at their last sample.
double windowValue(SpectrogramWindow shape, long i, long windowSamples, double samplesPerWindow) {
    const double phase = static_cast<double>(i) / samplesPerWindow;
    switch (shape) {
        case SpectrogramWindow::kSquare:
            return 1.0;
        case SpectrogramWindow::kHamming:
            return 0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * phase);
        case SpectrogramWindow::kBartlett:
            return 1.0 - std::fabs(2.0 * phase - 1.0);
        case SpectrogramWindow::kWelch:
            return 1.0 - (2.0 * phase - 1.0) * (2.0 * phase - 1.0);
        case SpectrogramWindow::kHanning:
            return 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * phase));
        case SpectrogramWindow::kGaussian: {
            const double imid = 0.5 * static_cast<double>(windowSamples + 1),
                         edge = std::exp(-12.0);
            const double centred = (static_cast<double>(i) - imid) / samplesPerWindow;
            return (std::exp(-48.0 * centred * centred) - edge) / (1.0 - edge);
        }
    }
    return 1.0;
}

}  // namespace

void SpectrogramSettings::validate() const {
    auto positive = [](double v, const char* name, const char* unit) {
        if (!(v > 0.0) || !std::isfinite(v))
            throw Error(ErrorKind::kInvalidArgument, "spectrogram settings",
                        fmt::format("{} {}{} is not positive", name, v, unit));
    };
    positive(windowLength, "window length", " s");
    positive(maximumFrequency, "maximum frequency", " Hz");
    positive(timeStep, "time step", " s");
    positive(frequencyStep, "frequency step", " Hz");
    positive(maximumTimeOversampling, "maximum time oversampling", "");
    positive(maximumFrequencyOversampling, "maximum frequency oversampling", "");
    switch (windowShape) {
        case SpectrogramWindow::kSquare:
        case SpectrogramWindow::kHamming:
        case SpectrogramWindow::kBartlett:
        case SpectrogramWindow::kWelch:
        case SpectrogramWindow::kHanning:
        case SpectrogramWindow::kGaussian:
            return;
    }
    throw Error(
        ErrorKind::kInvalidArgument, "spectrogram settings",
        fmt::format("window shape {} is not one of Praat's six", static_cast<int>(windowShape)));
}

std::string SpectrogramSettings::toJson() const {
    return fmt::format(
        R"({{"window_length":{},"maximum_frequency":{},"time_step":{},"frequency_step":{},"window_shape":"{}",)"
        R"("maximum_time_oversampling":{},"maximum_frequency_oversampling":{}}})",
        windowLength, maximumFrequency, timeStep, frequencyStep, windowName(windowShape),
        maximumTimeOversampling, maximumFrequencyOversampling);
}

SpectrogramLayout spectrogramLayout(double rateHz, const SpectrogramSettings& settings) {
    settings.validate();
    if (!(rateHz > 0.0) || !std::isfinite(rateHz))
        throw Error(ErrorKind::kInvalidArgument, "spectrogram",
                    fmt::format("sample rate {} Hz is not positive", rateHz));
    // The same expressions in the same order as Praat, so that steps and frequencies are its.
    SpectrogramLayout l;
    l.rateHz = rateHz;
    const double dx = 1.0 / rateHz;
    const double nyquist = 0.5 / dx;
    l.physicalWindow = settings.windowShape == SpectrogramWindow::kGaussian
                           ? 2.0 * settings.windowLength
                           : settings.windowLength;
    const double effectiveTimeWidth = settings.windowLength / std::sqrt(std::numbers::pi);
    const double effectiveFreqWidth = 1.0 / effectiveTimeWidth;
    l.timeStep = std::max(settings.timeStep, effectiveTimeWidth / settings.maximumTimeOversampling);
    double freqStep = std::max(settings.frequencyStep,
                               effectiveFreqWidth / settings.maximumFrequencyOversampling);
    const double samplesPerWindow = std::floor(l.physicalWindow / dx);
    if (samplesPerWindow > static_cast<double>(kMaximumFftSize))
        throw Error(ErrorKind::kInvalidArgument, "spectrogram",
                    fmt::format("a window of {} s is {} samples at {} Hz, more than {}",
                                l.physicalWindow, samplesPerWindow, rateHz, kMaximumFftSize));
    const long halfWindow = static_cast<long>(samplesPerWindow) / 2 - 1;
    l.windowSamples = halfWindow * 2;
    if (l.windowSamples < 1)
        throw Error(ErrorKind::kInvalidArgument, "spectrogram",
                    fmt::format("a window of {} s is shorter than two samples at {} Hz",
                                l.physicalWindow, rateHz));
    l.maximumFrequency = settings.maximumFrequency > nyquist ? nyquist : settings.maximumFrequency;
    const double fmax = l.maximumFrequency;
    if (std::floor(fmax / freqStep) < 1.0)
        throw Error(
            ErrorKind::kInvalidArgument, "spectrogram",
            fmt::format("the frequency step of {} Hz is wider than the maximum frequency {} Hz",
                        freqStep, fmax));
    const double firstBands = std::floor(fmax / freqStep);
    l.fftSize = 1;
    while (l.fftSize < l.windowSamples ||
           static_cast<double>(l.fftSize) < 2.0 * firstBands * (nyquist / fmax)) {
        l.fftSize *= 2;
        if (l.fftSize > kMaximumFftSize)
            throw Error(
                ErrorKind::kInvalidArgument, "spectrogram",
                fmt::format(
                    "a frequency step of {} Hz up to {} Hz needs an FFT of more than {} points",
                    freqStep, fmax, kMaximumFftSize));
    }
    l.binsPerBand =
        std::max(1L, static_cast<long>(std::floor(freqStep * dx * static_cast<double>(l.fftSize))));
    l.fftBinHz = 1.0 / (dx * static_cast<double>(l.fftSize));
    l.frequencyStep = static_cast<double>(l.binsPerBand) * l.fftBinHz;
    l.bands = static_cast<int>(std::floor(fmax / l.frequencyStep));
    if (l.bands < 1)
        throw Error(
            ErrorKind::kInvalidArgument, "spectrogram",
            fmt::format("the frequency step of {} Hz is wider than the maximum frequency {} Hz",
                        l.frequencyStep, fmax));
    l.firstFrequency = 0.5 * (l.frequencyStep - l.fftBinHz);
    return l;
}

SpectrogramAnalyser::SpectrogramAnalyser(double rateHz, const SpectrogramSettings& settings)
    : m_layout(spectrogramLayout(rateHz, settings)) {
    const double samplesPerWindow = m_layout.physicalWindow / (1.0 / rateHz);
    m_window.resize(static_cast<std::size_t>(m_layout.windowSamples));
    long double energy =
        0.0;  // Praat sums in long double; the scale then matches its to the last bit.
    for (long i = 1; i <= m_layout.windowSamples; ++i) {
        const double w =
            windowValue(settings.windowShape, i, m_layout.windowSamples, samplesPerWindow);
        m_window[static_cast<std::size_t>(i - 1)] = w;
        energy += static_cast<long double>(w) * w;
    }
    m_scale = 1.0 / static_cast<double>(energy) / static_cast<double>(m_layout.binsPerBand);
    // A unit sine puts |W(f_bin - f)|² / 4 into each bin, W the window's transform; the band's
    // bins sit at (j - (binsPerBand - 1) / 2) FFT bins from its centre.
    double bandEnergy = 0.0;
    for (long j = 0; j < m_layout.binsPerBand; ++j) {
        const double offset =
            (static_cast<double>(j) - 0.5 * static_cast<double>(m_layout.binsPerBand - 1)) /
            static_cast<double>(m_layout.fftSize);
        double re = 0.0, im = 0.0;
        for (long n = 0; n < m_layout.windowSamples; ++n) {
            const double phase = 2.0 * std::numbers::pi * offset * static_cast<double>(n);
            re += m_window[static_cast<std::size_t>(n)] * std::cos(phase);
            im -= m_window[static_cast<std::size_t>(n)] * std::sin(phase);
        }
        bandEnergy += re * re + im * im;
    }
    m_unitSine = 0.25 * bandEnergy * m_scale;
    m_fft = std::make_unique<RealFft>(static_cast<std::size_t>(m_layout.fftSize));
    m_power.assign(static_cast<std::size_t>(m_layout.fftSize / 2 + 1), 0.0);
}

SpectrogramAnalyser::~SpectrogramAnalyser() = default;

std::int64_t SpectrogramAnalyser::firstSample(double time) const {
    const double dx = 1.0 / m_layout.rateHz, x1 = 0.5 * dx;
    // Praat's Sampled_xToLowIndex (1-based), then its startSample = leftSample + 1 - half, 0-based.
    const double leftSample = std::floor((time - x1) / dx + 1.0);
    if (!(std::fabs(leftSample) < 9e15))
        throw Error(ErrorKind::kInvalidArgument, "spectrogram",
                    fmt::format("frame time {} s is out of range", time));
    return static_cast<std::int64_t>(leftSample) - m_layout.windowSamples / 2;
}

template <class T>
void SpectrogramAnalyser::addChannel(const T* samples, std::int64_t count, std::int64_t first) {
    double* frame = m_fft->real().data();
    const long n = m_layout.windowSamples;
    const double* w = m_window.data();
    if (first >= 0 && first + n <= count) {
        const T* in = samples + first;
        for (long j = 0; j < n; ++j) frame[j] = static_cast<double>(in[j]) * w[j];
    } else {
        for (long j = 0; j < n; ++j) {
            const std::int64_t k = first + j;
            frame[j] = k >= 0 && k < count ? static_cast<double>(samples[k]) * w[j] : 0.0;
        }
    }
    std::fill(frame + n, frame + m_layout.fftSize, 0.0);
    m_fft->forward();
    const auto spectrum = m_fft->spectrum();
    // Only the bins the bands read; FFTW's DC and Nyquist bins have zero imaginary parts, as
    // Praat's packed layout assumes.
    const std::size_t used =
        static_cast<std::size_t>(m_layout.bands) * static_cast<std::size_t>(m_layout.binsPerBand);
    for (std::size_t k = 0; k < used; ++k) m_power[k] += std::norm(spectrum[k]);
}

void SpectrogramAnalyser::finish(int channels, std::span<double> bands) {
    const auto perBand = static_cast<std::size_t>(m_layout.binsPerBand);
    const double scale = channels > 1 ? m_scale / static_cast<double>(channels) : m_scale;
    for (std::size_t b = 0; b < static_cast<std::size_t>(m_layout.bands); ++b) {
        double sum = 0.0;
        for (std::size_t k = b * perBand; k < (b + 1) * perBand; ++k) sum += m_power[k];
        bands[b] = sum * scale;
    }
}

void SpectrogramAnalyser::frame(std::span<const double> samples,
                                double time,
                                std::span<double> bands) {
    if (bands.size() != static_cast<std::size_t>(m_layout.bands))
        throw Error(ErrorKind::kInvalidArgument, "spectrogram",
                    fmt::format("{} output values for {} bands", bands.size(), m_layout.bands));
    std::fill(m_power.begin(), m_power.end(), 0.0);
    addChannel(samples.data(), static_cast<std::int64_t>(samples.size()), firstSample(time));
    finish(1, bands);
}

void SpectrogramAnalyser::frame(std::span<const float> samples,
                                double time,
                                std::span<double> bands) {
    if (bands.size() != static_cast<std::size_t>(m_layout.bands))
        throw Error(ErrorKind::kInvalidArgument, "spectrogram",
                    fmt::format("{} output values for {} bands", bands.size(), m_layout.bands));
    std::fill(m_power.begin(), m_power.end(), 0.0);
    addChannel(samples.data(), static_cast<std::int64_t>(samples.size()), firstSample(time));
    finish(1, bands);
}

void SpectrogramAnalyser::frame(const Sound& sound, double time, std::span<double> bands) {
    if (bands.size() != static_cast<std::size_t>(m_layout.bands))
        throw Error(ErrorKind::kInvalidArgument, "spectrogram",
                    fmt::format("{} output values for {} bands", bands.size(), m_layout.bands));
    if (sound.rateHz() != m_layout.rateHz)
        throw Error(ErrorKind::kInvalidArgument, "spectrogram",
                    fmt::format("a {} Hz sound given to an analyser made for {} Hz", sound.rateHz(),
                                m_layout.rateHz));
    std::fill(m_power.begin(), m_power.end(), 0.0);
    const std::int64_t first = firstSample(time);
    for (int c = 0; c < sound.channels(); ++c)
        addChannel(sound.channel(c).data(), sound.frames(), first);
    finish(sound.channels(), bands);
}

Spectrogram analyseSpectrogram(const Sound& sound,
                               const SpectrogramSettings& settings,
                               int threads) {
    if (sound.frames() == 0 || sound.channels() == 0)
        throw Error(ErrorKind::kInvalidArgument, "spectrogram", "the sound has no samples");
    const SpectrogramLayout layout = spectrogramLayout(sound.rateHz(), settings);
    const double dx = sound.samplePeriod(), x1 = sound.firstSampleTime();
    const double duration = dx * static_cast<double>(sound.frames());
    if (layout.physicalWindow > duration)
        throw Error(ErrorKind::kInvalidArgument, "spectrogram",
                    fmt::format("the {} s sound is shorter than the {} s window", duration,
                                layout.physicalWindow));
    Spectrogram out;
    out.frames = 1 + static_cast<std::int64_t>(
                         std::floor((duration - layout.physicalWindow) / layout.timeStep));
    out.timeStep = layout.timeStep;
    out.firstTime = x1 + 0.5 * (static_cast<double>(sound.frames() - 1) * dx -
                                static_cast<double>(out.frames - 1) * layout.timeStep);
    out.bands = layout.bands;
    out.firstFrequency = layout.firstFrequency;
    out.frequencyStep = layout.frequencyStep;
    if (out.frames > kMaximumValues / layout.bands)
        throw Error(
            ErrorKind::kInvalidArgument, "spectrogram",
            fmt::format(
                "{} frames × {} bands is more than {} values; analyse the sound in stretches",
                out.frames, layout.bands, kMaximumValues));
    out.power.resize(static_cast<std::size_t>(out.frames) * static_cast<std::size_t>(out.bands));
    const auto bands = static_cast<std::size_t>(out.bands);
    auto run = [&](std::int64_t from, std::int64_t to) {
        SpectrogramAnalyser analyser(sound.rateHz(), settings);
        for (std::int64_t i = from; i < to; ++i)
            analyser.frame(
                sound, out.frameTime(i),
                std::span<double>(out.power).subspan(static_cast<std::size_t>(i) * bands, bands));
    };
    const std::int64_t parts =
        std::clamp<std::int64_t>(threads, 1, std::max<std::int64_t>(1, out.frames / 50));
    if (parts <= 1) {
        run(0, out.frames);
        return out;
    }
    std::vector<std::thread> pool;
    const std::int64_t per = (out.frames + parts - 1) / parts;
    for (std::int64_t p = 0; p < parts; ++p)
        pool.emplace_back(run, std::min(out.frames, p * per), std::min(out.frames, (p + 1) * per));
    for (auto& t : pool) t.join();
    return out;
}

}  // namespace prosodb::dsp
