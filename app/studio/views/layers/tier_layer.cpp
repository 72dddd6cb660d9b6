// app/studio/views/layers/tier_layer.cpp: building and drawing a tier.
#include "app/studio/views/layers/tier_layer.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "app/studio/models/time_axis.h"
#include "app/studio/views/boundary_editor.h"
#include "schema/time.h"

namespace prosodb::studio {

namespace {

QString typeSuffix(schema::LevelType type) {
    switch (type) {
        case schema::LevelType::kSegment:
            return QStringLiteral("");
        case schema::LevelType::kEvent:
            return QStringLiteral(" ·");
        case schema::LevelType::kItem:
            return QStringLiteral(" ⌒");
    }
    return {};
}

}  // namespace

TierLayer::TierLayer(TimeAxis* axis,
                     const schema::LevelDef& level,
                     const schema::Annotation& annotation,
                     double rateHz,
                     QWidget* parent)
    : LayerWidget(axis, QString::fromStdString(level.name) + typeSuffix(level.type), 26, parent),
      m_level(QString::fromStdString(level.name)),
      m_type(level.type),
      m_rate(rateHz) {
    setMaximumHeight(30);
    setAnnotation(annotation);
}

void TierLayer::setAnnotation(const schema::Annotation& annotation) {
    const std::string level = m_level.toStdString();
    const double rateHz = m_rate;
    m_items.clear();
    for (const schema::Item& item : annotation.items) {
        if (item.level != level) continue;
        TierItem t;
        t.localId = item.localId;
        const std::string* label = item.label(level);
        if (!label && !item.labels.empty()) label = &item.labels.front().value;
        if (label) t.label = QString::fromStdString(*label);
        if (m_type == schema::LevelType::kSegment && item.sampleStart && item.sampleDur) {
            t.start = schema::segmentStartSeconds(*item.sampleStart, rateHz);
            t.end = schema::segmentEndSeconds(*item.sampleStart, *item.sampleDur, rateHz);
        } else if (m_type == schema::LevelType::kEvent && item.samplePoint) {
            t.start = t.end = schema::eventSeconds(*item.samplePoint, rateHz);
        } else if (m_type == schema::LevelType::kItem && item.derivedStart && item.derivedEnd) {
            // derivedEnd is the last sample spanned: the span ends where a segment ending there
            // would.
            t.start = schema::segmentStartSeconds(*item.derivedStart, rateHz);
            t.end = schema::segmentEndSeconds(*item.derivedEnd, 0, rateHz);
        } else {
            continue;
        }
        m_items.push_back(std::move(t));
    }
    std::stable_sort(m_items.begin(), m_items.end(),
                     [](const TierItem& a, const TierItem& b) { return a.start < b.start; });
    update();
}

void TierLayer::setEditor(BoundaryEditor* editor) {
    m_editor = editor;
    setMouseTracking(editor != nullptr);
    if (editor)
        connect(editor, &BoundaryEditor::preselectionChanged, this, qOverload<>(&QWidget::update));
}

std::optional<TierItem> TierLayer::itemAt(double seconds) const {
    const double slack = m_type == schema::LevelType::kEvent
                             ? 4 * axis()->visible().length() / std::max(1, width())
                             : 0;
    for (const TierItem& t : m_items) {
        if (seconds >= t.start - slack && seconds <= t.end + slack) return t;
    }
    return std::nullopt;
}

int TierLayer::itemsInView() const {
    const TimeSpan v = axis()->visible();
    return static_cast<int>(std::count_if(m_items.begin(), m_items.end(), [&](const TierItem& t) {
        return t.end >= v.start && t.start <= v.end;
    }));
}

void TierLayer::paintContent(QPainter& p) {
    const bool derived = m_type == schema::LevelType::kItem;
    p.fillRect(rect(), derived ? QColor(246, 244, 238) : QColor(240, 245, 250));
    const TimeSpan v = axis()->visible();
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.9);
    p.setFont(f);
    const QFontMetrics metrics(f);
    const int h = height();
    for (const TierItem& t : m_items) {
        if (t.end < v.start || t.start > v.end) continue;
        const double x0 = xAt(t.start);
        if (m_type == schema::LevelType::kEvent) {
            p.setPen(QPen(QColor(150, 40, 40), 1.5));
            p.drawLine(QPointF(x0, 2), QPointF(x0, h - 2));
            p.setPen(QColor(40, 40, 40));
            p.drawText(QRectF(x0 + 3, 0, 80, h), Qt::AlignLeft | Qt::AlignVCenter, t.label);
            continue;
        }
        const double x1 = std::max(x0 + 1, xAt(t.end));
        const QRectF box(x0, 2, x1 - x0, h - 5);
        if (derived) {
            p.setPen(QColor(170, 150, 110));
            p.setBrush(QColor(236, 228, 208));
            p.drawRoundedRect(box.adjusted(0.5, 0, -0.5, 0), 3, 3);
        } else {
            p.setPen(QPen(QColor(40, 70, 120), 1));
            p.drawLine(QPointF(x0, 0), QPointF(x0, h));
            p.drawLine(QPointF(x1, 0), QPointF(x1, h));
        }
        // An item reaching past the edges keeps its label in the part that is in view.
        const QRectF shown = box.intersected(QRectF(rect()));
        const QString text =
            metrics.elidedText(t.label, Qt::ElideRight, static_cast<int>(shown.width()) - 2);
        p.setPen(QColor(20, 20, 20));
        p.drawText(shown, Qt::AlignCenter, text);
    }
    p.setBrush(Qt::NoBrush);
    paintPreselected(p);
}

// The EMU-webApp's blue for the preselected boundary; a dashed line where a drag would put it.
void TierLayer::paintPreselected(QPainter& p) {
    if (!m_editor || !m_editor->preselected() || m_editor->preselected()->level != m_level) return;
    const double x = xAt(m_editor->secondsOf(*m_editor->preselected()));
    p.setPen(QPen(QColor(30, 100, 230), 3));
    p.drawLine(QPointF(x, 0), QPointF(x, height()));
    if (m_drag) {
        p.setPen(QPen(QColor(30, 100, 230), 1.5, Qt::DashLine));
        p.drawLine(QPointF(xAt(*m_drag), 0), QPointF(xAt(*m_drag), height()));
    }
}

void TierLayer::mousePressEvent(QMouseEvent* event) {
    if (m_editor) m_editor->setCurrentLevel(m_level);
    const auto& pre = m_editor ? m_editor->preselected() : std::nullopt;
    if (event->button() == Qt::LeftButton && pre && pre->level == m_level) {
        m_drag = m_editor->secondsOf(*pre);
        m_pressX = event->position().x();
        m_dragMoved = false;
        return;
    }
    LayerWidget::mousePressEvent(event);
}

void TierLayer::mouseMoveEvent(QMouseEvent* event) {
    const double t = timeAt(event->position().x());
    if (m_drag) {
        m_dragMoved = m_dragMoved || std::abs(event->position().x() - m_pressX) >= 3;
        if (m_dragMoved) m_drag = t;
        update();
        return;
    }
    if (m_editor && !(event->buttons() & Qt::LeftButton)) {
        m_editor->setCurrentLevel(m_level);
        const double grab = kGrabPixels * axis()->visible().length() / std::max(1, width());
        m_editor->preselect(m_type == schema::LevelType::kItem
                                ? std::nullopt
                                : m_editor->nearest(m_level, t, grab));
    }
    LayerWidget::mouseMoveEvent(event);
}

void TierLayer::mouseReleaseEvent(QMouseEvent* event) {
    if (!m_drag || event->button() != Qt::LeftButton) {
        LayerWidget::mouseReleaseEvent(event);
        return;
    }
    const double t = timeAt(event->position().x());
    m_drag.reset();
    if (!m_dragMoved) {
        // A click near a boundary, not a drag: it sets the cursor as anywhere else.
        axis()->setSelection(std::nullopt);
        axis()->setCursor(t);
        return;
    }
    const Boundary b = *m_editor->preselected();
    const std::int64_t tolerance =
        std::llround(kGrabPixels * axis()->visible().length() / std::max(1, width()) * m_rate);
    const std::int64_t target = m_editor->dragTarget(
        m_level, m_editor->sampleAt(m_type, t), event->modifiers() & Qt::ControlModifier,
        event->modifiers() & Qt::AltModifier, tolerance);
    if (target != b.sample) m_editor->moveBoundary(b, target);
    update();
}

// A double click selects the item under the pointer, as a click on a segment does in the
// EMU-webApp.
void TierLayer::mouseDoubleClickEvent(QMouseEvent* event) {
    if (auto t = itemAt(timeAt(event->position().x()))) {
        if (t->end > t->start) axis()->setSelection(TimeSpan{t->start, t->end});
    }
}

}  // namespace prosodb::studio
