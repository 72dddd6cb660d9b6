// app/studio/panels/synthetic_banner.cpp: the synthetic marker's banner label.
#include "app/studio/panels/synthetic_banner.h"

#include <QLabel>

namespace prosodb::studio {

QString syntheticBannerText(const std::string& note) {
    return QString::fromStdString(analysis::syntheticMarkerText(note));
}

QLabel* makeSyntheticBanner(QWidget* parent) {
    auto* banner = new QLabel(parent);
    banner->setObjectName(QStringLiteral("syntheticBanner"));
    banner->setWordWrap(true);
    banner->setStyleSheet(QStringLiteral("QLabel { background: %1; border: 1px solid %2; color: "
                                         "black; font-weight: bold; padding: 4px; }")
                              .arg(kSyntheticBackground.name(), kSyntheticBorder.name()));
    banner->hide();
    return banner;
}

void showSyntheticBanner(QLabel* banner, const std::optional<std::string>& note) {
    banner->setText(note ? syntheticBannerText(*note) : QString());
    banner->setVisible(note.has_value());
}

}  // namespace prosodb::studio
