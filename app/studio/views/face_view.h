// app/studio/views/face_view.h: the face at the signal view's cursor: measured and fitted markers,
// front and profile, with the mouth outline.
#pragma once

#include <QColor>
#include <QWidget>
#include <optional>

#include "app/studio/models/face_frame.h"
#include "db/corpus.h"
#include "schema/session.h"

namespace prosodb::studio {

class TimeAxis;

// Two rows of two panels: the whole face, then the mouth enlarged; front (x to the viewer's
// right, y up: the speaker seen from the front) on the left, profile (z forward to the right,
// y up: the speaker's left side) on the right. Both panels of a row share one scale. Measured
// markers are filled dots, the fitted rig's virtual markers hollow squares; the mouth outline
// joins the lip markers of mouthOutlineMarkers() for each (broken where a marker is unseen).
// The text above gives the take, the fit, the frame and the marker error there; above it, a
// take made by prosodb synth-mocap (or aligned or fitted from one) gets a yellow banner saying
// "SYNTHETIC motion capture".
class FaceView : public QWidget {
    Q_OBJECT
public:
    static inline const QColor kMeasuredColour{31, 119, 180};
    static inline const QColor kFittedColour{230, 110, 10};

    explicit FaceView(QWidget* parent = nullptr);

    // Reads the bundle's take and fit (FaceFrames::load). A store or rig error is shown in
    // the view, not thrown: the rest of the studio goes on.
    void setBundle(db::Corpus& corpus, schema::RowId bundleId);
    void clear();
    // Follows the axis: its cursor (which playback moves), else the middle of its selection,
    // else the take's first frame. The axis must outlive the view or be followed by another.
    void follow(TimeAxis* axis);
    // Shows the frame nearest `seconds` (bundle clock); nullopt: the take's first frame.
    void setTime(std::optional<double> seconds);

    const FaceFrames& frames() const { return m_frames; }
    const FaceFrame& current() const { return m_current; }
    // The line of text above the panels: what is shown, or why nothing is.
    QString caption() const;
    // The banner's text (synthetic_banner.h), empty when what is shown is not synthetic.
    QString syntheticBanner() const;

    QSize sizeHint() const override { return {480, 760}; }
    QSize minimumSizeHint() const override { return {280, 400}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    void followAxis();

    FaceFrames m_frames;
    FaceFrame m_current;
    std::optional<double> m_time;
    QString m_error;
    TimeAxis* m_axis = nullptr;
};

}  // namespace prosodb::studio
