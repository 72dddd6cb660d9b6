// app/studio/views/layers/waveform_layer.cpp: min/max columns, or a line through the samples when
// zoomed in.
#include "app/studio/views/layers/waveform_layer.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "app/studio/models/time_axis.h"

namespace prosodb::studio {

WaveformLayer::WaveformLayer(TimeAxis* axis, QWidget* parent)
    : LayerWidget(axis, tr("Waveform"), 110, parent) {}

void WaveformLayer::setSignal(std::shared_ptr<const WaveformPyramid> pyramid, double rateHz) {
    m_pyramid = std::move(pyramid);
    m_rateHz = rateHz;
    const MinMax all = m_pyramid ? m_pyramid->range(0, m_pyramid->samples()) : MinMax{};
    m_peak = std::max({std::abs(all.min), std::abs(all.max), 1e-6f});
    update();
}

void WaveformLayer::paintContent(QPainter& p) {
    const double mid = height() / 2.0;
    p.setPen(QColor(225, 225, 225));
    p.drawLine(QPointF(0, mid), QPointF(width(), mid));
    if (!m_pyramid || m_pyramid->samples() == 0 || m_rateHz <= 0) return;
    const TimeSpan v = axis()->visible();
    // Sample k sits at (k + 0.5) / rate, as in dsp::Sound.
    const double first = v.start * m_rateHz - 0.5;
    const double last = v.end * m_rateHz - 0.5;
    const double scale = (mid - 4) / m_peak;
    const QColor ink(30, 60, 110);
    if (last - first > width()) {
        const std::vector<MinMax> cols = m_pyramid->columns(first, last, width());
        p.setPen(ink);
        for (int x = 0; x < width(); ++x) {
            const MinMax& c = cols[static_cast<std::size_t>(x)];
            p.drawLine(QPointF(x + 0.5, mid - c.max * scale),
                       QPointF(x + 0.5, mid - c.min * scale));
        }
        return;
    }
    // Fewer samples than pixels: a polyline through them, with dots once they are far apart.
    const std::span<const float> raw = m_pyramid->raw();
    const auto lo = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor(first)));
    const auto hi = std::min<std::int64_t>(m_pyramid->samples() - 1,
                                           static_cast<std::int64_t>(std::ceil(last)));
    QPainterPath path;
    for (std::int64_t k = lo; k <= hi; ++k) {
        const QPointF at(xAt((static_cast<double>(k) + 0.5) / m_rateHz),
                         mid - raw[static_cast<std::size_t>(k)] * scale);
        if (k == lo)
            path.moveTo(at);
        else
            path.lineTo(at);
    }
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(ink, 1.2));
    p.drawPath(path);
    if (hi > lo && width() / static_cast<double>(hi - lo) > 6) {
        p.setBrush(ink);
        for (std::int64_t k = lo; k <= hi; ++k) {
            p.drawEllipse(QPointF(xAt((static_cast<double>(k) + 0.5) / m_rateHz),
                                  mid - raw[static_cast<std::size_t>(k)] * scale),
                          2, 2);
        }
    }
}

}  // namespace prosodb::studio
