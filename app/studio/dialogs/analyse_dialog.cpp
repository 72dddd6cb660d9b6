// app/studio/dialogs/analyse_dialog.cpp: the analysis form.
#include "app/studio/dialogs/analyse_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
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

QDoubleSpinBox* secondsBox(double minimum) {
    auto* box = new QDoubleSpinBox;
    box->setRange(minimum, 1.0);
    box->setDecimals(4);
    box->setSingleStep(0.005);
    box->setSuffix(QStringLiteral(" s"));
    return box;
}

}  // namespace

AnalyseDialog::AnalyseDialog(QWidget* parent)
    : QDialog(parent),
      m_f0(new QCheckBox(tr("F0 (track f0)"))),
      m_intensity(new QCheckBox(tr("Intensity (track intensity)"))),
      m_formants(new QCheckBox(tr("Formants (tracks fm and bw)"))),
      m_method(new QComboBox),
      m_floor(hertzBox()),
      m_ceiling(hertzBox()),
      m_pitchPerSpeaker(new QCheckBox(tr("per speaker of known sex (75–300 Hz m, 100–500 Hz f)"))),
      m_formantStep(secondsBox(0.0)),
      m_maxFormants(new QDoubleSpinBox),
      m_formantCeiling(hertzBox()),
      m_ceilingPerSpeaker(new QCheckBox(tr("per speaker of known sex (5000 Hz m, 5500 Hz f)"))),
      m_windowLength(secondsBox(0.001)),
      m_preEmphasis(hertzBox()),
      m_replaceFormants(new QCheckBox(tr("Replace fm and bw tracks made otherwise (imported)"))),
      m_bundles(new QLineEdit),
      m_jobs(new QSpinBox),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel)) {
    setWindowTitle(tr("Analyse F0, intensity and formants"));
    m_method->addItem(tr("raw autocorrelation (Praat's ac)"));
    m_method->addItem(tr("filtered autocorrelation (Praat 6.4)"));
    m_bundles->setPlaceholderText(tr("every bundle (else a regular expression on session/bundle)"));
    m_jobs->setRange(1, std::max(1, QThread::idealThreadCount()));
    m_formantStep->setSpecialValueText(tr("auto (window length / 4)"));
    m_maxFormants->setRange(0.5, 50);
    m_maxFormants->setDecimals(1);
    m_maxFormants->setSingleStep(0.5);
    m_formantCeiling->setToolTip(
        tr("Speakers of unknown sex get this ceiling with \"per "
           "speaker\" too"));
    m_pitchPerSpeaker->setToolTip(
        tr("Speakers of unknown sex get the floor and ceiling above; sex comes from the speaker's "
           "metadata (prosodb speakers CORPUS import FILE.csv)"));

    auto* pitch = new QGroupBox(tr("Pitch (Praat's To Pitch)"));
    auto* pitchForm = new QFormLayout(pitch);
    pitchForm->addRow(tr("Method"), m_method);
    pitchForm->addRow(tr("Pitch floor"), m_floor);
    pitchForm->addRow(tr("Pitch ceiling"), m_ceiling);
    pitchForm->addRow(QString(), m_pitchPerSpeaker);
    auto* formants = new QGroupBox(tr("Formants (Praat's To Formant (burg)...)"));
    auto* formantForm = new QFormLayout(formants);
    formantForm->addRow(tr("Time step"), m_formantStep);
    formantForm->addRow(tr("Maximum number of formants"), m_maxFormants);
    formantForm->addRow(tr("Formant ceiling"), m_formantCeiling);
    formantForm->addRow(QString(), m_ceilingPerSpeaker);
    formantForm->addRow(tr("Window length"), m_windowLength);
    formantForm->addRow(tr("Pre-emphasis from"), m_preEmphasis);
    formantForm->addRow(QString(), m_replaceFormants);
    auto* form = new QFormLayout;
    form->addRow(QString(), m_f0);
    form->addRow(QString(), m_intensity);
    form->addRow(QString(), m_formants);
    auto* bundles = new QFormLayout;
    bundles->addRow(tr("Bundles"), m_bundles);
    bundles->addRow(tr("Bundles at once"), m_jobs);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(pitch);
    layout->addWidget(formants);
    layout->addLayout(bundles);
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
    connect(m_formants, &QCheckBox::toggled, this, &AnalyseDialog::update);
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
    o.formants = m_formants->isChecked();
    o.formantSettings.timeStep = m_formantStep->value();
    o.formantSettings.maxFormants = m_maxFormants->value();
    o.formantSettings.ceiling = m_formantCeiling->value();
    o.formantSettings.windowLength = m_windowLength->value();
    o.formantSettings.preEmphasisFrom = m_preEmphasis->value();
    o.replaceOtherFormants = m_replaceFormants->isChecked();
    // As `prosodb analyse` without --no-speaker-settings: a value is per speaker unless given.
    o.speakerSettings = true;
    o.pitchRangeGiven = !m_pitchPerSpeaker->isChecked();
    o.formantCeilingGiven = !m_ceilingPerSpeaker->isChecked();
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
    m_pitchPerSpeaker->setChecked(o.speakerSettings && !o.pitchRangeGiven);
    m_formants->setChecked(o.formants);
    m_formantStep->setValue(o.formantSettings.timeStep);
    m_maxFormants->setValue(o.formantSettings.maxFormants);
    m_formantCeiling->setValue(o.formantSettings.ceiling);
    m_ceilingPerSpeaker->setChecked(o.speakerSettings && !o.formantCeilingGiven);
    m_windowLength->setValue(o.formantSettings.windowLength);
    m_preEmphasis->setValue(o.formantSettings.preEmphasisFrom);
    m_replaceFormants->setChecked(o.replaceOtherFormants);
    m_bundles->setText(QString::fromStdString(o.bundlePattern));
    m_jobs->setValue(o.jobs);
    update();
}

void AnalyseDialog::update() {
    m_buttons->button(QDialogButtonBox::Ok)
        ->setEnabled(m_f0->isChecked() || m_intensity->isChecked() || m_formants->isChecked());
}

}  // namespace prosodb::studio
