// app/studio/synthetic_banner.cpp: the synthetic marker's text, its banner label and its place in figures.
#include "app/studio/synthetic_banner.h"

#include <QLabel>

#include <variant>

#include "app/pipeline/synth_mocap.h"

namespace prosodb::studio {

QString syntheticBannerText(const std::string& note) {
    QString details = QString::fromStdString(note).trimmed();
    const QString mark = QString::fromUtf8(pipeline::kSyntheticMark);
    if (details.startsWith(mark)) details = details.mid(mark.size());
    while (details.startsWith(u':') || details.startsWith(u' ')) details.remove(0, 1);
    const QString marker = QString::fromUtf8(kSyntheticMarker);
    return details.isEmpty() ? QObject::tr("%1, not a recording").arg(marker) : QObject::tr("%1 (%2), not a recording").arg(marker, details);
}

QLabel* makeSyntheticBanner(QWidget* parent) {
    auto* banner = new QLabel(parent);
    banner->setObjectName(QStringLiteral("syntheticBanner"));
    banner->setWordWrap(true);
    banner->setStyleSheet(QStringLiteral("QLabel { background: %1; border: 1px solid %2; color: black; font-weight: bold; padding: 4px; }")
                              .arg(kSyntheticBackground.name(), kSyntheticBorder.name()));
    banner->hide();
    return banner;
}

void showSyntheticBanner(QLabel* banner, const std::optional<std::string>& note) {
    banner->setText(note ? syntheticBannerText(*note) : QString());
    banner->setVisible(note.has_value());
}

void markFigureSynthetic(charts::ComparisonFigure& figure) {
    figure.title = syntheticBannerText(std::string(pipeline::kSyntheticMark) + ": prosodb synth-mocap").toStdString();
}

void markPanelSynthetic(charts::Panel& panel) {
    std::visit([](auto& p) { p.title += std::string(p.title.empty() ? "" : " ") + "(" + kSyntheticMarker + ")"; }, panel);
}

}  // namespace prosodb::studio
