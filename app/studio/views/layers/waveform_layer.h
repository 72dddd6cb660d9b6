// app/studio/views/layers/waveform_layer.h: the waveform, drawn column by column from the min/max
// pyramid.
#pragma once

#include <memory>

#include "app/studio/models/waveform_pyramid.h"
#include "app/studio/views/layers/layer_widget.h"

namespace prosodb::studio {

class WaveformLayer : public LayerWidget {
    Q_OBJECT
public:
    WaveformLayer(TimeAxis* axis, QWidget* parent = nullptr);

    // The pyramid is shared with whoever else draws or plays these samples.
    void setSignal(std::shared_ptr<const WaveformPyramid> pyramid, double rateHz);
    const WaveformPyramid* pyramid() const { return m_pyramid.get(); }

protected:
    void paintContent(QPainter& painter) override;

private:
    std::shared_ptr<const WaveformPyramid> m_pyramid;
    double m_rateHz = 0.0;
    float m_peak = 1.0f;  // The whole signal's largest magnitude, the vertical scale.
};

}  // namespace prosodb::studio
