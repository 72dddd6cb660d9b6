// app/studio/panels/vowel_space_panel.h: Analyse › Vowel space…: F1 and F2 of the hits of EQL
// queries per group (analysis::measureVowels, as `prosodb vowels`), the vowel chart of
// charts::vowelFigure (the one `vowels --plot` draws) and the n/mean/sd table, measured off the
// UI thread, exported as PNG/SVG and CSV.
#pragma once

#include <QStringList>
#include <QWidget>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/analysis/vowel_space.h"
#include "app/charts/plot_file.h"
#include "app/charts/vowel_figure.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;

namespace prosodb::charts {
class ComparisonView;
}

namespace prosodb::studio {

class BackgroundJob;
class CorpusSession;

// The ellipses drawn per group (a group of fewer than 2 tokens gets none).
enum class VowelEllipses { kSd, kConfidence, kSdAndConfidence, kNone };

// Everything one run of the panel uses.
struct VowelSpaceRequest {
    QStringList queries;  // EQL, their hits together are the tokens; blank lines are dropped.
    analysis::VowelOptions options;  // Grouping, measure point, normalisation (kBark for the
                                     // Bark scale), track (default "fm").
    VowelEllipses ellipses = VowelEllipses::kSd;
    bool points = true;
};

// The size exports default to, that of `prosodb vowels --plot` (6 × 5 inches at 300 dpi).
inline constexpr charts::PlotSize kVowelPlotSize{1800, 1500, 300};

// A window of its own (Qt::Window) when given a parent. Reads the corpus on its own connection
// from the file (never the session's), so that a run goes on unaffected when the session
// replaces its corpus; its result is then dropped.
class VowelSpacePanel : public QWidget {
    Q_OBJECT
public:
    explicit VowelSpacePanel(QWidget* parent = nullptr);
    ~VowelSpacePanel() override;

    // Uses the corpus at `file` (empty: none) and clears what is shown; a run for the previous
    // corpus is cancelled and its result dropped. Opens nothing: a bad file shows on run().
    void setCorpus(const std::filesystem::path& file);
    // Follows `session`: setCorpus(session.path()) when it opens a corpus, setCorpus({}) when
    // that corpus is about to close.
    void followSession(CorpusSession& session);

    // The controls as a request, and back (queries one per line; a normalisation the panel
    // does not offer, an F0 one, is shown as none).
    VowelSpaceRequest request() const;
    void setRequest(const VowelSpaceRequest& request);

    // Measures the request on a background thread (the analysis can read every frame of the
    // corpus for Lobanov and Nearey). false, with the reason in statusText(), without a corpus,
    // without a query, or while one runs. A failure (a bad query, naming which; a corpus
    // without the track: "run Analyse › F0, intensity and formants first"; no hit with F1 and
    // F2) shows in the panel's status, and the chart and table are cleared.
    bool run();
    bool running() const;
    // For tests and the screenshot: waits for the running measurement and shows its result;
    // true when it ended in time (well or not: see hasResult and statusText).
    bool waitForResult(int timeoutMs);

    bool hasResult() const { return m_space.has_value(); }
    // Only with hasResult().
    const analysis::VowelSpace& space() const { return *m_space; }
    charts::ComparisonView* view() const { return m_view; }
    QTableWidget* table() const { return m_table; }
    QString statusText() const;

    // Writes the chart as PNG or SVG by the extension at `size`, as charts::writeFigure does.
    // Throws schema::Error: kInvalidArgument when nothing is shown or for a bad size, kIo when
    // the file cannot be written.
    void exportChart(const std::filesystem::path& file,
                     const charts::PlotSize& size = kVowelPlotSize) const;
    // Writes the table as `prosodb vowels --format csv` does (group, n, F1_mean, F1_sd,
    // F2_mean, F2_sd, unit, normalisation, at; numbers in full). Throws as exportChart.
    void exportTable(const std::filesystem::path& file) const;

signals:
    // A run ended: ok false when it failed (the reason in statusText()).
    void finished(bool ok);

private:
    void jobFinished(bool ok, const QString& message);
    void showSpace(analysis::VowelSpace space, std::size_t hits);
    void showFailure(const QString& message);
    void clearShown();
    void chooseChartFile();
    void chooseTableFile();
    void updateScale();

    struct Outcome;
    std::filesystem::path m_corpus;
    BackgroundJob* m_job;
    std::shared_ptr<std::optional<Outcome>> m_pending;
    std::optional<analysis::VowelSpace> m_space;
    QPlainTextEdit* m_queries;
    QComboBox* m_by;
    QComboBox* m_at;
    QComboBox* m_scale;
    QComboBox* m_normalise;
    QComboBox* m_ellipses;
    QCheckBox* m_points;
    QLineEdit* m_track;
    QPushButton* m_run;
    QLabel* m_status;
    QLabel* m_statement;
    charts::ComparisonView* m_view;
    QTableWidget* m_table;
    QPushButton* m_exportChart;
    QPushButton* m_exportTable;
};

// The figure options of a request's ellipses and points, with the title `vowels --plot` gives
// ("Vowel space of CORPUS NAME").
charts::VowelFigureOptions vowelFigureOptions(const VowelSpaceRequest& request,
                                              const std::string& corpusName);

}  // namespace prosodb::studio
