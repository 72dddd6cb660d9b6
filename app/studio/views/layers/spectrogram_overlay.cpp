// app/studio/views/layers/spectrogram_overlay.cpp: formant dots and the pitch line.
#include "app/studio/views/layers/spectrogram_overlay.h"

#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>

namespace prosodb::studio {

namespace {

// The frames of `track` whose times fall in the view, one either side for lines leaving it.
std::pair<std::int64_t, std::int64_t> overlayFrames(const schema::Track& track,
                                                    const OverlayFrame& frame) {
    const std::int64_t n = track.frames();
    if (n == 0 || !(track.frameRate > 0)) return {0, -1};
    const auto first = static_cast<std::int64_t>(
        std::floor((frame.startSeconds - track.startTime) * track.frameRate));
    const auto last = static_cast<std::int64_t>(
        std::ceil((frame.endSeconds - track.startTime) * track.frameRate));
    return {std::max<std::int64_t>(0, first), std::min(n - 1, last)};
}

}  // namespace

void paintFormantSpeckle(QPainter& painter,
                         const schema::Track& fm,
                         const OverlayFrame& frame,
                         const schema::Track* intensity) {
    const auto [first, last] = overlayFrames(fm, frame);
    // The loudest intensity in view, and the intensity frame nearest a time.
    double loudest = -std::numeric_limits<double>::infinity();
    if (intensity) {
        const auto [i0, i1] = overlayFrames(*intensity, frame);
        for (std::int64_t i = i0; i <= i1; ++i) {
            const double v = intensity->values[static_cast<std::size_t>(i * intensity->columns)];
            if (std::isfinite(v)) loudest = std::max(loudest, v);
        }
    }
    auto audible = [&](double t) {
        if (!intensity || !std::isfinite(loudest)) return true;
        const auto i = std::clamp<std::int64_t>(
            std::llround((t - intensity->startTime) * intensity->frameRate), 0,
            intensity->frames() - 1);
        const double v = intensity->values[static_cast<std::size_t>(i * intensity->columns)];
        return std::isfinite(v) && v >= loudest - kFormantDynamicRangeDb;
    };
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(QRgb(kFormantRgb)));
    const double r = 0.5 * kFormantDotPixels;
    for (std::int64_t i = first; i <= last; ++i) {
        const double t = fm.startTime + static_cast<double>(i) / fm.frameRate;
        if (t < frame.startSeconds || t > frame.endSeconds || !audible(t)) continue;
        for (int c = 0; c < fm.columns; ++c) {
            const double hz = fm.values[static_cast<std::size_t>(i * fm.columns + c)];
            if (!(hz > 0) || hz > frame.topHz) continue;
            painter.drawEllipse(QPointF(frame.x(t), frame.y(hz, 0.0, frame.topHz)), r, r);
        }
    }
    painter.restore();
}

void paintPitchOverSpectrogram(QPainter& painter,
                               const schema::Track& f0,
                               const OverlayFrame& frame) {
    const auto [first, last] = overlayFrames(f0, frame);
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    const QColor blue{QRgb(kPitchRgb)};
    painter.setPen(QPen(blue, 2.0));
    painter.setBrush(Qt::NoBrush);
    QPainterPath path;
    int run = 0;  // Voiced frames in the current stretch.
    QPointF lone;
    auto endRun = [&] {
        if (run == 1) {
            painter.setBrush(blue);
            painter.drawEllipse(lone, 1.5, 1.5);
            painter.setBrush(Qt::NoBrush);
        }
        run = 0;
    };
    for (std::int64_t i = first; i <= last; ++i) {
        const double hz = f0.values[static_cast<std::size_t>(i * f0.columns)];
        if (!(hz > 0)) {
            endRun();
            continue;
        }
        const double t = f0.startTime + static_cast<double>(i) / f0.frameRate;
        const QPointF p(frame.x(t), frame.y(std::clamp(hz, kPitchFloorHz, kPitchCeilingHz),
                                            kPitchFloorHz, kPitchCeilingHz));
        if (run == 0) {
            path.moveTo(p);
            lone = p;
        } else {
            path.lineTo(p);
        }
        ++run;
    }
    endRun();
    painter.drawPath(path);
    // The scale, right-aligned inside the rect as Praat writes it beside its picture.
    painter.setPen(blue);
    const QFontMetrics fm = painter.fontMetrics();
    const QRectF r = frame.rect;
    const QString top = QStringLiteral("%1 Hz").arg(kPitchCeilingHz, 0, 'f', 0);
    const QString bottom = QStringLiteral("%1 Hz").arg(kPitchFloorHz, 0, 'f', 0);
    painter.drawText(QPointF(r.right() - fm.horizontalAdvance(top) - 3, r.top() + fm.ascent() + 1),
                     top);
    painter.drawText(QPointF(r.right() - fm.horizontalAdvance(bottom) - 3, r.bottom() - 3), bottom);
    painter.restore();
}

}  // namespace prosodb::studio
