// app/studio/views/layers/track_layer.cpp: drawing a track as connected runs between gaps, and
// correcting it through db::TrackEditor.
#include "app/studio/views/layers/track_layer.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "app/studio/models/corpus_session.h"
#include "app/studio/views/boundary_editor.h"
#include "db/corpus.h"
#include "db/edit_log.h"
#include "db/track_editor.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

// How near (pixels) a press must be to a point to drag it rather than select frames.
constexpr double kTrackGrabPixels = 5.0;

QString layerTitle(const schema::Track& t, int column) {
    QString title = QString::fromStdString(t.name);
    if (t.columns > 1) title += QStringLiteral("[%1]").arg(column);
    if (!t.unit.empty()) title += QStringLiteral(" (%1)").arg(QString::fromStdString(t.unit));
    if (t.version > 0) title += TrackLayer::tr(", corrected (version %1)").arg(t.version);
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
    // A selection made in another layer (or cleared) is no longer this layer's.
    connect(axis, &TimeAxis::selectionChanged, this, [this] {
        if (m_selecting) return;
        const auto sel = this->axis()->selection();
        if (!sel || !m_frameSelection || sel->start != m_frameSelection->start ||
            sel->end != m_frameSelection->end)
            m_frameSelection.reset();
    });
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
    if (m_dragFrame && m_dragValue) {
        p.setPen(QPen(m_colour.darker(150), 1.2, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(QPointF(xAt(timeOf(*m_dragFrame)), yOf(*m_dragValue)), 4, 4);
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

double TrackLayer::yOf(double value) const {
    const double top = 4;
    const double bottom = height() - 4;
    return bottom - (value - m_min) / (m_max - m_min) * (bottom - top);
}

double TrackLayer::valueAt(double y) const {
    const double top = 4;
    const double bottom = height() - 4;
    return m_min + (bottom - y) / (bottom - top) * (m_max - m_min);
}

double TrackLayer::valueOf(std::int64_t frame) const {
    return m_track.values[static_cast<std::size_t>(frame * m_track.columns + m_column)];
}

double TrackLayer::timeOf(std::int64_t frame) const {
    return m_track.startTime + static_cast<double>(frame) / m_track.frameRate;
}

std::optional<std::int64_t> TrackLayer::pointNear(double x, double y) const {
    const double t = timeAt(x);
    const auto centre =
        static_cast<std::int64_t>(std::llround((t - m_track.startTime) * m_track.frameRate));
    std::optional<std::int64_t> best;
    double bestDistance = kTrackGrabPixels;
    // The frames within the grab distance in x: a few at any zoom where points can be told apart.
    const double framesPerPixel =
        axis()->visible().length() * m_track.frameRate / std::max(1, width());
    const auto reach = static_cast<std::int64_t>(std::ceil(kTrackGrabPixels * framesPerPixel)) + 1;
    for (std::int64_t f = std::max<std::int64_t>(0, centre - reach);
         f <= std::min(m_track.frames() - 1, centre + reach); ++f) {
        const double value = valueOf(f);
        if (!std::isfinite(value) || value == m_gap) continue;
        const double d = std::hypot(xAt(timeOf(f)) - x, yOf(value) - y);
        if (d <= bestDistance) {
            bestDistance = d;
            best = f;
        }
    }
    return best;
}

void TrackLayer::setEditor(BoundaryEditor* editor) {
    m_editor = editor;
}

void TrackLayer::setTrack(const schema::Track& track) {
    m_track = track;
    setTitle(layerTitle(m_track, m_column));
    m_dragFrame.reset();
    m_dragValue.reset();
    setToolTip(QString());
    update();
}

bool TrackLayer::editable() const {
    return m_editor && m_editor->session() && m_editor->session()->corpus();
}

namespace {

// Runs one correction, turning a schema::Error into the editor's refused().
bool runTrackEdit(BoundaryEditor& editor,
                  schema::RowId bundleId,
                  const std::function<void(db::TrackEditor&)>& edit) {
    db::Corpus* corpus = editor.session()->corpus();
    try {
        db::TrackEditor trackEditor(*corpus, editor.user().toStdString());
        edit(trackEditor);
    } catch (const schema::Error& e) {
        emit editor.refused(QString::fromStdString(e.where() + ": " + e.message()));
        return false;
    }
    const auto last = corpus->editLog().newestDone();
    emit editor.edited(bundleId,
                       last ? QString::fromStdString(db::describeEdit(*last)) : QString());
    return true;
}

}  // namespace

bool TrackLayer::deleteSelection(bool allColumns) {
    if (!editable()) return false;
    if (!m_frameSelection) {
        emit m_editor->refused(tr("Drag over the frames of %1 to delete first.").arg(title()));
        return false;
    }
    const TimeSpan span = *m_frameSelection;
    std::optional<int> column;
    if (m_track.columns > 1 && !allColumns) column = m_column;
    const bool done = runTrackEdit(*m_editor, m_track.bundleId, [&](db::TrackEditor& e) {
        e.deleteFrames(m_track.bundleId, m_track.name, span.start, span.end, column);
    });
    if (done) m_frameSelection.reset();
    return done;
}

bool TrackLayer::moveValue(double seconds, double value) {
    if (!editable()) return false;
    return runTrackEdit(*m_editor, m_track.bundleId, [&](db::TrackEditor& e) {
        e.setValue(m_track.bundleId, m_track.name, seconds, value, m_column);
    });
}

bool TrackLayer::handleKey(const QKeyEvent& event) {
    if (!m_frameSelection || !editable()) return false;
    if (event.key() != Qt::Key_Delete && event.key() != Qt::Key_Backspace) return false;
    deleteSelection(event.modifiers() & Qt::ShiftModifier);
    return true;
}

void TrackLayer::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton && editable()) {
        if (const auto frame = pointNear(event->position().x(), event->position().y())) {
            m_dragFrame = frame;
            m_dragValue.reset();
            return;
        }
        // A boundary preselected in a tier must not take this layer's Delete.
        m_editor->preselect(std::nullopt);
    }
    m_selecting = true;
    LayerWidget::mousePressEvent(event);
}

void TrackLayer::mouseMoveEvent(QMouseEvent* event) {
    if (m_dragFrame) {
        m_dragValue = valueAt(event->position().y());
        setToolTip(
            tr("%1 %2").arg(*m_dragValue, 0, 'f', 1).arg(QString::fromStdString(m_track.unit)));
        update();
        return;
    }
    LayerWidget::mouseMoveEvent(event);
}

void TrackLayer::mouseReleaseEvent(QMouseEvent* event) {
    if (m_dragFrame) {
        const std::int64_t frame = *m_dragFrame;
        const std::optional<double> value = m_dragValue;
        m_dragFrame.reset();
        m_dragValue.reset();
        update();
        // A press on a point without a move is a click: the cursor goes there.
        if (!value) {
            axis()->setCursor(timeOf(frame));
            return;
        }
        moveValue(timeOf(frame), *value);
        return;
    }
    LayerWidget::mouseReleaseEvent(event);
    m_selecting = false;
    // A drag leaves the axis's selection as this layer's; a click clears both.
    if (event->button() == Qt::LeftButton) m_frameSelection = axis()->selection();
}

}  // namespace prosodb::studio
