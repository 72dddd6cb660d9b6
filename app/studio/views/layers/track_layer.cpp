// app/studio/views/layers/track_layer.cpp: drawing a track as connected runs between gaps.
#include "app/studio/views/layers/track_layer.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>

#include "app/studio/models/time_axis.h"

namespace prosodb::studio {

namespace {

QString layerTitle(const schema::Track& t, int column) {
    QString title = QString::fromStdString(t.name);
    if (t.columns > 1) title += QStringLiteral("[%1]").arg(column);
    if (!t.unit.empty()) title += QStringLiteral(" (%1)").arg(QString::fromStdString(t.unit));
    return title;
}

}  // namespace

TrackLayer::TrackLayer(TimeAxis* axis,
                       const schema::Track& track,
                       int column,
                       QColor colour,
                       double gapValue,
                       QWidget* parent)
    : LayerWidget(axis, layerTitle(track, column), 64, parent),
      m_track(track),
      m_column(column),
      m_colour(colour),
      m_gap(gapValue) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (std::int64_t f = 0; f < m_track.frames(); ++f) {
        const double v = m_track.values[static_cast<std::size_t>(f * m_track.columns + m_column)];
        if (!std::isfinite(v) || v == m_gap) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (lo <= hi) {
        const double pad = std::max(0.05 * (hi - lo), 1e-9);
        m_min = lo - pad;
        m_max = hi + pad;
    }
}

int TrackLayer::framesInView() const {
    const TimeSpan v = axis()->visible();
    const double rate = m_track.frameRate;
    const auto first = std::max<std::int64_t>(
        0, static_cast<std::int64_t>(std::ceil((v.start - m_track.startTime) * rate)));
    const auto last = std::min<std::int64_t>(
        m_track.frames() - 1,
        static_cast<std::int64_t>(std::floor((v.end - m_track.startTime) * rate)));
    return last >= first ? static_cast<int>(last - first + 1) : 0;
}

void TrackLayer::paintContent(QPainter& p) {
    const double top = 4;
    const double bottom = height() - 4;
    auto yOf = [&](double v) { return bottom - (v - m_min) / (m_max - m_min) * (bottom - top); };
    const TimeSpan v = axis()->visible();
    const double rate = m_track.frameRate;
    const auto first = std::max<std::int64_t>(
        0, static_cast<std::int64_t>(std::floor((v.start - m_track.startTime) * rate)) - 1);
    const auto last = std::min<std::int64_t>(
        m_track.frames() - 1,
        static_cast<std::int64_t>(std::ceil((v.end - m_track.startTime) * rate)) + 1);
    QPainterPath path;
    bool open = false;
    for (std::int64_t f = first; f <= last; ++f) {
        const double value =
            m_track.values[static_cast<std::size_t>(f * m_track.columns + m_column)];
        if (!std::isfinite(value) || value == m_gap) {
            open = false;
            continue;
        }
        const QPointF at(xAt(m_track.startTime + static_cast<double>(f) / rate), yOf(value));
        if (open)
            path.lineTo(at);
        else
            path.moveTo(at);
        open = true;
    }
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(m_colour, 1.6));
    p.drawPath(path);
    // Single voiced frames between gaps would vanish as zero-length paths.
    p.setBrush(m_colour);
    if (last - first < width() / 4) {
        for (std::int64_t f = first; f <= last; ++f) {
            const double value =
                m_track.values[static_cast<std::size_t>(f * m_track.columns + m_column)];
            if (std::isfinite(value) && value != m_gap) {
                p.drawEllipse(
                    QPointF(xAt(m_track.startTime + static_cast<double>(f) / rate), yOf(value)),
                    1.8, 1.8);
            }
        }
    }
    p.setRenderHint(QPainter::Antialiasing, false);
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.8);
    p.setFont(f);
    p.setPen(QColor(110, 110, 110));
    p.drawText(QRectF(0, top, width() - 4, 14), Qt::AlignRight | Qt::AlignTop,
               QString::number(m_max, 'f', 0));
    p.drawText(QRectF(0, bottom - 14, width() - 4, 14), Qt::AlignRight | Qt::AlignBottom,
               QString::number(m_min, 'f', 0));
}

}  // namespace prosodb::studio
