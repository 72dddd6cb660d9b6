// app/studio/dialogs/spectrogram_dialog.h: View › Spectrogram settings…, Praat's sound editor's
// "Spectrogram settings" (view range, window length, wide/narrow band, dynamic range, maximum,
// pre-emphasis), and where the studio keeps them between sessions.
#pragma once

#include <QDialog>
#include <QString>
#include <optional>

#include "app/studio/models/spectrogram_tile.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QSettings;

namespace prosodb::studio {

// OK checks every field: a value that is not a number, or out of SpectrogramSettings::problem()'s
// range, keeps the dialog open with the reason shown under the fields. "Wide band" and "Narrow
// band" put Praat's 0.005 s and 0.03 s into the window length; the maximum is editable only when
// autoscaling is off.
class SpectrogramDialog : public QDialog {
    Q_OBJECT
public:
    explicit SpectrogramDialog(const SpectrogramSettings& current, QWidget* parent = nullptr);

    // The settings as entered; valid once the dialog was accepted.
    const SpectrogramSettings& settings() const { return m_settings; }
    // The fields as a settings value, or the first problem (named, with its unit) in `problem`.
    std::optional<SpectrogramSettings> parse(QString* problem) const;
    // The message shown after a refused OK; empty before.
    QString errorText() const;

    void accept() override;

private:
    void setFields(const SpectrogramSettings& s);

    SpectrogramSettings m_settings;
    QLineEdit* m_viewTo;
    QLineEdit* m_window;
    QLineEdit* m_dynamic;
    QCheckBox* m_autoscaling;
    QLineEdit* m_maximum;
    QLineEdit* m_preEmphasis;
    QLabel* m_error;
};

// Where the studio keeps its settings: QSettings(kSettingsOrganisation, kSettingsApplication),
// ~/.config/prosodb/prosodb-studio.conf on Linux.
inline const QString kSettingsOrganisation = QStringLiteral("prosodb");
inline const QString kSettingsApplication = QStringLiteral("prosodb-studio");

// The settings under the group "spectrogram" of `store`; defaults for what is missing, and all
// defaults if the stored values together have a problem().
SpectrogramSettings loadSpectrogramSettings(QSettings& store);
void saveSpectrogramSettings(QSettings& store, const SpectrogramSettings& settings);

}  // namespace prosodb::studio
