// tests/charts/qt_app.h: the one QApplication of the charts tests (offscreen), and the figures
// they draw. Header-only: the charts test program globs only *_test.cpp files.
#pragma once

#include <QApplication>
#include <QColor>
#include <QImage>
#include <cmath>
#include <numbers>

#include "app/charts/figure.h"

namespace prosodb::testing {

// The application, created by ensureChartsApp and deleted by the test environment's tear-down
// (charts_environment_test.cpp), while Qt's globals still exist.
inline QApplication*& chartsAppSlot() {
    static QApplication* app = nullptr;
    return app;
}

// Creates the QApplication on first use, offscreen unless QT_QPA_PLATFORM is set. Tests call it
// in SetUp, so that a test that must start without an application (writeFigure's own) can.
inline void ensureChartsApp() {
    static int argc = 1;
    static char name[] = "charts_tests";
    static char* argv[] = {name, nullptr};
    if (chartsAppSlot() || QCoreApplication::instance()) return;
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    chartsAppSlot() = new QApplication(argc, argv);
}

// Two groups' F0 over 21 time-normalised points (0–100 %): group A falls from 140 to 100 Hz,
// group B rises from 100 to 180 Hz; sd 6 Hz (A) and 10 Hz (B). Palette colours.
inline charts::CurvePanel f0Panel() {
    charts::CurvePanel panel;
    panel.title = "F0";
    panel.xLabel = "normalised time (%)";
    panel.yLabel = "F0 (Hz)";
    charts::CurveSeries a{"AH0 (n = 12)", {}, {}, {}, {}};
    charts::CurveSeries b{"AH1 (n = 9)", {}, {}, {}, {}};
    for (int i = 0; i <= 20; ++i) {
        const double t = i / 20.0;
        a.x.push_back(100.0 * t);
        a.mean.push_back(140.0 - 40.0 * t);
        a.sd.push_back(6.0);
        b.x.push_back(100.0 * t);
        b.mean.push_back(100.0 + 80.0 * t);
        b.sd.push_back(10.0);
    }
    panel.series = {a, b};
    return panel;
}

// Two groups' mean durations of the vowel and of its syllable, in one unit (ms), with sds.
inline charts::BarPanel durationPanel() {
    charts::BarPanel panel;
    panel.title = "Duration";
    panel.yLabel = "duration (ms)";
    panel.categories = {"vowel", "syllable"};
    panel.groups = {{"AH0 (n = 12)", {62.0, 180.0}, {11.0, 25.0}, {}, {}},
                    {"AH1 (n = 9)", {95.0, 240.0}, {14.0, 30.0}, {}, {}}};
    return panel;
}

inline charts::ComparisonFigure twoGroupFigure() {
    charts::ComparisonFigure figure;
    figure.title = "AH0 vs AH1";
    figure.caption = "lines and bars: group means; bands and error bars: ± 1 sd";
    figure.panels = {f0Panel(), durationPanel()};
    return figure;
}

// The number of pixels of `image` within `tolerance` (per channel, 0–255) of `colour`.
inline int countPixels(const QImage& image, QColor colour, int tolerance, QRect area = {}) {
    const QRect r = area.isNull() ? image.rect() : area.intersected(image.rect());
    int n = 0;
    for (int y = r.top(); y <= r.bottom(); ++y) {
        for (int x = r.left(); x <= r.right(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - colour.red()) <= tolerance &&
                std::abs(c.green() - colour.green()) <= tolerance &&
                std::abs(c.blue() - colour.blue()) <= tolerance)
                ++n;
        }
    }
    return n;
}

// `colour` at `opacity` over white, as a translucent band shows where nothing else overlaps it.
inline QColor overWhite(QColor colour, double opacity) {
    auto mix = [&](int c) {
        return static_cast<int>(std::lround(c * opacity + 255.0 * (1.0 - opacity)));
    };
    return QColor(mix(colour.red()), mix(colour.green()), mix(colour.blue()));
}

}  // namespace prosodb::testing
