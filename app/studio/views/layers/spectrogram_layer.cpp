// app/studio/views/layers/spectrogram_layer.cpp: scheduling, caching and drawing spectrogram tiles.
#include "app/studio/views/layers/spectrogram_layer.h"

#include <QCoreApplication>
#include <QPainter>
#include <QPointer>
#include <QThreadPool>
#include <algorithm>
#include <cmath>

#include "app/studio/models/time_axis.h"
#include "app/studio/models/waveform_pyramid.h"

namespace prosodb::studio {

SpectrogramLayer::SpectrogramLayer(TimeAxis* axis, QWidget* parent)
    : LayerWidget(axis, tr("Spectrogram 0–5 kHz"), 130, parent) {
    connect(axis, &TimeAxis::visibleChanged, this, &SpectrogramLayer::requestVisibleTiles);
}

void SpectrogramLayer::setSignal(std::shared_ptr<const WaveformPyramid> pyramid, double rateHz) {
    m_pyramid = std::move(pyramid);
    m_rateHz = rateHz;
    ++m_generation;
    m_tiles.clear();
    m_pending.clear();
    m_referenceDb = -200.0;
    requestVisibleTiles();
    update();
}

void SpectrogramLayer::setNarrowBand(bool narrow) {
    if (narrow == m_narrow) return;
    m_narrow = narrow;
    ++m_generation;
    m_tiles.clear();
    m_pending.clear();
    requestVisibleTiles();
    update();
}

int SpectrogramLayer::levelForView() const {
    const double perPixel = axis()->visible().length() / std::max(1, width());
    int level = 0;
    while (level < 30 && kFinestStep * std::ldexp(1.0, level + 1) <= perPixel) ++level;
    return level;
}

double SpectrogramLayer::stepForView() const {
    return kFinestStep * std::ldexp(1.0, levelForView());
}

void SpectrogramLayer::requestVisibleTiles() {
    if (!m_pyramid || m_pyramid->samples() == 0 || m_rateHz <= 0) return;
    const int level = levelForView();
    const double step = kFinestStep * std::ldexp(1.0, level);
    const double tileSeconds = step * kTileFrames;
    const TimeSpan v = axis()->visible();
    const auto first = static_cast<std::int64_t>(std::floor(v.start / tileSeconds));
    const auto last =
        static_cast<std::int64_t>(std::floor(std::min(v.end, axis()->duration()) / tileSeconds));
    SpectrogramSettings settings;
    settings.maxFrequencyHz = kMaxFrequencyHz;
    settings.windowSeconds = m_narrow ? 0.03 : 0.005;
    for (std::int64_t index = first; index <= last; ++index) {
        const Key key{level, index};
        if (m_tiles.contains(key) || m_pending.contains(key)) continue;
        m_pending.insert(key);
        QPointer<SpectrogramLayer> self(this);
        std::shared_ptr<const WaveformPyramid> signal = m_pyramid;
        const double rate = m_rateHz;
        const int generation = m_generation;
        QThreadPool::globalInstance()->start([self, signal, rate, settings, step, key, generation] {
            SpectrogramTile tile = computeSpectrogramTile(signal->raw(), rate, settings, step,
                                                          key.index * kTileFrames, kTileFrames);
            // Delivered on the UI thread, where the QPointer check is safe.
            QMetaObject::invokeMethod(
                qApp,
                [self, key, generation, tile = std::move(tile)] {
                    if (self) self->tileDone(key, generation, tile);
                },
                Qt::QueuedConnection);
        });
    }
}

void SpectrogramLayer::tileDone(Key key, int generation, const SpectrogramTile& tile) {
    if (generation != m_generation) return;
    m_pending.remove(key);
    for (int f = 0; f < tile.frames; ++f) {
        for (int b = 0; b < tile.bins; ++b)
            m_referenceDb =
                std::max(m_referenceDb, tile.at(f, b) + emphasisDb(tile.firstHz + b * tile.binHz));
    }
    m_tiles.insert(key, Cached{tile, {}, 0.0});
    update();
}

double SpectrogramLayer::emphasisDb(double hz) {
    return kPreEmphasis * std::log2(std::max(hz, 50.0) / 1000.0);
}

QImage SpectrogramLayer::toImage(const SpectrogramTile& tile) const {
    QImage image(tile.frames, tile.bins, QImage::Format_Grayscale8);
    const double floor = m_referenceDb - kDynamicRange;
    for (int b = 0; b < tile.bins; ++b) {
        const double emphasis = emphasisDb(tile.firstHz + tile.binHz * b);
        uchar* line = image.scanLine(tile.bins - 1 - b);
        for (int f = 0; f < tile.frames; ++f) {
            const double v =
                std::clamp((tile.at(f, b) + emphasis - floor) / kDynamicRange, 0.0, 1.0);
            line[f] = static_cast<uchar>(std::lround(255 * (1 - v)));
        }
    }
    return image;
}

void SpectrogramLayer::paintContent(QPainter& p) {
    if (!m_pyramid) return;
    const int level = levelForView();
    const double step = kFinestStep * std::ldexp(1.0, level);
    const double tileSeconds = step * kTileFrames;
    const TimeSpan v = axis()->visible();
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    const auto first = static_cast<std::int64_t>(std::floor(v.start / tileSeconds));
    const auto last = static_cast<std::int64_t>(std::floor(v.end / tileSeconds));
    for (std::int64_t index = first; index <= last; ++index) {
        auto it = m_tiles.find(Key{level, index});
        if (it == m_tiles.end()) continue;
        if (it->image.isNull() || it->imageReference != m_referenceDb) {
            it->image = toImage(it->tile);
            it->imageReference = m_referenceDb;
        }
        const double x0 = xAt(static_cast<double>(index) * tileSeconds);
        const double x1 = xAt(static_cast<double>(index + 1) * tileSeconds);
        // Below 10 kHz sampling the spectrum stops at Nyquist, under the layer's 5 kHz top.
        const double top =
            std::min(1.0, (it->tile.firstHz + it->tile.bins * it->tile.binHz) / kMaxFrequencyHz);
        p.drawImage(QRectF(x0, height() * (1 - top), x1 - x0, height() * top), it->image);
    }
}

}  // namespace prosodb::studio
