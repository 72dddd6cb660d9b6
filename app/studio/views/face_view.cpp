// app/studio/views/face_view.cpp: painting the face frame in two projections at two scales.
#include "app/studio/views/face_view.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "app/studio/models/time_axis.h"
#include "app/studio/panels/synthetic_banner.h"
#include "fitting/rig_definition.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

constexpr int kMargin = 6;
constexpr double kScaleBarMm = 10.0;
constexpr int kParameterRows = 10;  // Rows of the parameter bars' first column (k0 … k9).

// A panel shows head-frame axis `horizontal` (0 x, 2 z) across and y up.
struct Projection {
    QRectF rect;
    int horizontal = 0;
    FaceBox box;
    double scale = 1.0;  // Pixels per mm.

    QPointF at(const FacePoint& p) const {
        const double width = (box.high[static_cast<std::size_t>(horizontal)] -
                              box.low[static_cast<std::size_t>(horizontal)]) *
                             scale;
        const double height = (box.high[1] - box.low[1]) * scale;
        const double left = rect.left() + (rect.width() - width) / 2;
        const double bottom = rect.bottom() - (rect.height() - height) / 2;
        return {left + (p[static_cast<std::size_t>(horizontal)] -
                        box.low[static_cast<std::size_t>(horizontal)]) *
                           scale,
                bottom - (p[1] - box.low[1]) * scale};
    }
};

// The box with `mm` added on every side and `titleMm` more above, so that markers at its
// edges are whole and clear of the panel's title.
FaceBox padded(FaceBox box, double mm, double titleMm) {
    for (std::size_t a = 0; a < 3; ++a) {
        box.low[a] -= mm;
        box.high[a] += mm;
    }
    box.high[1] += titleMm;
    return box;
}

double span(const FaceBox& box, int axis) {
    return std::max(
        box.high[static_cast<std::size_t>(axis)] - box.low[static_cast<std::size_t>(axis)], 1.0);
}

// The outline through the markers in order, closed, broken where one is not drawn.
QPainterPath outlinePath(const Projection& view,
                         const std::vector<std::size_t>& outline,
                         const std::vector<FacePoint>& points,
                         const std::vector<std::uint8_t>* valid) {
    QPainterPath path;
    const std::size_t n = outline.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t a = outline[i], b = outline[(i + 1) % n];
        if (valid && (!(*valid)[a] || !(*valid)[b])) continue;
        path.moveTo(view.at(points[a]));
        path.lineTo(view.at(points[b]));
    }
    return path;
}

void drawPanel(QPainter& p,
               const Projection& view,
               const FaceFrames& frames,
               const FaceFrame& frame,
               const QString& title,
               double markerRadius,
               bool labelLips) {
    p.setPen(QColor(200, 200, 200));
    p.setBrush(Qt::white);
    p.drawRect(view.rect);
    p.setPen(QColor(90, 90, 90));
    p.drawText(view.rect.adjusted(4, 2, -4, -2), Qt::AlignLeft | Qt::AlignTop, title);
    const QPointF barStart(view.rect.left() + 6, view.rect.bottom() - 6);
    p.drawLine(barStart, barStart + QPointF(kScaleBarMm * view.scale, 0));
    p.drawText(QRectF(barStart.x(), barStart.y() - 16, 80, 14), Qt::AlignLeft | Qt::AlignBottom,
               QStringLiteral("%1 mm").arg(kScaleBarMm, 0, 'f', 0));
    if (!frame.valid()) return;
    p.save();
    p.setClipRect(view.rect);
    p.setRenderHint(QPainter::Antialiasing);
    p.setBrush(Qt::NoBrush);
    const std::vector<std::size_t>& outline = frames.mouthOutline();
    if (frame.hasFitted() && !outline.empty()) {
        p.setPen(QPen(FaceView::kFittedColour, 1.4, Qt::DashLine));
        p.drawPath(outlinePath(view, outline, frame.fitted, nullptr));
    }
    if (!outline.empty()) {
        p.setPen(QPen(FaceView::kMeasuredColour, 1.6));
        p.drawPath(outlinePath(view, outline, frame.measured, &frame.measuredValid));
    }
    if (frame.hasFitted()) {
        p.setPen(QPen(FaceView::kFittedColour, 1.3));
        const double r = markerRadius + 0.8;
        for (const FacePoint& point : frame.fitted)
            p.drawRect(QRectF(view.at(point) - QPointF(r, r), QSizeF(2 * r, 2 * r)));
    }
    p.setPen(Qt::NoPen);
    p.setBrush(FaceView::kMeasuredColour);
    for (std::size_t m = 0; m < frame.measured.size(); ++m) {
        if (frame.measuredValid[m])
            p.drawEllipse(view.at(frame.measured[m]), markerRadius, markerRadius);
    }
    if (labelLips) {
        QFont small = p.font();
        small.setPointSizeF(small.pointSizeF() * 0.75);
        p.setFont(small);
        p.setPen(QColor(110, 110, 110));
        double centre = 0.0;
        int seen = 0;
        for (std::size_t m : outline) {
            if (!frame.measuredValid[m]) continue;
            centre += frame.measured[m][1];
            ++seen;
        }
        centre /= std::max(seen, 1);
        for (std::size_t m : outline) {
            if (!frame.measuredValid[m]) continue;
            const QString name = QString::fromStdString(frames.markerNames()[m]).section(u':', -1);
            const bool upper = frame.measured[m][1] >= centre;
            p.drawText(view.at(frame.measured[m]) + QPointF(-12, upper ? -7 : 15), name);
        }
    }
    p.restore();
}

// The fit's 19 parameters at the frame in two columns, each a bar over its bounds filled from 0
// (or the nearer bound) to the value.
void drawParameters(QPainter& p,
                    const QRectF& area,
                    const FaceFrames& frames,
                    const FaceFrame& frame) {
    p.save();
    QFont small = p.font();
    small.setPointSizeF(small.pointSizeF() * 0.8);
    p.setFont(small);
    const QFontMetricsF metrics(small);
    const double rowHeight = std::max(metrics.height(), area.height() / (kParameterRows + 1));
    p.setPen(QColor(90, 90, 90));
    p.drawText(QRectF(area.left(), area.top(), area.width(), rowHeight),
               Qt::AlignLeft | Qt::AlignVCenter,
               QObject::tr("fitted parameters at this frame (bars span each parameter's bounds)"));
    const double columnWidth = (area.width() - kMargin) / 2;
    const auto& names = fitting::rigParameterNames();
    double nameWidth = 0.0;
    for (const std::string& name : names)
        nameWidth = std::max(
            nameWidth,
            metrics.horizontalAdvance(QStringLiteral("k18 %1 ").arg(QString::fromStdString(name))));
    const double valueWidth = metrics.horizontalAdvance(QStringLiteral(" -0.000"));
    for (int k = 0; k < fitting::kRigParameters; ++k) {
        const double left = area.left() + (k < kParameterRows ? 0.0 : columnWidth + kMargin);
        const double top = area.top() + rowHeight * (1 + k % kParameterRows);
        p.setPen(QColor(90, 90, 90));
        p.drawText(QRectF(left, top, nameWidth, rowHeight), Qt::AlignLeft | Qt::AlignVCenter,
                   QStringLiteral("k%1 %2").arg(k).arg(
                       QString::fromStdString(names[static_cast<std::size_t>(k)])));
        const QRectF bar(left + nameWidth, top + rowHeight * 0.2,
                         columnWidth - nameWidth - valueWidth, rowHeight * 0.6);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(230, 230, 230));
        p.drawRect(bar);
        if (!frame.parameters) continue;
        const double lo = frames.lowerBound(k), hi = frames.upperBound(k);
        const double value = (*frame.parameters)[static_cast<std::size_t>(k)];
        const auto xOf = [&](double v) {
            return bar.left() +
                   (std::clamp(v, lo, hi) - lo) / std::max(hi - lo, 1e-12) * bar.width();
        };
        const double from = xOf(std::clamp(0.0, lo, hi)), to = xOf(value);
        p.setBrush(FaceView::kFittedColour);
        p.drawRect(QRectF(std::min(from, to), bar.top(), std::max(std::abs(to - from), 1.0),
                          bar.height()));
        p.setPen(QColor(90, 90, 90));
        p.drawText(QRectF(bar.right(), top, valueWidth, rowHeight),
                   Qt::AlignRight | Qt::AlignVCenter, QString::number(value, 'f', 3));
    }
    p.restore();
}

// Front and profile of `box` side by side in `row`, at one scale.
std::pair<Projection, Projection> layoutRow(const QRectF& row, const FaceBox& box) {
    const double gap = kMargin;
    const double across = span(box, 0) + span(box, 2);
    const double scale = std::min((row.width() - gap) / across, row.height() / span(box, 1));
    const double frontWidth = (row.width() - gap) * span(box, 0) / across;
    Projection front{QRectF(row.left(), row.top(), frontWidth, row.height()), 0, box, scale};
    Projection profile{QRectF(row.left() + frontWidth + gap, row.top(),
                              row.width() - frontWidth - gap, row.height()),
                       2, box, scale};
    return {front, profile};
}

}  // namespace

FaceView::FaceView(QWidget* parent) : QWidget(parent) {
    setAutoFillBackground(true);
    setMinimumSize(minimumSizeHint());
}

void FaceView::setBundle(db::Corpus& corpus, schema::RowId bundleId) {
    m_error.clear();
    try {
        m_frames = FaceFrames::load(corpus, bundleId);
    } catch (const schema::Error& e) {
        m_frames = FaceFrames();
        m_error = QString::fromStdString(e.where() + ": " + e.message());
    }
    m_current = FaceFrame{};
    if (m_axis)
        followAxis();
    else
        setTime(std::nullopt);
    update();
}

void FaceView::clear() {
    m_frames = FaceFrames();
    m_current = FaceFrame{};
    m_time.reset();
    m_error.clear();
    update();
}

void FaceView::follow(TimeAxis* axis) {
    if (m_axis) disconnect(m_axis, nullptr, this, nullptr);
    m_axis = axis;
    if (!axis) return;
    connect(axis, &TimeAxis::cursorChanged, this, &FaceView::followAxis);
    connect(axis, &TimeAxis::selectionChanged, this, &FaceView::followAxis);
    connect(axis, &QObject::destroyed, this, [this] { m_axis = nullptr; });
    followAxis();
}

void FaceView::followAxis() {
    if (!m_axis) return;
    if (const std::optional<double> cursor = m_axis->cursor()) {
        setTime(*cursor);
    } else if (const std::optional<TimeSpan> selection = m_axis->selection()) {
        setTime((selection->start + selection->end) / 2);
    } else {
        setTime(std::nullopt);
    }
}

void FaceView::setTime(std::optional<double> seconds) {
    m_time = seconds;
    std::int64_t wanted = -1;
    if (seconds)
        wanted = m_frames.frameAt(*seconds).value_or(-1);
    else if (m_frames.frames() > 0)
        wanted = 0;
    // The same frame again draws nothing new; outside the take the caption names the time.
    if (wanted >= 0 && wanted == m_current.frame) return;
    if (wanted != m_current.frame) m_current = m_frames.frame(wanted);
    update();
}

QString FaceView::caption() const {
    if (!m_error.isEmpty()) return tr("Cannot show the face: %1").arg(m_error);
    if (!m_frames.hasTake()) return QString::fromStdString(m_frames.status());
    QStringList lines;
    QString source = QString::fromStdString(m_frames.takeDescription());
    source += m_frames.hasFit()
                  ? QStringLiteral(" · ") + QString::fromStdString(m_frames.fitDescription())
                  : QStringLiteral(" · ") + QString::fromStdString(m_frames.status());
    lines << source;
    if (!m_current.valid()) {
        lines << tr("cursor at %1 s is outside the take (%2–%3 s)")
                     .arg(m_time.value_or(0.0), 0, 'f', 3)
                     .arg(m_frames.startTime(), 0, 'f', 3)
                     .arg(m_frames.endTime(), 0, 'f', 3);
        return lines.join(u'\n');
    }
    const auto unseen =
        std::count(m_current.measuredValid.begin(), m_current.measuredValid.end(), std::uint8_t{0});
    lines << tr("frame %1 of %2 at %3 s · %4 of %5 markers seen")
                 .arg(m_current.frame)
                 .arg(m_frames.frames())
                 .arg(m_current.time, 0, 'f', 3)
                 .arg(static_cast<qlonglong>(m_current.measured.size()) - unseen)
                 .arg(m_current.measured.size());
    if (m_current.hasFitted() && std::isfinite(m_current.rmsErrorMm)) {
        lines << tr("marker error as drawn: RMS %1 mm, largest %2 mm at %3")
                     .arg(m_current.rmsErrorMm, 0, 'f', 2)
                     .arg(m_current.maxErrorMm, 0, 'f', 2)
                     .arg(QString::fromStdString(m_frames.markerNames()[m_current.maxErrorMarker]));
        lines << (m_frames.headPoseCorrected()
                      ? tr("the solver's: %1 mm; its head-pose correction undone")
                      : tr("the solver's: %1 mm"))
                     .arg(m_current.storedErrorMm, 0, 'f', 2);
    } else if (m_frames.hasFit()) {
        lines << tr("the fit has no solution at this frame (no markers seen)");
    }
    return lines.join(u'\n');
}

QString FaceView::syntheticBanner() const {
    return m_error.isEmpty() && m_frames.synthetic() ? syntheticBannerText(m_frames.syntheticNote())
                                                     : QString();
}

void FaceView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    QRectF all = QRectF(rect()).adjusted(kMargin, kMargin, -kMargin, -kMargin);
    const QFontMetricsF metrics(font());
    if (const QString banner = syntheticBanner(); !banner.isEmpty()) {
        QFont bold = font();
        bold.setBold(true);
        const int flags = Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap;
        const QRectF text =
            QFontMetricsF(bold).boundingRect(all.adjusted(6, 0, -6, 0), flags, banner);
        const QRectF band(all.left(), all.top(), all.width(), text.height() + 8);
        p.setPen(kSyntheticBorder);
        p.setBrush(kSyntheticBackground);
        p.drawRect(band);
        p.setFont(bold);
        p.setPen(Qt::black);
        p.drawText(band.adjusted(6, 0, -6, 0), flags, banner);
        p.setFont(font());
        all.setTop(band.bottom() + kMargin);
    }
    const QString text = caption();
    const QRectF captionRect(all.left(), all.top(), all.width(),
                             metrics.height() * (text.count(u'\n') + 1) + 4);
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(captionRect, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, text);
    if (!m_frames.hasTake()) return;

    const double legendHeight = metrics.height() + 6;
    const double parametersHeight =
        m_frames.hasFit() ? (kParameterRows + 1) * metrics.height() * 0.9 + kMargin : 0.0;
    const QRectF body(
        all.left(), captionRect.bottom() + kMargin, all.width(),
        all.bottom() - legendHeight - parametersHeight - captionRect.bottom() - 2 * kMargin);
    // Each row asks for the height its boxes need at the full width, and gets its share.
    const FaceBox face = padded(m_frames.faceBox(), 6.0, 10.0);
    const FaceBox mouth = padded(m_frames.mouthBox(), 0.0, 4.0);
    const double faceWant =
        span(face, 1) * (body.width() - kMargin) / (span(face, 0) + span(face, 2));
    const double mouthWant =
        span(mouth, 1) * (body.width() - kMargin) / (span(mouth, 0) + span(mouth, 2));
    const double share = std::min(1.0, (body.height() - kMargin) / (faceWant + mouthWant));
    const QRectF faceRow(body.left(), body.top(), body.width(), faceWant * share);
    const QRectF mouthRow(body.left(), faceRow.bottom() + kMargin, body.width(), mouthWant * share);
    const auto [faceFront, faceProfile] = layoutRow(faceRow, face);
    const auto [mouthFront, mouthProfile] = layoutRow(mouthRow, mouth);
    drawPanel(p, faceFront, m_frames, m_current, tr("front"), 2.4, false);
    drawPanel(p, faceProfile, m_frames, m_current, tr("profile (left side)"), 2.4, false);
    drawPanel(p, mouthFront, m_frames, m_current, tr("mouth, front"), 3.4, true);
    drawPanel(p, mouthProfile, m_frames, m_current, tr("mouth, profile"), 3.4, false);

    // Legend.
    const double y = mouthRow.bottom() + kMargin + metrics.height() / 2 + 2;
    double x = all.left() + 6;
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(kMeasuredColour);
    p.drawEllipse(QPointF(x, y), 3.4, 3.4);
    p.setPen(palette().color(QPalette::WindowText));
    const QString measured = tr("measured, lip outline");
    p.drawText(QPointF(x + 8, y + metrics.ascent() / 2 - 1), measured);
    x += 8 + metrics.horizontalAdvance(measured) + 18;
    p.setPen(QPen(kFittedColour, 1.3));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(x - 4.2, y - 4.2, 8.4, 8.4));
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(QPointF(x + 8, y + metrics.ascent() / 2 - 1),
               m_frames.hasFit() ? tr("fitted rig, dashed outline") : tr("fitted rig: none"));
    p.setRenderHint(QPainter::Antialiasing, false);
    if (m_frames.hasFit()) {
        const double top = y + legendHeight / 2 + kMargin;
        drawParameters(p, QRectF(all.left(), top, all.width(), parametersHeight - kMargin),
                       m_frames, m_current);
    }
}

}  // namespace prosodb::studio
