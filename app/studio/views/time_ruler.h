// app/studio/views/time_ruler.h: the time scale above the layers (seconds, ticks at 1-2-5 steps).
#pragma once

#include "app/studio/views/layers/layer_widget.h"

namespace prosodb::studio {

class TimeRuler : public LayerWidget {
    Q_OBJECT
public:
    explicit TimeRuler(TimeAxis* axis, QWidget* parent = nullptr);

    // The tick step in seconds for a span shown `width` pixels wide: the smallest of
    // 1, 2, 5 × 10^k leaving at least `minPixels` between ticks.
    static double tickStep(double spanSeconds, int width, double minPixels = 80);

protected:
    void paintContent(QPainter& painter) override;
};

}  // namespace prosodb::studio
