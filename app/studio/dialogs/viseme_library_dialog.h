// app/studio/dialogs/viseme_library_dialog.h: the viseme library dialog: builds a library from the
// corpus's fitted parameters off the UI thread (grouped by phoneme, phoneme+stress, +condition),
// lists its groups, previews each group's mean trajectory of a parameter, and exports the JSON
// and CSV `prosodb visemes` writes. A library of fits of synthetic takes says so in a banner,
// in its preview and in its exports.
#pragma once

#include <QDialog>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/analysis/viseme_library.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace prosodb::charts {
class ComparisonView;
}

namespace prosodb::studio {

class CorpusSession;

class BackgroundJob;

// What a build of the dialog gives.
struct VisemeLibraryRun {
    analysis::VisemeLibrary library;
    std::optional<std::string> synthetic;  // The note of the first of its fits that is synthetic.
};

class VisemeLibraryDialog : public QDialog {
    Q_OBJECT
public:
    explicit VisemeLibraryDialog(QWidget* parent = nullptr);
    ~VisemeLibraryDialog() override;

    // Uses the corpus at `file` (empty: none) and forgets the library shown; a build still
    // running for the previous corpus is dropped.
    void setCorpus(const std::filesystem::path& file);
    // Follows `session`: setCorpus(session.path()) whenever it opens a corpus, setCorpus({})
    // when that corpus is about to close. The connections end with the session or the dialog.
    void followSession(CorpusSession& session);

    // The controls as library options: query (default "Phoneme =~ .*"), grouping (phoneme),
    // points (11), fit selector (empty: each bundle's latest fit).
    analysis::VisemeLibraryOptions options() const;
    void setOptions(const analysis::VisemeLibraryOptions& options);

    // Builds the library on a background thread (analysis::buildVisemeLibrary). false, with the
    // reason in statusText(), without a corpus or while a build runs.
    bool build();
    // For tests: waits for the running build and shows its result; true when it ended in time.
    bool waitForResult(int timeoutMs);

    bool hasLibrary() const { return m_library.has_value(); }
    // Only with hasLibrary().
    const analysis::VisemeLibrary& library() const { return *m_library; }
    // A row per group, in the library's order: key, n, duration (ms), then each parameter's
    // midpoint mean.
    QTableWidget* groupsTable() const { return m_groups; }
    charts::ComparisonView* preview() const { return m_preview; }
    // The banner's text ("SYNTHETIC motion capture …", synthetic_banner.h) when the library
    // comes from fits of synthetic takes (the preview's title and panel then say it too);
    // empty otherwise.
    QString syntheticBanner() const;
    QString statusText() const;

    // Shows the mean ± sd trajectory of parameter `parameter` (0…18, k0 OPEN_JAW first) over the
    // normalised time for the groups at `rows` of the table (the selected ones when the table's
    // selection changes). Rows out of range are skipped; nothing valid clears the preview.
    void previewGroups(const std::vector<int>& rows, int parameter);

    // Write the library as `prosodb visemes --format json` and `--format csv` do, with their
    // "synthetic_note" member and "synthetic" column (analysis::visemeSyntheticNoteJson,
    // withSyntheticColumn) from the note of the last build. Throw
    // schema::Error: kInvalidArgument without a library, kIo when the file cannot be written.
    void exportJson(const std::filesystem::path& file) const;
    void exportCsv(const std::filesystem::path& file) const;

signals:
    void finished(bool ok);

private:
    void jobFinished(bool ok, const QString& message);
    void showLibrary(VisemeLibraryRun run);
    void updatePreview();
    void chooseFile(bool json);

    std::filesystem::path m_corpus;
    BackgroundJob* m_job;
    std::shared_ptr<std::optional<VisemeLibraryRun>> m_pending;
    std::optional<analysis::VisemeLibrary> m_library;
    std::optional<std::string> m_synthetic;
    QLineEdit* m_query;
    QComboBox* m_grouping;
    QSpinBox* m_points;
    QLineEdit* m_fit;
    QPushButton* m_build;
    QLabel* m_status;
    QLabel* m_syntheticBanner;
    QTableWidget* m_groups;
    QComboBox* m_parameter;
    charts::ComparisonView* m_preview;
    QPushButton* m_exportJson;
    QPushButton* m_exportCsv;
};

}  // namespace prosodb::studio
