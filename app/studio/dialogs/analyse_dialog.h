// app/studio/dialogs/analyse_dialog.h: the options of `prosodb analyse` (F0, intensity), asked
// before the job starts.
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

// F0 and/or intensity, Praat's pitch method, floor and ceiling, a bundle pattern and the number
// of bundles analysed at once; the other settings keep Praat's defaults. OK stays disabled
// until a track is chosen.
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
    QComboBox* m_method;
    QDoubleSpinBox* m_floor;
    QDoubleSpinBox* m_ceiling;
    QLineEdit* m_bundles;
    QSpinBox* m_jobs;
    QDialogButtonBox* m_buttons;
};

}  // namespace prosodb::studio
