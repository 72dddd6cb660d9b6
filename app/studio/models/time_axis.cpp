// app/studio/models/time_axis.cpp: clamping and zooming the shared time axis.
#include "app/studio/models/time_axis.h"

#include <algorithm>

namespace prosodb::studio {

void TimeAxis::reset(double durationSeconds) {
    m_duration = std::max(0.0, durationSeconds);
    m_visible = {0.0, m_duration};
    m_selection.reset();
    m_cursor.reset();
    emit visibleChanged();
    emit selectionChanged();
    emit cursorChanged();
}

void TimeAxis::setVisible(TimeSpan span) {
    const double length = std::clamp(span.length(), std::min(kMinSpan, m_duration), m_duration);
    // A span shorter than the minimum grows around its centre.
    const double start =
        std::clamp(span.start - (length - span.length()) / 2, 0.0, m_duration - length);
    const TimeSpan next{start, start + length};
    if (next.start == m_visible.start && next.end == m_visible.end) return;
    m_visible = next;
    emit visibleChanged();
}

void TimeAxis::zoom(double factor, std::optional<double> anchor) {
    if (factor <= 0) return;
    const double at = anchor.value_or((m_visible.start + m_visible.end) / 2);
    const double length = m_visible.length() * factor;
    // The anchor keeps its place on screen.
    const double share = m_visible.length() > 0 ? (at - m_visible.start) / m_visible.length() : 0.5;
    const double minLength = std::min(kMinSpan, m_duration);
    const double clamped = std::clamp(length, minLength, m_duration);
    setVisible({at - share * clamped, at - share * clamped + clamped});
}

void TimeAxis::scroll(double fraction) {
    const double shift = fraction * m_visible.length();
    setVisible({m_visible.start + shift, m_visible.end + shift});
}

void TimeAxis::showAll() {
    setVisible({0.0, m_duration});
}

void TimeAxis::zoomToSelection() {
    if (m_selection && m_selection->length() > 0) setVisible(*m_selection);
}

void TimeAxis::setSelection(std::optional<TimeSpan> span) {
    if (span) {
        TimeSpan s{std::clamp(std::min(span->start, span->end), 0.0, m_duration),
                   std::clamp(std::max(span->start, span->end), 0.0, m_duration)};
        span = s;
    }
    m_selection = span;
    emit selectionChanged();
}

void TimeAxis::setCursor(std::optional<double> seconds) {
    m_cursor = seconds;
    emit cursorChanged();
}

double TimeAxis::timeAt(double x, int width) const {
    if (width <= 0) return m_visible.start;
    return m_visible.start + x / width * m_visible.length();
}

double TimeAxis::xAt(double seconds, int width) const {
    if (m_visible.length() <= 0) return 0.0;
    return (seconds - m_visible.start) / m_visible.length() * width;
}

}  // namespace prosodb::studio
