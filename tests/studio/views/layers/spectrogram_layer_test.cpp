// tests/studio/views/layers/spectrogram_layer_test.cpp: the spectrogram as Praat paints it
// (smooth along formants at every zoom, silence white), its settings reaching the picture, and
// the formant and pitch overlays.
#include "app/studio/views/layers/spectrogram_layer.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <algorithm>
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "app/studio/models/time_axis.h"
#include "app/studio/models/waveform_pyramid.h"
#include "app/studio/views/layers/spectrogram_overlay.h"
#include "tests/studio/qt_app.h"
#include "tests/support/vowel_synth.h"

namespace prosodb::studio {
namespace {

constexpr double kLayerRate = 16000.0;
constexpr double kLayerVowelSeconds = 2.0;
constexpr double kLayerSilenceSeconds = 0.5;

// A steady vowel (F1 700, F2 1220, F3 2600 Hz) at 137 Hz, then digital silence.
std::vector<float> layerVowelThenSilence() {
    testing::VowelSpec v;
    v.seconds = kLayerVowelSeconds;
    v.f0Start = v.f0End = 137.0;
    v.start = {{700, 80}, {1220, 90}, {2600, 120}};
    const std::vector<double> s = testing::synthVowels({v}, kLayerRate, INFINITY);
    std::vector<float> out(s.begin(), s.end());
    out.resize(out.size() + static_cast<std::size_t>(kLayerSilenceSeconds * kLayerRate), 0.0f);
    return out;
}

// Unit impulses at 120 Hz: harmonics every 120 Hz of equal strength.
std::vector<float> layerPulseTrain(double seconds) {
    std::vector<float> s(static_cast<std::size_t>(seconds * kLayerRate), 0.0f);
    for (double t = 0.0; t < seconds; t += 1.0 / 120.0)
        s[std::min(s.size() - 1, static_cast<std::size_t>(std::lround(t * kLayerRate)))] = 0.5f;
    return s;
}

schema::Track layerTrack(const char* name, int columns, double rate) {
    schema::Track t;
    t.name = name;
    t.columns = columns;
    t.frameRate = rate;
    t.startTime = 0.0;
    t.unit = "Hz";
    return t;
}

bool layerIsRed(QRgb c) {
    return qRed(c) > 180 && qGreen(c) < 100 && qBlue(c) < 100;
}
bool layerIsBlue(QRgb c) {
    return qBlue(c) > 180 && qRed(c) < 100 && qGreen(c) < 100;
}

class SpectrogramLayerTest : public ::testing::Test {
protected:
    void SetUp() override { testing::ensureQtApp(); }

    void load(const std::vector<float>& samples, int width = 400, int height = 130) {
        m_axis.reset(static_cast<double>(samples.size()) / kLayerRate);
        m_layer = std::make_unique<SpectrogramLayer>(&m_axis);
        m_layer->resize(width, height);
        m_layer->setSignal(std::make_shared<const WaveformPyramid>(samples), kLayerRate);
    }

    // The layer as drawn once every tile in view is done.
    QImage drawn(double start, double end) {
        m_axis.setVisible({start, end});
        m_layer->requestVisibleTiles();
        QElapsedTimer timer;
        timer.start();
        while (m_layer->pendingTiles() > 0 && timer.elapsed() < 20000)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        EXPECT_EQ(m_layer->pendingTiles(), 0);
        QImage image = m_layer->grab().toImage();
        if (!qEnvironmentVariableIsEmpty("SPECTRO_DUMP"))
            image.save(QStringLiteral("/tmp/sp/layer_%1_%2.png").arg(start).arg(end));
        return image;
    }

    static int rowOf(const QImage& image, double hz, double topHz = 5000.0) {
        return static_cast<int>(std::lround(image.height() * (1.0 - hz / topHz)));
    }

    // Pixels of `row` between x0 and x1 brighter by more than `by` grey levels than each of
    // their four neighbours: a dot, where a wide-band spectrogram's pitch striations are lines
    // across the bands. Praat's picture has none along a formant.
    static int isolatedBright(const QImage& image, int row, int x0, int x1, int by) {
        int n = 0;
        for (int x = std::max(1, x0); x < std::min(image.width() - 1, x1); ++x) {
            const int v = qGray(image.pixel(x, row));
            const int brightest =
                std::max({qGray(image.pixel(x - 1, row)), qGray(image.pixel(x + 1, row)),
                          qGray(image.pixel(x, row - 1)), qGray(image.pixel(x, row + 1))});
            if (v - brightest > by) ++n;
        }
        return n;
    }

    static double spread(const QImage& image, int row, int x0, int x1) {
        std::vector<double> g;
        for (int x = x0; x < x1; ++x) g.push_back(qGray(image.pixel(x, row)));
        const double mean = std::accumulate(g.begin(), g.end(), 0.0) / g.size();
        double ss = 0.0;
        for (double v : g) ss += (v - mean) * (v - mean);
        return std::sqrt(ss / g.size());
    }

    void waitForTiles() {
        m_layer->requestVisibleTiles();
        QElapsedTimer timer;
        timer.start();
        while (m_layer->pendingTiles() > 0 && timer.elapsed() < 20000)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        ASSERT_EQ(m_layer->pendingTiles(), 0);
    }

    // How much lighter the rows between harmonics of 120 Hz are than the harmonics themselves
    // (grey levels, averaged over the picture's width and harmonics 3 … 12).
    double harmonicContrast(const SpectrogramRaster& r, double topHz) {
        auto rowMean = [&](double hz) {
            const int y = static_cast<int>(std::lround(r.height * (1.0 - hz / topHz)));
            double sum = 0.0;
            for (int x = 0; x < r.width; ++x) sum += r.at(x, y);
            return sum / r.width;
        };
        double contrast = 0.0;
        for (int k = 3; k <= 12; ++k) contrast += rowMean((k + 0.5) * 120.0) - rowMean(k * 120.0);
        return contrast / 10.0;
    }

    TimeAxis m_axis;
    std::unique_ptr<SpectrogramLayer> m_layer;
};

TEST_F(SpectrogramLayerTest, ZoomedOutTheFormantBandsAreSmoothNotSpeckledByPitchPulses) {
    load(layerVowelThenSilence());
    // 6.25 ms a pixel: several frames fall in each, and the picture shows their mean power.
    const QImage image = drawn(0.0, kLayerVowelSeconds + kLayerSilenceSeconds);
    const int x0 = 40, x1 = static_cast<int>(image.width() * (kLayerVowelSeconds - 0.1) / 2.5);
    for (double hz : {700.0, 1220.0}) {
        const int row = rowOf(image, hz);
        EXPECT_EQ(isolatedBright(image, row, x0, x1, 20), 0) << hz << " Hz";
        EXPECT_LT(spread(image, row, x0, x1), 6.0) << hz << " Hz";
        EXPECT_LT(qGray(image.pixel((x0 + x1) / 2, row)), 128) << hz << " Hz is a dark band";
    }
}

TEST_F(SpectrogramLayerTest, AtAnyZoomNoPixelAlongAFormantIsBrighterThanItsNeighbours) {
    load(layerVowelThenSilence());
    for (double span : {0.05, 0.2, 0.6, 1.5}) {
        const double start = 0.5;
        const QImage image = drawn(start, start + span);
        for (double hz : {700.0, 1220.0, 2600.0})
            EXPECT_EQ(isolatedBright(image, rowOf(image, hz), 0, image.width(), 20), 0)
                << span << " s in view, " << hz << " Hz";
    }
}

TEST_F(SpectrogramLayerTest, ASilentStretchIsUniformlyWhite) {
    load(layerVowelThenSilence());
    const double total = kLayerVowelSeconds + kLayerSilenceSeconds;
    const QImage image = drawn(0.0, total);
    // 20 ms after the vowel the (10 ms) window no longer reaches it.
    const int from =
        static_cast<int>(std::ceil(image.width() * (kLayerVowelSeconds + 0.02) / total));
    for (int y = 20; y < image.height() - 1; ++y)  // Below the title.
        for (int x = from; x < image.width(); ++x)
            ASSERT_EQ(qGray(image.pixel(x, y)), 255) << x << "," << y;
}

TEST_F(SpectrogramLayerTest, NarrowBandResolvesTheHarmonicsOfA120HzPulseTrainAndWideBandDoesNot) {
    load(layerPulseTrain(1.0));
    m_axis.setVisible({0.3, 0.6});
    SpectrogramSettings settings;
    settings.viewToHz = 2000.0;
    m_layer->setSettings(settings);
    waitForTiles();
    const double wide = harmonicContrast(m_layer->renderView(300, 500), settings.viewToHz);
    const int wideTiles = m_layer->cachedTiles();
    settings.windowSeconds = SpectrogramSettings::kNarrowBandSeconds;
    m_layer->setSettings(settings);
    EXPECT_EQ(m_layer->settings(), settings);
    EXPECT_EQ(m_layer->cachedTiles(), 0) << "a longer window recomputes the tiles";
    EXPECT_GT(m_layer->pendingTiles(), 0);
    waitForTiles();
    EXPECT_GT(wideTiles, 0);
    const double narrow = harmonicContrast(m_layer->renderView(300, 500), settings.viewToHz);
    EXPECT_GT(narrow, 40.0) << "dark harmonics, light between them";
    EXPECT_LT(std::abs(wide), 10.0) << "one smooth band";
}

TEST_F(SpectrogramLayerTest, TheGreyScaleFollowsTheDynamicRangeAndAFixedMaximum) {
    load(layerVowelThenSilence());
    m_axis.setVisible({0.5, 1.0});
    waitForTiles();
    const SpectrogramRaster automatic = m_layer->renderView(200, 130);
    EXPECT_TRUE(automatic.complete);
    SpectrogramSettings settings;
    settings.autoscaling = false;
    settings.maximumDb = automatic.maximumDb + 30.0;
    m_layer->setSettings(settings);
    EXPECT_GT(m_layer->cachedTiles(), 0) << "the grey scale alone recomputes nothing";
    const SpectrogramRaster fixed = m_layer->renderView(200, 130);
    EXPECT_DOUBLE_EQ(fixed.maximumDb, settings.maximumDb);
    const int y = static_cast<int>(std::lround(130 * (1.0 - 700.0 / 5000.0)));
    // 30 dB of a 70 dB range lighter: about 109 grey levels.
    EXPECT_NEAR(fixed.at(100, y) - automatic.at(100, y), 255.0 * 30.0 / 70.0, 3.0);
}

TEST_F(SpectrogramLayerTest, FormantsAreRedDotsAtTheirFrequencyAndFrameAndNothingWhereAbsent) {
    load(std::vector<float>(static_cast<std::size_t>(kLayerRate), 0.0f), 400, 130);
    schema::Track fm = layerTrack("fm", 3, 100.0);
    for (int i = 0; i < 100; ++i) {
        const bool present = i < 50;
        fm.values.insert(fm.values.end(), {present ? 500.0 : 0.0, present ? 1500.0 : 0.0, 0.0});
    }
    m_layer->setFormants(fm);
    ASSERT_TRUE(m_layer->showFormants()) << "on by default";
    const QImage image = drawn(0.0, 1.0);
    for (int frame : {10, 25, 40}) {
        const int x = static_cast<int>(std::lround(frame / 100.0 * image.width()));
        for (double hz : {500.0, 1500.0})
            EXPECT_TRUE(layerIsRed(image.pixel(x, rowOf(image, hz))))
                << frame << ", " << hz << " Hz";
    }
    int strayRed = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const bool nearDot =
                x <= image.width() / 2 + 3 &&
                (std::abs(y - rowOf(image, 500)) <= 3 || std::abs(y - rowOf(image, 1500)) <= 3);
            if (!nearDot && layerIsRed(image.pixel(x, y))) ++strayRed;
        }
    }
    EXPECT_EQ(strayRed, 0) << "no dots for absent (0 Hz) formants";
    m_layer->setShowFormants(false);
    const QImage off = m_layer->grab().toImage();
    EXPECT_FALSE(layerIsRed(off.pixel(static_cast<int>(0.25 * off.width()), rowOf(off, 500))));
}

TEST_F(SpectrogramLayerTest, FramesMoreThan30DecibelsBelowTheLoudestGetNoFormantDots) {
    load(std::vector<float>(static_cast<std::size_t>(kLayerRate), 0.0f), 400, 130);
    schema::Track fm = layerTrack("fm", 1, 100.0);
    fm.values.assign(100, 1000.0);
    schema::Track intensity = layerTrack("intensity", 1, 100.0);
    intensity.unit = "dB";
    for (int i = 0; i < 100; ++i) intensity.values.push_back(i < 50 ? 75.0 : 40.0);
    m_layer->setFormants(fm);
    m_layer->setIntensity(intensity);
    const QImage image = drawn(0.0, 1.0);
    const int y = rowOf(image, 1000);
    EXPECT_TRUE(layerIsRed(image.pixel(static_cast<int>(0.25 * image.width()), y)));
    for (int x = static_cast<int>(0.52 * image.width()); x < image.width(); ++x)
        ASSERT_FALSE(layerIsRed(image.pixel(x, y))) << x << ": 35 dB below the loudest";
}

TEST_F(SpectrogramLayerTest, FormantsAboveTheViewRangeAreNotDrawn) {
    load(std::vector<float>(static_cast<std::size_t>(kLayerRate), 0.0f), 400, 130);
    schema::Track fm = layerTrack("fm", 1, 100.0);
    fm.values.assign(100, 4000.0);
    m_layer->setFormants(fm);
    SpectrogramSettings settings;
    settings.viewToHz = 3000.0;
    m_layer->setSettings(settings);
    const QImage image = drawn(0.0, 1.0);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            ASSERT_FALSE(layerIsRed(image.pixel(x, y))) << x << "," << y;
}

TEST_F(SpectrogramLayerTest, PitchIsABlueLineOnItsOwnScaleOnlyWhenAskedFor) {
    load(std::vector<float>(static_cast<std::size_t>(kLayerRate), 0.0f), 400, 130);
    schema::Track f0 = layerTrack("f0", 1, 100.0);
    for (int i = 0; i < 100; ++i) f0.values.push_back(i >= 10 && i <= 40 ? 200.0 : 0.0);
    m_layer->setPitch(f0);
    ASSERT_FALSE(m_layer->showPitch()) << "off by default";
    auto bluePixels = [](const QImage& image, int x0, int x1) {
        int n = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = x0; x < x1; ++x) n += layerIsBlue(image.pixel(x, y));
        return n;
    };
    const QImage off = drawn(0.0, 1.0);
    EXPECT_EQ(bluePixels(off, 0, off.width()), 0);
    m_layer->setShowPitch(true);
    const QImage on = m_layer->grab().toImage();
    const double fraction = (200.0 - kPitchFloorHz) / (kPitchCeilingHz - kPitchFloorHz);
    const int y = static_cast<int>(std::lround(on.height() * (1.0 - fraction)));
    const int x = static_cast<int>(0.25 * on.width());
    bool blue = false;
    for (int dy = -1; dy <= 1; ++dy) blue = blue || layerIsBlue(on.pixel(x, y + dy));
    EXPECT_TRUE(blue) << "200 Hz on the 75–500 Hz scale";
    // Unvoiced from 0.41 s: no line there (the scale's labels sit at the right edge).
    EXPECT_EQ(bluePixels(on, static_cast<int>(0.45 * on.width()), on.width() - 80), 0);
}

TEST_F(SpectrogramLayerTest, SettingsTheRateCannotAnalyseLeaveTheReasonInsteadOfAPicture) {
    load(std::vector<float>(800, 0.1f));
    m_axis.reset(800 / 400.0);
    m_layer->setSignal(std::make_shared<const WaveformPyramid>(std::vector<float>(800, 0.1f)),
                       400.0);  // 0.002 s physical window: under two samples.
    SpectrogramSettings settings;
    settings.windowSeconds = 0.001;
    m_layer->setSettings(settings);
    EXPECT_FALSE(m_layer->problem().isEmpty());
    EXPECT_EQ(m_layer->pendingTiles(), 0);
    EXPECT_EQ(m_layer->renderView(100, 100).width, 0);
}

}  // namespace
}  // namespace prosodb::studio
