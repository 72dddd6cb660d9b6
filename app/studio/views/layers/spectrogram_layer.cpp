// app/studio/views/layers/spectrogram_layer.cpp: scheduling and caching spectrogram tiles, and
// painting the view from them with the overlays.
#include "app/studio/views/layers/spectrogram_layer.h"

#include <QCoreApplication>
#include <QImage>
#include <QPainter>
#include <QPointer>
#include <QThreadPool>
#include <algorithm>
#include <cmath>

#include "app/studio/models/time_axis.h"
#include "app/studio/models/waveform_pyramid.h"
#include "app/studio/views/layers/spectrogram_overlay.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

// The part of the settings that changes what a tile holds.
bool layerSameAnalysis(const SpectrogramSettings& a, const SpectrogramSettings& b) {
    return a.viewToHz == b.viewToHz && a.windowSeconds == b.windowSeconds &&
           a.frequencyStepHz == b.frequencyStepHz;
}

}  // namespace

SpectrogramLayer::SpectrogramLayer(TimeAxis* axis, QWidget* parent)
    : LayerWidget(axis, QString(), 130, parent) {
    connect(axis, &TimeAxis::visibleChanged, this, &SpectrogramLayer::requestVisibleTiles);
    updateTitle();
}

void SpectrogramLayer::updateTitle() {
    setTitle(tr("Spectrogram 0–%1 Hz, %2 s window")
                 .arg(m_settings.viewToHz, 0, 'f', 0)
                 .arg(m_settings.windowSeconds));
}

void SpectrogramLayer::setSignal(std::shared_ptr<const WaveformPyramid> pyramid, double rateHz) {
    m_pyramid = std::move(pyramid);
    m_rateHz = rateHz;
    restart();
}

void SpectrogramLayer::setSettings(const SpectrogramSettings& settings) {
    const bool analysis = !layerSameAnalysis(settings, m_settings);
    m_settings = settings;
    updateTitle();
    if (analysis) {
        restart();
    } else {
        update();
    }
}

void SpectrogramLayer::restart() {
    ++m_generation;
    m_tiles.clear();
    m_pending.clear();
    m_grid.reset();
    m_problem.clear();
    m_shape = {};
    if (m_pyramid && m_pyramid->samples() > 0 && m_rateHz > 0) {
        try {
            m_grid = spectrogramGrid(m_pyramid->samples(), m_rateHz, m_settings);
            // No columns: only the bands and their frequencies.
            m_shape = computeSpectrogramTile({}, m_rateHz, m_settings, *m_grid, 0, 0, 0);
        } catch (const schema::Error& e) {
            m_grid.reset();
            m_problem = QString::fromStdString(e.what());
        }
    }
    requestVisibleTiles();
    update();
}

void SpectrogramLayer::setFormants(std::optional<schema::Track> fm) {
    m_formants = std::move(fm);
    update();
}

void SpectrogramLayer::setPitch(std::optional<schema::Track> f0) {
    m_pitch = std::move(f0);
    update();
}

void SpectrogramLayer::setIntensity(std::optional<schema::Track> intensity) {
    m_intensity = std::move(intensity);
    update();
}

void SpectrogramLayer::setShowFormants(bool on) {
    m_showFormants = on;
    update();
}

void SpectrogramLayer::setShowPitch(bool on) {
    m_showPitch = on;
    update();
}

int SpectrogramLayer::levelForView() const {
    if (!m_grid) return 0;
    const double perPixel = axis()->visible().length() / std::max(1, width());
    int level = 0;
    while (level < 30 && m_grid->step * std::ldexp(1.0, level + 1) <= perPixel) ++level;
    return level;
}

double SpectrogramLayer::columnStepForView() const {
    return m_grid ? m_grid->step * std::ldexp(1.0, levelForView()) : 0.0;
}

SpectrogramColumns SpectrogramLayer::columnsAt(int level) const {
    SpectrogramColumns c;
    if (!m_grid) return c;
    const double span = std::ldexp(1.0, level);
    c.step = m_grid->step * span;
    c.firstTime = m_grid->firstTime + 0.5 * (span - 1.0) * m_grid->step;
    // Columns whose window reaches the signal; beyond them is silence.
    const double reach = m_settings.windowSeconds + 0.5 * c.step;
    c.minColumn = static_cast<std::int64_t>(std::floor((-reach - c.firstTime) / c.step));
    c.maxColumn =
        static_cast<std::int64_t>(std::ceil((axis()->duration() + reach - c.firstTime) / c.step));
    c.bins = m_shape.bins;
    c.firstHz = m_shape.firstHz;
    c.binHz = m_shape.binHz;
    c.column = [this, level](std::int64_t column) -> const float* {
        const std::int64_t index =
            column >= 0 ? column / kTileColumns : -((-column + kTileColumns - 1) / kTileColumns);
        auto it = m_tiles.constFind(Key{level, index});
        if (it == m_tiles.constEnd()) return nullptr;
        const auto offset =
            static_cast<std::size_t>(column - it->firstColumn) * static_cast<std::size_t>(it->bins);
        return it->db.data() + offset;
    };
    return c;
}

void SpectrogramLayer::requestVisibleTiles() {
    if (!m_grid || !m_pyramid) return;
    const int level = levelForView();
    const SpectrogramColumns columns = columnsAt(level);
    const TimeSpan v = axis()->visible();
    // One column beyond each edge, for the interpolation at the edges.
    const std::int64_t lo = std::max(
        columns.minColumn,
        static_cast<std::int64_t>(std::floor((v.start - columns.firstTime) / columns.step)) - 1);
    const std::int64_t hi = std::min(
        columns.maxColumn,
        static_cast<std::int64_t>(std::ceil((v.end - columns.firstTime) / columns.step)) + 1);
    if (hi < lo) return;
    auto tileOf = [](std::int64_t c) {
        return c >= 0 ? c / kTileColumns : -((-c + kTileColumns - 1) / kTileColumns);
    };
    for (std::int64_t index = tileOf(lo); index <= tileOf(hi); ++index) {
        const Key key{level, index};
        if (m_tiles.contains(key) || m_pending.contains(key)) continue;
        m_pending.insert(key);
        QPointer<SpectrogramLayer> self(this);
        std::shared_ptr<const WaveformPyramid> signal = m_pyramid;
        const double rate = m_rateHz;
        const int generation = m_generation;
        const SpectrogramSettings settings = m_settings;
        const SpectrogramGrid grid = *m_grid;
        QThreadPool::globalInstance()->start([self, signal, rate, settings, grid, key, generation] {
            SpectrogramTile tile =
                computeSpectrogramTile(signal->raw(), rate, settings, grid, key.level,
                                       key.index * kTileColumns, kTileColumns);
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
    m_tiles.insert(key, tile);
    ++m_tilesVersion;
    update();
}

SpectrogramRaster SpectrogramLayer::renderView(int width, int height) const {
    if (!m_grid) return {};
    const TimeSpan v = axis()->visible();
    return renderSpectrogram(columnsAt(levelForView()), m_settings, v.start, v.end, width, height);
}

void SpectrogramLayer::paintContent(QPainter& p) {
    if (!m_problem.isEmpty()) {
        p.setPen(QColor(176, 0, 32));
        p.drawText(rect(), Qt::AlignCenter, m_problem);
        return;
    }
    if (!m_grid) return;
    const TimeSpan v = axis()->visible();
    const TimeSpanKey span{v.start, v.end};
    if (!(m_picture.span == span) || m_picture.size != size() ||
        !(m_picture.settings == m_settings) || m_picture.generation != m_generation ||
        m_picture.tilesVersion != m_tilesVersion) {
        const SpectrogramRaster raster = renderView(width(), height());
        m_picture = {span, size(), m_settings, m_generation, m_tilesVersion, QImage()};
        if (raster.width > 0)
            m_picture.image = QImage(raster.grey.data(), raster.width, raster.height, raster.width,
                                     QImage::Format_Grayscale8)
                                  .copy();
    }
    if (!m_picture.image.isNull()) p.drawImage(QPoint(0, 0), m_picture.image);
    OverlayFrame frame;
    frame.rect = QRectF(0, 0, width(), height());
    frame.startSeconds = v.start;
    frame.endSeconds = v.end;
    frame.topHz = m_settings.viewToHz;
    if (m_showFormants && m_formants)
        paintFormantSpeckle(p, *m_formants, frame, m_intensity ? &*m_intensity : nullptr);
    if (m_showPitch && m_pitch) paintPitchOverSpectrogram(p, *m_pitch, frame);
}

}  // namespace prosodb::studio
