// app/studio/views/layers/track_layer.h: one column of a stored track (F0, intensity, a formant,
// an SSFF track) as a curve against the shared time axis, with its value range on the left, and
// its hand correction: frames selected by dragging and deleted, a point dragged to a new value.
#pragma once

#include <QColor>
#include <QPointer>
#include <optional>

#include "app/studio/models/time_axis.h"
#include "app/studio/views/layers/layer_widget.h"
#include "schema/track.h"

class QKeyEvent;

namespace prosodb::studio {

class BoundaryEditor;

class TrackLayer : public LayerWidget {
    Q_OBJECT
public:
    // `gapValue`: values equal to it are gaps (F0's 0 for unvoiced frames); NaN: none.
    TrackLayer(TimeAxis* axis,
               const schema::Track& track,
               int column,
               QColor colour,
               double gapValue,
               QWidget* parent = nullptr);

    const schema::Track& track() const { return m_track; }
    int column() const { return m_column; }
    // The value range shown, from the track's non-gap values with 5% headroom, kept when the
    // track is corrected so that the curve does not jump.
    double minimum() const { return m_min; }
    double maximum() const { return m_max; }
    // Frames drawn at the current zoom (for tests: scrolling changes them).
    int framesInView() const;

    // Corrections go to the corpus of the editor's session, as its user, and are announced
    // through its edited() and refused() signals, so that they share the Edit menu's undo, the
    // history and the status line with boundary edits. nullptr (the default): not editable.
    void setEditor(BoundaryEditor* editor);
    // Shows another version of the track (after an edit, undo or redo); same name and bundle.
    void setTrack(const schema::Track& track);

    // The time range selected by a drag in this layer, until the selection changes elsewhere.
    const std::optional<TimeSpan>& frameSelection() const { return m_frameSelection; }
    // Deletes the selected frames of this layer's column (allColumns: of every column of the
    // track, as Shift+Delete does); false (refused() says why) when nothing is selected here or
    // the store refuses.
    bool deleteSelection(bool allColumns = false);
    // Sets the frame nearest `seconds` to `value` (a point moved); false when refused.
    bool moveValue(double seconds, double value);
    // Delete and Backspace (with Shift: all columns) while this layer has a frame selection.
    bool handleKey(const QKeyEvent& event);

    // The value at height y of the layer and back, over the range shown.
    double valueAt(double y) const;
    double yOf(double value) const;
    // The frame whose point is drawn within a few pixels of (x, y), if any.
    std::optional<std::int64_t> pointNear(double x, double y) const;

protected:
    void paintContent(QPainter& painter) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    double valueOf(std::int64_t frame) const;
    double timeOf(std::int64_t frame) const;
    bool editable() const;

    schema::Track m_track;
    int m_column;
    QColor m_colour;
    double m_gap;
    double m_min = 0.0;
    double m_max = 1.0;
    QPointer<BoundaryEditor> m_editor;
    std::optional<TimeSpan> m_frameSelection;
    bool m_selecting = false;                 // A press here that may become a selection.
    std::optional<std::int64_t> m_dragFrame;  // The point being dragged.
    std::optional<double> m_dragValue;        // Where it would go.
};

}  // namespace prosodb::studio
