// app/studio/views/layers/spectrogram_overlay.h: what Praat's sound editor draws over its
// spectrogram: the formants as red dots ("speckle") and the pitch as a blue line on its own
// right-hand scale.
#pragma once

#include <QRectF>

#include "schema/track.h"

class QPainter;

namespace prosodb::studio {

// Maps a view (seconds across, hertz up) onto a rectangle of the widget.
struct OverlayFrame {
    QRectF rect;
    double startSeconds = 0.0;
    double endSeconds = 1.0;  // > startSeconds.
    double topHz = 5000.0;    // The rect's top edge; its bottom is 0 Hz.

    double x(double seconds) const {
        return rect.left() + (seconds - startSeconds) / (endSeconds - startSeconds) * rect.width();
    }
    double y(double hz, double bottomHz, double topHzOfScale) const {
        return rect.bottom() - (hz - bottomHz) / (topHzOfScale - bottomHz) * rect.height();
    }
};

// Praat's red, and the dot's diameter in pixels.
inline constexpr unsigned kFormantRgb = 0xff0000;
inline constexpr double kFormantDotPixels = 3.0;
inline constexpr unsigned kPitchRgb = 0x0000ff;
// Praat's pitch view range (its sound editor's "Pitch settings" defaults).
inline constexpr double kPitchFloorHz = 75.0;
inline constexpr double kPitchCeilingHz = 500.0;

// Praat's "Formant settings...: dynamic range": frames this far below the loudest in view get
// no dots, so that silence shows none.
inline constexpr double kFormantDynamicRangeDb = 30.0;

// One dot per frame and formant (column) in view: frame i at startTime + i / frameRate s.
// Formants of 0 Hz, NaN or above the frame's topHz are absent and not drawn. With an intensity
// track (dB), frames whose nearest intensity is more than kFormantDynamicRangeDb below the
// loudest intensity in view are left out, as Praat leaves them out; without one every frame is
// drawn.
void paintFormantSpeckle(QPainter& painter,
                         const schema::Track& fm,
                         const OverlayFrame& frame,
                         const schema::Track* intensity = nullptr);

// The voiced stretches of an F0 track as a blue line (an isolated voiced frame as a dot) on a
// linear kPitchFloorHz … kPitchCeilingHz scale, labelled at the right edge; 0 Hz (unvoiced) and
// NaN frames break it, values outside the scale are clipped at its edges.
void paintPitchOverSpectrogram(QPainter& painter,
                               const schema::Track& f0,
                               const OverlayFrame& frame);

}  // namespace prosodb::studio
