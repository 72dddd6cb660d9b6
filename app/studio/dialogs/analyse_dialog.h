// app/studio/dialogs/analyse_dialog.h: the options of `prosodb analyse` (F0, intensity,
// formants), asked before the job starts.
#pragma once

#include <QDialog>

#include "app/pipeline/analyse.h"

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace prosodb::studio {

// F0, intensity and/or formants; Praat's pitch method, floor and ceiling, or the pitch range per
// speaker; Praat's "To Formant (burg)..." settings (time step 0 = auto, maximum number of
// formants 5, formant ceiling 5500 Hz or per speaker, window length 0.025 s, pre-emphasis from
// 50 Hz) and whether fm/bw tracks made otherwise (an emuDB's forest tracks) may be replaced; a
// bundle pattern and the number of bundles analysed at once. "Per speaker" is what `prosodb
// analyse` does without --pitch-floor/--pitch-ceiling or --formant-ceiling: speakers of known sex
// get Praat's advice (pipeline::speakerDefaults), the others the value shown. The intensity
// settings keep Praat's defaults. OK stays disabled until a track is chosen.
class AnalyseDialog : public QDialog {
    Q_OBJECT
public:
    explicit AnalyseDialog(QWidget* parent = nullptr);

    pipeline::AnalyseOptions options() const;
    void setOptions(const pipeline::AnalyseOptions& options);

private:
    void update();

    QCheckBox* m_f0;
    QCheckBox* m_intensity;
    QCheckBox* m_formants;
    QComboBox* m_method;
    QDoubleSpinBox* m_floor;
    QDoubleSpinBox* m_ceiling;
    QCheckBox* m_pitchPerSpeaker;
    QDoubleSpinBox* m_formantStep;
    QDoubleSpinBox* m_maxFormants;
    QDoubleSpinBox* m_formantCeiling;
    QCheckBox* m_ceilingPerSpeaker;
    QDoubleSpinBox* m_windowLength;
    QDoubleSpinBox* m_preEmphasis;
    QCheckBox* m_replaceFormants;
    QLineEdit* m_bundles;
    QSpinBox* m_jobs;
    QDialogButtonBox* m_buttons;
};

}  // namespace prosodb::studio
