// app/studio/views/layers/layer_widget.h: the base of every signal-view layer: a strip drawn
// against the shared time axis, with selection by dragging, the cursor by clicking and zoom by the
// wheel.
#pragma once

#include <QWidget>
#include <optional>

namespace prosodb::studio {

class TimeAxis;

class LayerWidget : public QWidget {
    Q_OBJECT
public:
    LayerWidget(TimeAxis* axis, QString title, int height, QWidget* parent = nullptr);

    const QString& title() const { return m_title; }
    TimeAxis* axis() const { return m_axis; }

protected:
    // Draws the layer's content over the whole rect; the base adds the title, the selection
    // and the cursor on top.
    virtual void paintContent(QPainter& painter) = 0;
    void setTitle(QString title);
    double xAt(double seconds) const;
    double timeAt(double x) const;

    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    TimeAxis* m_axis;
    QString m_title;
    std::optional<double> m_dragStart;  // Seconds where the press was.
    bool m_dragged = false;
};

}  // namespace prosodb::studio
