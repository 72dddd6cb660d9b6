// app/studio/dialogs/analyse_dialog.cpp: the analysis form.
#include "app/studio/dialogs/analyse_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

namespace prosodb::studio {

namespace {

QDoubleSpinBox* hertzBox() {
    auto* box = new QDoubleSpinBox;
    box->setRange(1, 20000);
    box->setDecimals(1);
    box->setSuffix(QStringLiteral(" Hz"));
    return box;
}

}  // namespace

AnalyseDialog::AnalyseDialog(QWidget* parent)
    : QDialog(parent),
      m_f0(new QCheckBox(tr("F0 (track f0)"))),
      m_intensity(new QCheckBox(tr("Intensity (track intensity)"))),
      m_method(new QComboBox),
      m_floor(hertzBox()),
      m_ceiling(hertzBox()),
      m_bundles(new QLineEdit),
      m_jobs(new QSpinBox),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel)) {
    setWindowTitle(tr("Analyse F0 and intensity"));
    m_method->addItem(tr("raw autocorrelation (Praat's ac)"));
    m_method->addItem(tr("filtered autocorrelation (Praat 6.4)"));
    m_bundles->setPlaceholderText(tr("every bundle (else a regular expression on session/bundle)"));
    m_jobs->setRange(1, std::max(1, QThread::idealThreadCount()));
    auto* form = new QFormLayout;
    form->addRow(QString(), m_f0);
    form->addRow(QString(), m_intensity);
    form->addRow(tr("Pitch method"), m_method);
    form->addRow(tr("Pitch floor"), m_floor);
    form->addRow(tr("Pitch ceiling"), m_ceiling);
    form->addRow(tr("Bundles"), m_bundles);
    form->addRow(tr("Bundles at once"), m_jobs);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_buttons);
    setOptions(pipeline::AnalyseOptions{});
    connect(m_method, &QComboBox::currentIndexChanged, this, [this](int index) {
        const dsp::PitchSettings d =
            index == 1 ? dsp::PitchSettings::filteredAcDefaults() : dsp::PitchSettings{};
        m_floor->setValue(d.pitchFloor);
        m_ceiling->setValue(d.pitchCeiling);
    });
    connect(m_f0, &QCheckBox::toggled, this, &AnalyseDialog::update);
    connect(m_intensity, &QCheckBox::toggled, this, &AnalyseDialog::update);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

pipeline::AnalyseOptions AnalyseDialog::options() const {
    pipeline::AnalyseOptions o;
    o.f0 = m_f0->isChecked();
    o.intensity = m_intensity->isChecked();
    if (m_method->currentIndex() == 1) o.pitch = dsp::PitchSettings::filteredAcDefaults();
    o.pitch.pitchFloor = m_floor->value();
    o.pitch.pitchCeiling = m_ceiling->value();
    o.bundlePattern = m_bundles->text().trimmed().toStdString();
    o.jobs = m_jobs->value();
    return o;
}

void AnalyseDialog::setOptions(const pipeline::AnalyseOptions& o) {
    m_f0->setChecked(o.f0);
    m_intensity->setChecked(o.intensity);
    m_method->setCurrentIndex(o.pitch.method == dsp::PitchMethod::kFilteredAc ? 1 : 0);
    m_floor->setValue(o.pitch.pitchFloor);
    m_ceiling->setValue(o.pitch.pitchCeiling);
    m_bundles->setText(QString::fromStdString(o.bundlePattern));
    m_jobs->setValue(o.jobs);
    update();
}

void AnalyseDialog::update() {
    m_buttons->button(QDialogButtonBox::Ok)
        ->setEnabled(m_f0->isChecked() || m_intensity->isChecked());
}

}  // namespace prosodb::studio
