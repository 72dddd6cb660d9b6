// app/studio/views/time_ruler.cpp: ticks and their labels.
#include "app/studio/views/time_ruler.h"

#include <QPainter>
#include <cmath>

#include "app/studio/models/time_axis.h"

namespace prosodb::studio {

TimeRuler::TimeRuler(TimeAxis* axis, QWidget* parent) : LayerWidget(axis, QString(), 22, parent) {
    setMaximumHeight(22);
}

double TimeRuler::tickStep(double spanSeconds, int width, double minPixels) {
    if (spanSeconds <= 0 || width <= 0) return 1.0;
    const double minStep = spanSeconds * minPixels / width;
    double decade = std::pow(10.0, std::floor(std::log10(minStep)));
    for (;;) {
        for (double m : {1.0, 2.0, 5.0}) {
            if (m * decade >= minStep) return m * decade;
        }
        decade *= 10;
    }
}

void TimeRuler::paintContent(QPainter& p) {
    p.fillRect(rect(), QColor(248, 248, 248));
    const TimeSpan v = axis()->visible();
    const double step = tickStep(v.length(), width());
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step))));
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    p.setFont(f);
    p.setPen(QColor(80, 80, 80));
    for (double t = std::ceil(v.start / step) * step; t <= v.end; t += step) {
        const double x = xAt(t);
        p.drawLine(QPointF(x, height() - 6), QPointF(x, height()));
        p.drawText(QPointF(x + 3, height() - 8),
                   QString::number(t, 'f', decimals) + QStringLiteral(" s"));
    }
}

}  // namespace prosodb::studio
