// app/studio/dialogs/segment_dialog.h: the options of `prosodb segment`, asked before File ›
// Segment… starts its job.
#pragma once

#include <QDialog>

#include "app/studio/jobs/segment_request.h"

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QLineEdit;
class QSpinBox;

namespace prosodb::studio {

// The prompt list (a file, or a folder of BUNDLE.txt files), the aligner (hmm, the default, or
// dtw), an optional CMU-format lexicon, a bundle pattern, replace and force (force only with
// replace, as on the command line: it is disabled and cleared while replace is off) and the
// bundles aligned at once. OK stays disabled until a prompt list or folder is named.
class SegmentDialog : public QDialog {
    Q_OBJECT
public:
    explicit SegmentDialog(QWidget* parent = nullptr);

    SegmentRequest request() const;
    void setRequest(const SegmentRequest& request);
    bool acceptable() const;

private:
    void browsePrompts(bool folder);
    void update();

    QLineEdit* m_prompts;
    QComboBox* m_aligner;
    QLineEdit* m_lexicon;
    QLineEdit* m_bundles;
    QCheckBox* m_replace;
    QCheckBox* m_force;
    QSpinBox* m_jobs;
    QDialogButtonBox* m_buttons;
};

}  // namespace prosodb::studio
