// app/studio/panels/compare_panel.h: the compare view: two or more EQL queries side by side, with a
// choice of tracks (curves) and measures (bars), the comparison run off the UI thread, the
// curves as mean ± sd bands and the measures as bars with error bars (app/charts), the
// statistics table, and export of each chart to PNG/SVG and of the table to CSV. Curves and
// measures read from synthetic motion capture are marked so on screen and in the exports.
#pragma once

#include <QStringList>
#include <QWidget>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "app/analysis/group_comparison.h"
#include "app/analysis/synthetic_mark.h"
#include "app/charts/plot_file.h"

class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableView;
class QToolButton;
class QVBoxLayout;

namespace prosodb::charts {
class ComparisonView;
}

namespace prosodb::studio {

class CorpusSession;

class BackgroundJob;
class ComparisonTableModel;

// What a corpus offers the compare view: the tracks it could draw as curves and the measures
// it could compare, each with whether it is chosen by default.
struct CompareChoices {
    struct Choice {
        std::string name;  // A TrackSource name ("f0", "jaw_opening", "param:OPEN_JAW") or a
                           // measure ("f0:mean").
        bool chosen = false;
    };
    std::vector<Choice> tracks;
    std::vector<Choice> measures;
};

// Reads the corpus's track list (and whether it has fits): tracks f0, intensity, the derived
// measures of takes by their measure name (jaw_opening, not "<take>.jaw_opening"), the 19 fitted
// parameters when the corpus has fits or parameter tracks, fit:error_mm, then any other track by
// name; chosen: f0, intensity, param:OPEN_JAW. Measures: duration; mean, peak and min of f0,
// intensity and the derived measures; mid and extreme of each parameter; chosen: duration, the
// means and peaks of f0 and intensity, and every parameter at its midpoint (seven panels with
// the three curves, which two rows hold). Throws the corpus's schema::Error when it cannot be
// opened.
CompareChoices compareChoices(const std::filesystem::path& corpusFile);

// What a run of the compare view gives.
struct CompareRun {
    analysis::Comparison comparison;
    std::optional<analysis::SyntheticComparison> synthetic;  // analysis::syntheticPartOf.
};

class ComparePanel : public QWidget {
    Q_OBJECT
public:
    explicit ComparePanel(QWidget* parent = nullptr);
    ~ComparePanel() override;

    // Uses the corpus at `file` (empty: none): lists its choices, clears what is shown. A
    // comparison still running for the previous corpus is cancelled and its result dropped.
    // false, with the reason in statusText(), when the corpus cannot be read.
    bool setCorpus(const std::filesystem::path& file);
    // Follows `session`: setCorpus(session.path()) whenever it opens a corpus, setCorpus({})
    // when that corpus is about to close. The connections end with the session or the panel.
    void followSession(CorpusSession& session);

    // The group rows: label (may be empty) and query; rows without a query are not groups.
    void setGroups(const std::vector<analysis::ComparisonGroup>& groups);
    std::vector<analysis::ComparisonGroup> groups() const;
    void addGroup(const QString& label = {}, const QString& eql = {});

    // The chosen tracks and measures, in the lists' order; setting chooses exactly those of the
    // names the lists hold and returns the names they do not hold.
    QStringList chosenTracks() const;
    QStringList chosenMeasures() const;
    QStringList chooseTracks(const QStringList& names);
    QStringList chooseMeasures(const QStringList& names);
    // Everything the lists hold.
    QStringList availableTracks() const;
    QStringList availableMeasures() const;

    // The options the next run uses: chosen tracks and measures (plus the extra measures typed
    // in), points (default 21) and context (default 0 s).
    analysis::ComparisonOptions options() const;

    // Starts the comparison on a background thread (analysis::compareGroups with its own
    // corpus). false, with the reason in statusText(), without a corpus, with fewer than two
    // groups, with nothing chosen, or while one runs.
    bool run();
    bool running() const;
    // For tests and the screenshot: waits for the running comparison and shows its result;
    // true when it ended in time (successfully or not: see hasResult and statusText).
    bool waitForResult(int timeoutMs);

    bool hasResult() const { return m_result.has_value(); }
    // The comparison shown; only with hasResult().
    const analysis::Comparison& comparison() const { return *m_result; }
    // What of the comparison shown comes from synthetic takes; nullopt when nothing does.
    // Then the figure's title (and so its export) says "SYNTHETIC motion capture"
    // (synthetic_banner.h), and so do the titles of the panels of those curves and measures
    // (and so their exports alone).
    const std::optional<analysis::SyntheticComparison>& synthetic() const { return m_synthetic; }
    charts::ComparisonView* view() const { return m_view; }
    ComparisonTableModel* table() const { return m_table; }
    QString statusText() const;
    // The line above the charts: each group's n and duration, then the hand-corrected tracks
    // the comparison read, if any (as the CLI's compare states them).
    QString summaryText() const;

    // Writes panel `index` of the shown figure alone, or the whole figure when index is -1, as
    // PNG or SVG by the extension, at `size` (default: the charts' automatic size). Writes the
    // table as writeComparisonTableCsv. Both throw schema::Error: kInvalidArgument when nothing
    // is shown, for an index past the panels or a bad size, kIo when the file cannot be written.
    void exportChart(int index,
                     const std::filesystem::path& file,
                     const charts::PlotSize& size = {}) const;
    void exportTable(const std::filesystem::path& file) const;

signals:
    // A run ended: ok false when it failed (the reason in statusText()).
    void finished(bool ok);

private:
    void jobFinished(bool ok, const QString& message);
    void showComparison(CompareRun run);
    void rebuildExportMenu();
    void chooseChartFile(int index);
    void chooseTableFile();

    std::filesystem::path m_corpus;
    BackgroundJob* m_job;
    std::shared_ptr<std::optional<CompareRun>> m_pending;
    std::optional<analysis::Comparison> m_result;
    std::optional<analysis::SyntheticComparison> m_synthetic;
    QVBoxLayout* m_groupRows;
    QListWidget* m_tracks;
    QListWidget* m_measures;
    QLineEdit* m_extraMeasures;
    QSpinBox* m_points;
    QDoubleSpinBox* m_context;
    QPushButton* m_run;
    QLabel* m_status;
    QLabel* m_summary;
    charts::ComparisonView* m_view;
    ComparisonTableModel* m_table;
    QTableView* m_tableView;
    QToolButton* m_exportChart;
    QPushButton* m_exportTable;
};

}  // namespace prosodb::studio
