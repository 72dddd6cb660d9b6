// app/studio/panels/coverage_chart.h: the phoneme coverage chart for corpus design: tokens of the
// 39 ARPAbet phonemes and of the 15 vowels by stress, phonemes and pairs without a token flagged,
// counted from a level of the open corpus or from a word list through the CMU dictionary (as
// `prosodb coverage`), exported as PNG or SVG.
#pragma once

#include <QWidget>
#include <filesystem>
#include <optional>

#include "app/analysis/phoneme_coverage.h"
#include "app/charts/plot_file.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace prosodb::charts {
class ComparisonView;
}

namespace prosodb::studio {

class CorpusSession;

// A window of its own (Qt::Window) when given a parent. Counting runs on the UI thread: a query
// of one level's labels, or a dictionary read (Festival's CMU dictionary: well under a second).
class CoverageChart : public QWidget {
    Q_OBJECT
public:
    explicit CoverageChart(QWidget* parent = nullptr);

    // Uses the corpus at `file` (empty: none): lists its levels, Phoneme first when it has one;
    // the first level's coverage is counted when the chart is next shown (not here: the main
    // window calls this on every corpus it opens). false, with the reason in statusText(), when
    // it cannot be read.
    bool setCorpus(const std::filesystem::path& file);
    // Follows `session`: setCorpus(session.path()) whenever it opens a corpus, setCorpus({})
    // when that corpus is about to close. The connections end with the session or the chart.
    void followSession(CorpusSession& session);
    // The corpus's level names the source list offers.
    QStringList levels() const;

    // Counts the labels of `level` of the corpus (analysis::corpusPhonemeCoverage). false, with
    // the reason in statusText(), without a corpus or for a level it lacks.
    bool showLevel(const QString& level);
    // Counts the words of a text file with their first pronunciation in `dictionary` (empty: the
    // default, analysis::defaultCmuDictionaryPath). false, with the reason in statusText(),
    // when the file or the dictionary cannot be read.
    bool showWordList(const std::filesystem::path& file,
                      const std::filesystem::path& dictionary = {});

    bool hasCoverage() const { return m_coverage.has_value(); }
    // Only with hasCoverage().
    const analysis::PhonemeCoverage& coverage() const { return *m_coverage; }
    charts::ComparisonView* view() const { return m_view; }
    QString statusText() const;

    // Writes the chart as PNG or SVG by the extension, at `size` (default: the charts' automatic
    // size, 8 × 3.5 inches at 300 dpi). Throws schema::Error: kInvalidArgument when nothing is
    // shown or for a bad size, kIo when it cannot be written.
    void exportChart(const std::filesystem::path& file, const charts::PlotSize& size = {}) const;

protected:
    void showEvent(QShowEvent* event) override;

private:
    void showCoverage(analysis::PhonemeCoverage coverage, const QString& source);
    void sourceChosen(int index);
    void chooseExportFile();

    std::filesystem::path m_corpus;
    std::optional<analysis::PhonemeCoverage> m_coverage;
    QComboBox* m_source;
    QPushButton* m_export;
    QLabel* m_status;
    QLabel* m_details;
    charts::ComparisonView* m_view;
};

}  // namespace prosodb::studio
