// app/studio/views/layers/layer_widget.cpp: common painting and mouse handling of the layers.
#include "app/studio/views/layers/layer_widget.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <cmath>

#include "app/studio/models/time_axis.h"

namespace prosodb::studio {

LayerWidget::LayerWidget(TimeAxis* axis, QString title, int height, QWidget* parent)
    : QWidget(parent), m_axis(axis), m_title(std::move(title)) {
    setMinimumHeight(height);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    setAttribute(Qt::WA_OpaquePaintEvent);
    connect(axis, &TimeAxis::visibleChanged, this, qOverload<>(&QWidget::update));
    connect(axis, &TimeAxis::selectionChanged, this, qOverload<>(&QWidget::update));
    connect(axis, &TimeAxis::cursorChanged, this, qOverload<>(&QWidget::update));
}

void LayerWidget::setTitle(QString title) {
    m_title = std::move(title);
    update();
}

double LayerWidget::xAt(double seconds) const {
    return m_axis->xAt(seconds, width());
}
double LayerWidget::timeAt(double x) const {
    return m_axis->timeAt(x, width());
}

void LayerWidget::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    paintContent(p);
    if (auto sel = m_axis->selection()) {
        const double x0 = xAt(sel->start);
        const double x1 = std::max(x0 + 1, xAt(sel->end));
        p.fillRect(QRectF(x0, 0, x1 - x0, height()), QColor(66, 133, 244, 48));
        p.setPen(QColor(66, 133, 244, 160));
        p.drawLine(QPointF(x0, 0), QPointF(x0, height()));
        p.drawLine(QPointF(x1, 0), QPointF(x1, height()));
    }
    if (auto c = m_axis->cursor()) {
        p.setPen(QPen(QColor(220, 30, 30), 1));
        p.drawLine(QPointF(xAt(*c), 0), QPointF(xAt(*c), height()));
    }
    if (!m_title.isEmpty()) {
        QFont f = font();
        f.setPointSizeF(f.pointSizeF() * 0.85);
        p.setFont(f);
        const QRect box = p.fontMetrics().boundingRect(m_title).adjusted(-3, -1, 3, 1);
        const QRect at(2, 2, box.width(), box.height());
        p.fillRect(at, QColor(255, 255, 255, 200));
        p.setPen(QColor(60, 60, 60));
        p.drawText(at, Qt::AlignCenter, m_title);
    }
    p.setPen(QColor(200, 200, 200));
    p.drawLine(0, height() - 1, width(), height() - 1);
}

void LayerWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    m_dragStart = timeAt(event->position().x());
    m_dragged = false;
}

void LayerWidget::mouseMoveEvent(QMouseEvent* event) {
    if (!m_dragStart) return;
    const double t = timeAt(event->position().x());
    if (!m_dragged && std::abs(xAt(t) - xAt(*m_dragStart)) < 3) return;
    m_dragged = true;
    m_axis->setSelection(TimeSpan{*m_dragStart, t});
}

void LayerWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (!m_dragStart || event->button() != Qt::LeftButton) return;
    if (!m_dragged) {
        m_axis->setSelection(std::nullopt);
        m_axis->setCursor(*m_dragStart);
    }
    m_dragStart.reset();
}

// The wheel zooms around the pointer; with Shift (or a horizontal wheel) it scrolls.
void LayerWidget::wheelEvent(QWheelEvent* event) {
    const QPoint delta = event->angleDelta();
    const bool horizontal =
        (event->modifiers() & Qt::ShiftModifier) || std::abs(delta.x()) > std::abs(delta.y());
    const double steps = (horizontal ? (delta.x() ? delta.x() : delta.y()) : delta.y()) / 120.0;
    if (horizontal) {
        m_axis->scroll(-0.1 * steps);
    } else {
        m_axis->zoom(std::pow(0.8, steps), timeAt(event->position().x()));
    }
    event->accept();
}

}  // namespace prosodb::studio
