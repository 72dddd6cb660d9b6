// app/studio/panels/synthetic_banner.h: the "SYNTHETIC motion capture" marker the studio shows
// wherever what it draws comes from a synthetic take.
#pragma once

#include <QColor>
#include <QString>
#include <optional>
#include <string>

#include "app/analysis/synthetic_mark.h"

class QLabel;
class QWidget;

namespace prosodb::studio {

// Every marker starts with these words, so that a reader (and a test) finds them.
inline constexpr const char* kSyntheticMarker = analysis::kSyntheticDataMarker;
// The banner's colours, those of the demo report's note on its synthetic motion capture.
inline const QColor kSyntheticBackground{255, 243, 205};
inline const QColor kSyntheticBorder{224, 192, 96};

// analysis::syntheticMarkerText(note) for a widget: "SYNTHETIC motion capture (prosodb
// synth-mocap, rig default, …), not a recording".
QString syntheticBannerText(const std::string& note);

// A label in the banner's colours, hidden until showSyntheticBanner gives it a note.
QLabel* makeSyntheticBanner(QWidget* parent = nullptr);
// Shows syntheticBannerText(note) in the label, or hides it without a note.
void showSyntheticBanner(QLabel* banner, const std::optional<std::string>& note);

}  // namespace prosodb::studio
