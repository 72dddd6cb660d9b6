// app/studio/models/time_axis.h: the one time axis every layer of the signal view shares: the
// visible span, the selection and the play cursor, in seconds.
#pragma once

#include <QObject>
#include <optional>

namespace prosodb::studio {

struct TimeSpan {
    double start = 0.0;  // Seconds.
    double end = 0.0;
    double length() const { return end - start; }
};

// The visible span always lies within [0, duration] and is at least kMinSpan long (or the
// whole signal when that is shorter). Every change emits visibleChanged or selectionChanged.
class TimeAxis : public QObject {
    Q_OBJECT
public:
    static constexpr double kMinSpan = 0.001;  // Seconds: about 20 samples at 20 kHz.

    explicit TimeAxis(QObject* parent = nullptr) : QObject(parent) {}

    double duration() const { return m_duration; }
    TimeSpan visible() const { return m_visible; }
    std::optional<TimeSpan> selection() const { return m_selection; }
    std::optional<double> cursor() const { return m_cursor; }

    // A new signal: shows all of it and clears the selection and cursor. duration < 0 is 0.
    void reset(double durationSeconds);
    // Clamped to the signal, keeping the requested length when it fits.
    void setVisible(TimeSpan span);
    // factor < 1 zooms in, > 1 out, around `anchor` seconds (the centre when unset).
    void zoom(double factor, std::optional<double> anchor = std::nullopt);
    // Moves the view by `fraction` of its length (negative: earlier).
    void scroll(double fraction);
    void showAll();
    // Shows the selection with nothing around it; does nothing without a selection.
    void zoomToSelection();
    void setSelection(std::optional<TimeSpan> span);
    void setCursor(std::optional<double> seconds);

    // Between pixels of a layer `width` pixels wide and seconds of the visible span.
    double timeAt(double x, int width) const;
    double xAt(double seconds, int width) const;

signals:
    void visibleChanged();
    void selectionChanged();
    void cursorChanged();

private:
    double m_duration = 0.0;
    TimeSpan m_visible;
    std::optional<TimeSpan> m_selection;
    std::optional<double> m_cursor;
};

}  // namespace prosodb::studio
