// app/studio/dialogs/fit_dialog.h: which takes to head-align and fit, and how, asked before the job
// starts.
#pragma once

#include <QDialog>

#include "app/studio/jobs/fit_request.h"

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QGroupBox;
class QLineEdit;
class QListWidget;
class QSpinBox;

namespace prosodb::db {
class Corpus;
}

namespace prosodb::studio {

// Lists the corpus's takes (checkable; raw takes checked at first) and the options of
// `prosodb align` and `prosodb fit` with their defaults; the Align and Fit groups can each be
// switched off. OK stays disabled until a take and a step are chosen.
class FitDialog : public QDialog {
    Q_OBJECT
public:
    // Reads the takes and stored rigs of `corpus` once. `align` and `fit` set which groups start
    // on.
    FitDialog(db::Corpus& corpus, bool align, bool fit, QWidget* parent = nullptr);

    FitRequest request() const;
    // Checks exactly the listed takes that the request names.
    void setRequest(const FitRequest& request);
    int takeCount() const;
    bool acceptable() const;

private:
    void update();

    QListWidget* m_takes;
    QGroupBox* m_align;
    QLineEdit* m_reference;
    QSpinBox* m_neutralEnd;
    QSpinBox* m_fillGaps;
    QDoubleSpinBox* m_lowpass;
    QGroupBox* m_fit;
    QComboBox* m_rig;
    QComboBox* m_method;
    QDoubleSpinBox* m_smooth;
    QDoubleSpinBox* m_huber;
    QCheckBox* m_calibrate;
    QSpinBox* m_calibrateEnd;
    QLineEdit* m_landmarks;
    QCheckBox* m_scale;
    QDialogButtonBox* m_buttons;
};

}  // namespace prosodb::studio
