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
#include "tests/studio/qt_app.h"
#include "tests/support/vowel_synth.h"

namespace prosodb::studio {
namespace {

constexpr double kRate = 16000.0;
constexpr double kVowelSeconds = 2.0;
constexpr double kSilenceSeconds = 0.5;

// A steady vowel (F1 700, F2 1220, F3 2600 Hz) at 137 Hz, then digital silence.
std::vector<float> vowelThenSilence() {
    testing::VowelSpec v;
    v.seconds = kVowelSeconds;
    v.f0Start = v.f0End = 137.0;
    v.start = {{700, 80}, {1220, 90}, {2600, 120}};
    const std::vector<double> s = testing::synthVowels({v}, kRate, INFINITY);
    std::vector<float> out(s.begin(), s.end());
    out.resize(out.size() + static_cast<std::size_t>(kSilenceSeconds * kRate), 0.0f);
    return out;
}

class SpectrogramLayerTest : public ::testing::Test {
protected:
    void SetUp() override { testing::ensureQtApp(); }

    void load(const std::vector<float>& samples, int width = 400, int height = 130) {
        m_axis.reset(static_cast<double>(samples.size()) / kRate);
        m_layer = std::make_unique<SpectrogramLayer>(&m_axis);
        m_layer->resize(width, height);
        m_layer->setSignal(std::make_shared<const WaveformPyramid>(samples), kRate);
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

    TimeAxis m_axis;
    std::unique_ptr<SpectrogramLayer> m_layer;
};

TEST_F(SpectrogramLayerTest, ZoomedOutTheFormantBandsAreSmoothNotSpeckledByPitchPulses) {
    load(vowelThenSilence());
    // 6.25 ms a pixel: several frames fall in each, and the picture shows their mean power.
    const QImage image = drawn(0.0, kVowelSeconds + kSilenceSeconds);
    const int x0 = 40, x1 = static_cast<int>(image.width() * (kVowelSeconds - 0.1) / 2.5);
    for (double hz : {700.0, 1220.0}) {
        const int row = rowOf(image, hz);
        EXPECT_EQ(isolatedBright(image, row, x0, x1, 20), 0) << hz << " Hz";
        EXPECT_LT(spread(image, row, x0, x1), 6.0) << hz << " Hz";
        EXPECT_LT(qGray(image.pixel((x0 + x1) / 2, row)), 128) << hz << " Hz is a dark band";
    }
}

TEST_F(SpectrogramLayerTest, AtAnyZoomNoPixelAlongAFormantIsBrighterThanItsNeighbours) {
    load(vowelThenSilence());
    for (double span : {0.05, 0.2, 0.6, 1.5}) {
        const double start = 0.5;
        const QImage image = drawn(start, start + span);
        for (double hz : {700.0, 1220.0, 2600.0})
            EXPECT_EQ(isolatedBright(image, rowOf(image, hz), 0, image.width(), 20), 0)
                << span << " s in view, " << hz << " Hz";
    }
}

TEST_F(SpectrogramLayerTest, ASilentStretchIsUniformlyWhite) {
    load(vowelThenSilence());
    const double total = kVowelSeconds + kSilenceSeconds;
    const QImage image = drawn(0.0, total);
    // 20 ms after the vowel the (10 ms) window no longer reaches it.
    const int from = static_cast<int>(std::ceil(image.width() * (kVowelSeconds + 0.02) / total));
    for (int y = 20; y < image.height() - 1; ++y)  // Below the title.
        for (int x = from; x < image.width(); ++x)
            ASSERT_EQ(qGray(image.pixel(x, y)), 255) << x << "," << y;
}

}  // namespace
}  // namespace prosodb::studio
