// app/studio/dialogs/import_dialog.h: the options of one kind of import, asked before the job
// starts.
#pragma once

#include <QDialog>

#include "app/studio/jobs/import_request.h"

class QCheckBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLineEdit;

namespace prosodb::studio {

// Shows only the fields its kind reads (import_request.h), with the CLI's defaults. Paths are
// separated by ';' in the line edits; Browse… fills them. OK stays disabled until there are
// files (and, for motion capture, a bundle).
class ImportDialog : public QDialog {
    Q_OBJECT
public:
    explicit ImportDialog(ImportKind kind, QWidget* parent = nullptr);

    ImportKind kind() const { return m_kind; }
    ImportRequest request() const;
    void setRequest(const ImportRequest& request);
    bool acceptable() const;

private:
    void browse();
    void update();

    ImportKind m_kind;
    QLineEdit* m_files;
    QLineEdit* m_session = nullptr;
    QLineEdit* m_speaker = nullptr;
    QLineEdit* m_condition = nullptr;
    QCheckBox* m_embed = nullptr;
    QCheckBox* m_tracks = nullptr;
    QLineEdit* m_tierMap = nullptr;
    QLineEdit* m_audio = nullptr;
    QLineEdit* m_bundle = nullptr;
    QDoubleSpinBox* m_offset = nullptr;
    QLineEdit* m_voice = nullptr;
    QDialogButtonBox* m_buttons;
};

}  // namespace prosodb::studio
