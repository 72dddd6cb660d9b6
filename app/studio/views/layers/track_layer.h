// app/studio/views/layers/track_layer.h: one column of a stored track (F0, intensity, an SSFF
// track) as a curve against the shared time axis, with its value range on the left.
#pragma once

#include <QColor>

#include "app/studio/views/layers/layer_widget.h"
#include "schema/track.h"

namespace prosodb::studio {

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
    // The value range shown, from the track's non-gap values with 5% headroom.
    double minimum() const { return m_min; }
    double maximum() const { return m_max; }
    // Frames drawn at the current zoom (for tests: scrolling changes them).
    int framesInView() const;

protected:
    void paintContent(QPainter& painter) override;

private:
    schema::Track m_track;
    int m_column;
    QColor m_colour;
    double m_gap;
    double m_min = 0.0;
    double m_max = 1.0;
};

}  // namespace prosodb::studio
