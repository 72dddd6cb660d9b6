// app/studio/dialogs/spectrogram_dialog.cpp: the form, its checks and the QSettings keys.
#include "app/studio/dialogs/spectrogram_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

namespace prosodb::studio {

namespace {

QLineEdit* spectroField(QWidget* parent, const char* name) {
    auto* e = new QLineEdit(parent);
    e->setObjectName(QString::fromLatin1(name));
    return e;
}

QString spectroNumber(double v) {
    return QString::number(v, 'g', 10);
}

// A number in the C locale or the user's (a decimal comma).
std::optional<double> spectroParse(const QLineEdit* e) {
    bool ok = false;
    const QString text = e->text().trimmed();
    double v = QLocale::c().toDouble(text, &ok);
    if (!ok) v = QLocale().toDouble(text, &ok);
    return ok ? std::optional(v) : std::nullopt;
}

}  // namespace

SpectrogramDialog::SpectrogramDialog(const SpectrogramSettings& current, QWidget* parent)
    : QDialog(parent), m_settings(current) {
    setWindowTitle(tr("Spectrogram settings"));
    auto* form = new QFormLayout;
    m_viewTo = spectroField(this, "viewToHz");
    form->addRow(tr("View range, from 0 to (Hz):"), m_viewTo);
    m_window = spectroField(this, "windowSeconds");
    auto* wide = new QPushButton(tr("&Wide band"), this);
    wide->setObjectName(QStringLiteral("wideBand"));
    auto* narrow = new QPushButton(tr("&Narrow band"), this);
    narrow->setObjectName(QStringLiteral("narrowBand"));
    auto* windowRow = new QHBoxLayout;
    windowRow->addWidget(m_window, 1);
    windowRow->addWidget(wide);
    windowRow->addWidget(narrow);
    form->addRow(tr("Window length (s):"), windowRow);
    m_dynamic = spectroField(this, "dynamicRangeDb");
    form->addRow(tr("Dynamic range (dB):"), m_dynamic);
    m_autoscaling = new QCheckBox(tr("Autoscaling (maximum of the view)"), this);
    m_autoscaling->setObjectName(QStringLiteral("autoscaling"));
    form->addRow(QString(), m_autoscaling);
    m_maximum = spectroField(this, "maximumDb");
    form->addRow(tr("Maximum (dB/Hz):"), m_maximum);
    m_preEmphasis = spectroField(this, "preEmphasisDb");
    form->addRow(tr("Pre-emphasis (dB/oct):"), m_preEmphasis);
    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("error"));
    m_error->setStyleSheet(QStringLiteral("color: #b00020"));
    m_error->setWordWrap(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_error);
    layout->addWidget(buttons);

    connect(wide, &QPushButton::clicked, this,
            [this] { m_window->setText(spectroNumber(SpectrogramSettings::kWideBandSeconds)); });
    connect(narrow, &QPushButton::clicked, this,
            [this] { m_window->setText(spectroNumber(SpectrogramSettings::kNarrowBandSeconds)); });
    connect(m_autoscaling, &QCheckBox::toggled, m_maximum,
            [this](bool on) { m_maximum->setEnabled(!on); });
    connect(buttons, &QDialogButtonBox::accepted, this, &SpectrogramDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &SpectrogramDialog::reject);
    setFields(current);
}

void SpectrogramDialog::setFields(const SpectrogramSettings& s) {
    m_viewTo->setText(spectroNumber(s.viewToHz));
    m_window->setText(spectroNumber(s.windowSeconds));
    m_dynamic->setText(spectroNumber(s.dynamicRangeDb));
    m_autoscaling->setChecked(s.autoscaling);
    m_maximum->setText(spectroNumber(s.maximumDb));
    m_maximum->setEnabled(!s.autoscaling);
    m_preEmphasis->setText(spectroNumber(s.preEmphasisDb));
}

std::optional<SpectrogramSettings> SpectrogramDialog::parse(QString* problem) const {
    SpectrogramSettings s = m_settings;
    const std::pair<QLineEdit*, double*> fields[] = {{m_viewTo, &s.viewToHz},
                                                     {m_window, &s.windowSeconds},
                                                     {m_dynamic, &s.dynamicRangeDb},
                                                     {m_maximum, &s.maximumDb},
                                                     {m_preEmphasis, &s.preEmphasisDb}};
    const QString names[] = {tr("view range"), tr("window length"), tr("dynamic range"),
                             tr("maximum"), tr("pre-emphasis")};
    for (std::size_t i = 0; i < std::size(fields); ++i) {
        const std::optional<double> v = spectroParse(fields[i].first);
        if (!v) {
            if (problem)
                *problem =
                    tr("The %1 \"%2\" is not a number.").arg(names[i], fields[i].first->text());
            return std::nullopt;
        }
        *fields[i].second = *v;
    }
    s.autoscaling = m_autoscaling->isChecked();
    if (const auto p = s.problem()) {
        if (problem) *problem = tr("The %1.").arg(QString::fromStdString(*p));
        return std::nullopt;
    }
    return s;
}

QString SpectrogramDialog::errorText() const {
    return m_error->text();
}

void SpectrogramDialog::accept() {
    QString problem;
    const std::optional<SpectrogramSettings> s = parse(&problem);
    if (!s) {
        m_error->setText(problem);
        return;
    }
    m_error->clear();
    m_settings = *s;
    QDialog::accept();
}

SpectrogramSettings loadSpectrogramSettings(QSettings& store) {
    const SpectrogramSettings d;
    SpectrogramSettings s;
    store.beginGroup(QStringLiteral("spectrogram"));
    s.viewToHz = store.value(QStringLiteral("viewToHz"), d.viewToHz).toDouble();
    s.windowSeconds = store.value(QStringLiteral("windowSeconds"), d.windowSeconds).toDouble();
    s.dynamicRangeDb = store.value(QStringLiteral("dynamicRangeDb"), d.dynamicRangeDb).toDouble();
    s.autoscaling = store.value(QStringLiteral("autoscaling"), d.autoscaling).toBool();
    s.maximumDb = store.value(QStringLiteral("maximumDb"), d.maximumDb).toDouble();
    s.preEmphasisDb = store.value(QStringLiteral("preEmphasisDb"), d.preEmphasisDb).toDouble();
    store.endGroup();
    return s.problem() ? d : s;
}

void saveSpectrogramSettings(QSettings& store, const SpectrogramSettings& s) {
    store.beginGroup(QStringLiteral("spectrogram"));
    store.setValue(QStringLiteral("viewToHz"), s.viewToHz);
    store.setValue(QStringLiteral("windowSeconds"), s.windowSeconds);
    store.setValue(QStringLiteral("dynamicRangeDb"), s.dynamicRangeDb);
    store.setValue(QStringLiteral("autoscaling"), s.autoscaling);
    store.setValue(QStringLiteral("maximumDb"), s.maximumDb);
    store.setValue(QStringLiteral("preEmphasisDb"), s.preEmphasisDb);
    store.endGroup();
}

}  // namespace prosodb::studio
