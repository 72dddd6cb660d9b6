// app/studio/panels/vowel_space_panel.cpp: the vowel space's controls, its background run, the
// chart and table, and their exports.
#include "app/studio/panels/vowel_space_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <fstream>
#include <utility>

#include <fmt/format.h>

#include "app/analysis/track_source.h"
#include "app/charts/comparison_view.h"
#include "app/studio/jobs/background_job.h"
#include "app/studio/models/corpus_session.h"
#include "app/studio/models/result_table_model.h"
#include "db/corpus.h"
#include "db/eql/query_engine.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

using analysis::Normalisation;
using analysis::VowelGrouping;
using analysis::VowelMeasure;

// The combo boxes' entries, in the order `prosodb vowels` lists its option values.
const std::pair<const char*, VowelGrouping> kVowelPanelGroupings[] = {
    {"phoneme", VowelGrouping::kPhoneme},
    {"phoneme+stress", VowelGrouping::kPhonemeStress},
    {"condition", VowelGrouping::kCondition},
    {"speaker", VowelGrouping::kSpeaker}};
// Bark is a scale; Lobanov and Nearey replace the scale (their units are z and ln).
const std::pair<const char*, Normalisation> kVowelPanelNormalisations[] = {
    {"none", Normalisation::kNone},
    {"Lobanov (z-scores per speaker)", Normalisation::kLobanov},
    {"Nearey (ln F − the speaker's mean ln F)", Normalisation::kNearey}};

const char* vowelPanelMeasureName(VowelMeasure at) {
    return at == VowelMeasure::kMid ? "mid" : "mean";
}

QString vowelPanelError(const schema::Error& e) {
    return QString::fromStdString(e.where() + ": " + e.message());
}

// The cell text of a number: to 0.1 Hz, or 0.001 of the normalised units (z, ln, Bark); "–"
// for an undefined sd.
QString vowelPanelCell(double v, const std::string& unit) {
    if (!std::isfinite(v)) return QStringLiteral("–");
    return QString::number(v, 'f', unit == "Hz" ? 1 : 3);
}

std::string vowelPanelCsvNumber(double v) {
    return std::isfinite(v) ? fmt::format("{}", v) : std::string("NA");
}

}  // namespace

// What the background run hands back.
struct VowelSpacePanel::Outcome {
    analysis::VowelSpace space;
    charts::VowelFigureOptions figure;  // As the controls were when the run started.
    std::size_t hits = 0;
};

charts::VowelFigureOptions vowelFigureOptions(const VowelSpaceRequest& request,
                                              const std::string& corpusName) {
    charts::VowelFigureOptions o;
    o.sdEllipses = request.ellipses == VowelEllipses::kSd ||
                   request.ellipses == VowelEllipses::kSdAndConfidence;
    o.confidenceEllipses = request.ellipses == VowelEllipses::kConfidence ||
                           request.ellipses == VowelEllipses::kSdAndConfidence;
    o.points = request.points;
    o.title = fmt::format("Vowel space of {}", corpusName);
    return o;
}

VowelSpacePanel::VowelSpacePanel(QWidget* parent)
    : QWidget(parent, parent ? Qt::Window : Qt::WindowFlags()),
      m_job(new BackgroundJob(this)),
      m_queries(new QPlainTextEdit),
      m_by(new QComboBox),
      m_at(new QComboBox),
      m_scale(new QComboBox),
      m_normalise(new QComboBox),
      m_ellipses(new QComboBox),
      m_points(new QCheckBox(tr("Draw the tokens"))),
      m_track(new QLineEdit(QStringLiteral("fm"))),
      m_run(new QPushButton(tr("Draw"))),
      m_status(new QLabel),
      m_statement(new QLabel),
      m_view(new charts::ComparisonView),
      m_table(new QTableWidget),
      m_exportChart(new QPushButton(tr("Export chart…"))),
      m_exportTable(new QPushButton(tr("Export table (CSV)…"))) {
    setWindowTitle(tr("Vowel space"));
    m_queries->setPlaceholderText(tr("One EQL query a line, e.g.\nPhoneme =~ '^AH[01]$'"));
    m_queries->setTabChangesFocus(true);
    m_queries->setMaximumHeight(m_queries->fontMetrics().height() * 5 + 12);
    for (const auto& [name, value] : kVowelPanelGroupings)
        m_by->addItem(QString::fromUtf8(name), static_cast<int>(value));
    m_at->addItem(tr("temporal midpoint"), static_cast<int>(VowelMeasure::kMid));
    m_at->addItem(tr("mean over the segment"), static_cast<int>(VowelMeasure::kMean));
    m_scale->addItem(tr("Hz"));
    m_scale->addItem(tr("Bark (Traunmüller)"));
    for (const auto& [name, value] : kVowelPanelNormalisations)
        m_normalise->addItem(QString::fromUtf8(name), static_cast<int>(value));
    m_ellipses->addItem(tr("2 sd"), static_cast<int>(VowelEllipses::kSd));
    m_ellipses->addItem(tr("95 % confidence of the mean"),
                        static_cast<int>(VowelEllipses::kConfidence));
    m_ellipses->addItem(tr("2 sd and 95 % confidence"),
                        static_cast<int>(VowelEllipses::kSdAndConfidence));
    m_ellipses->addItem(tr("none"), static_cast<int>(VowelEllipses::kNone));
    m_points->setChecked(true);
    m_track->setToolTip(tr("The formant track: F1 and F2 are its first two columns"));

    auto* form = new QFormLayout;
    form->addRow(tr("Group by"), m_by);
    form->addRow(tr("At"), m_at);
    form->addRow(tr("Scale"), m_scale);
    form->addRow(tr("Normalisation"), m_normalise);
    form->addRow(tr("Ellipses"), m_ellipses);
    form->addRow(QString(), m_points);
    form->addRow(tr("Track"), m_track);
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* controls = new QWidget;
    auto* left = new QVBoxLayout(controls);
    left->addWidget(new QLabel(tr("Queries (their hits are the tokens)")));
    left->addWidget(m_queries);
    left->addLayout(form);
    left->addWidget(m_run);
    left->addWidget(m_status);
    left->addStretch(1);
    controls->setMinimumWidth(280);
    controls->setMaximumWidth(400);

    m_statement->setWordWrap(true);
    m_exportChart->setEnabled(false);
    m_exportTable->setEnabled(false);
    auto* bar = new QHBoxLayout;
    bar->addWidget(m_statement, 1);
    bar->addWidget(m_exportChart);
    bar->addWidget(m_exportTable);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->setVisible(false);
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_view->setMinimumHeight(320);
    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(m_view);
    right->addWidget(m_table);
    right->setStretchFactor(0, 4);
    right->setStretchFactor(1, 1);
    // The chart takes most of the height, the table (a row per group) the rest.
    right->setSizes({640, 200});
    auto* results = new QWidget;
    auto* resultsLayout = new QVBoxLayout(results);
    resultsLayout->setContentsMargins(0, 0, 0, 0);
    resultsLayout->addLayout(bar);
    resultsLayout->addWidget(right, 1);

    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(controls);
    split->addWidget(results);
    split->setStretchFactor(1, 1);
    (new QHBoxLayout(this))->addWidget(split);
    resize(1200, 860);

    connect(m_run, &QPushButton::clicked, this, &VowelSpacePanel::run);
    connect(m_normalise, &QComboBox::currentIndexChanged, this, &VowelSpacePanel::updateScale);
    connect(m_job, &BackgroundJob::finished, this, &VowelSpacePanel::jobFinished);
    connect(m_exportChart, &QPushButton::clicked, this, &VowelSpacePanel::chooseChartFile);
    connect(m_exportTable, &QPushButton::clicked, this, &VowelSpacePanel::chooseTableFile);
    m_status->setText(tr("Open a corpus, write a query and press Draw."));
}

VowelSpacePanel::~VowelSpacePanel() = default;

void VowelSpacePanel::setCorpus(const std::filesystem::path& file) {
    m_job->cancel();
    m_pending.reset();
    m_run->setEnabled(true);
    clearShown();
    m_corpus = file;
    m_status->setText(file.empty() ? tr("No corpus is open.")
                                   : tr("Write a query and press Draw."));
}

void VowelSpacePanel::followSession(CorpusSession& session) {
    connect(&session, &CorpusSession::aboutToClose, this, [this] { setCorpus({}); });
    connect(&session, &CorpusSession::opened, this, [this, s = &session] { setCorpus(s->path()); });
}

VowelSpaceRequest VowelSpacePanel::request() const {
    VowelSpaceRequest r;
    for (const QString& line : m_queries->toPlainText().split(QLatin1Char('\n'))) {
        if (!line.trimmed().isEmpty()) r.queries << line.trimmed();
    }
    r.options.grouping = static_cast<VowelGrouping>(m_by->currentData().toInt());
    r.options.at = static_cast<VowelMeasure>(m_at->currentData().toInt());
    r.options.normalisation = static_cast<Normalisation>(m_normalise->currentData().toInt());
    if (r.options.normalisation == Normalisation::kNone && m_scale->currentIndex() == 1)
        r.options.normalisation = Normalisation::kBark;
    r.options.track = m_track->text().trimmed().toStdString();
    if (r.options.track.empty()) r.options.track = "fm";
    r.ellipses = static_cast<VowelEllipses>(m_ellipses->currentData().toInt());
    r.points = m_points->isChecked();
    return r;
}

void VowelSpacePanel::setRequest(const VowelSpaceRequest& r) {
    m_queries->setPlainText(r.queries.join(QLatin1Char('\n')));
    m_by->setCurrentIndex(m_by->findData(static_cast<int>(r.options.grouping)));
    m_at->setCurrentIndex(m_at->findData(static_cast<int>(r.options.at)));
    const bool bark = r.options.normalisation == Normalisation::kBark;
    const int normalise = m_normalise->findData(static_cast<int>(r.options.normalisation));
    m_normalise->setCurrentIndex(normalise < 0 ? 0 : normalise);
    m_scale->setCurrentIndex(bark ? 1 : 0);
    updateScale();
    m_track->setText(QString::fromStdString(r.options.track));
    m_ellipses->setCurrentIndex(m_ellipses->findData(static_cast<int>(r.ellipses)));
    m_points->setChecked(r.points);
}

void VowelSpacePanel::updateScale() {
    const bool speaker = m_normalise->currentIndex() > 0;
    if (speaker) m_scale->setCurrentIndex(0);
    m_scale->setEnabled(!speaker);
}

bool VowelSpacePanel::run() {
    const VowelSpaceRequest request = this->request();
    QString refusal;
    if (m_corpus.empty())
        refusal = tr("No corpus is open.");
    else if (request.queries.isEmpty())
        refusal = tr("Write a query: its hits are the vowel tokens.");
    else if (m_job->running())
        refusal = tr("The vowel space is being measured.");
    if (!refusal.isEmpty()) {
        m_status->setText(refusal);
        return false;
    }
    auto slot = std::make_shared<std::optional<Outcome>>();
    const std::filesystem::path corpusFile = m_corpus;
    m_job->start(tr("Vowel space"), [slot, corpusFile, request](const JobProgress&) {
        db::eql::QueryEngine engine(corpusFile);
        db::eql::ResultList rows;
        for (qsizetype i = 0; i < request.queries.size(); ++i) {
            try {
                db::eql::ResultList hits = engine.query(request.queries[i].toStdString());
                rows.insert(rows.end(), std::make_move_iterator(hits.begin()),
                            std::make_move_iterator(hits.end()));
            } catch (const schema::Error& e) {
                // Which of the queries, as the compare view names its group.
                throw schema::Error(e.kind(),
                                    fmt::format("query {} ({}), {}", i + 1,
                                                request.queries[i].toStdString(), e.where()),
                                    e.message());
            }
        }
        db::Corpus corpus = db::Corpus::open(corpusFile, db::OpenMode::kReadOnly);
        analysis::TrackSource source(corpus);
        const std::string& track = request.options.track;
        if (!source.existsInCorpus(track))
            throw schema::Error(schema::ErrorKind::kNotFound, "vowel space",
                                fmt::format("the corpus has no track {}: run Analyse › F0, "
                                            "intensity and formants first",
                                            track));
        Outcome outcome;
        outcome.hits = rows.size();
        outcome.figure = vowelFigureOptions(request, corpus.meta().name);
        try {
            outcome.space = analysis::measureVowels(corpus, source, rows, request.options);
        } catch (const schema::Error& e) {
            if (e.kind() != schema::ErrorKind::kNotFound) throw;
            throw schema::Error(e.kind(), e.where(),
                                e.message() + " (run Analyse › F0, intensity and formants first)");
        }
        if (outcome.space.tokens.empty())
            throw schema::Error(
                schema::ErrorKind::kNotFound, "vowel space",
                fmt::format("none of the {} hits has F1 and F2 in track {}", rows.size(), track));
        *slot = std::move(outcome);
        return QString();
    });
    m_pending = slot;
    m_run->setEnabled(false);
    m_status->setText(tr("Measuring F1 and F2…"));
    return true;
}

bool VowelSpacePanel::running() const {
    return m_job->running();
}

bool VowelSpacePanel::waitForResult(int timeoutMs) {
    return m_job->waitAndDeliver(timeoutMs, this);
}

QString VowelSpacePanel::statusText() const {
    return m_status->text();
}

void VowelSpacePanel::jobFinished(bool ok, const QString& message) {
    m_run->setEnabled(true);
    const std::shared_ptr<std::optional<Outcome>> slot = std::exchange(m_pending, nullptr);
    if (!slot) return;  // A run for a corpus no longer shown.
    if (!ok || !*slot) {
        showFailure(message);
        return;
    }
    Outcome& outcome = **slot;
    const charts::ComparisonFigure figure = charts::vowelFigure(outcome.space, outcome.figure);
    try {
        m_view->setFigure(figure);
    } catch (const schema::Error& e) {
        showFailure(vowelPanelError(e));
        return;
    }
    showSpace(std::move(outcome.space), outcome.hits);
    emit finished(true);
}

void VowelSpacePanel::showFailure(const QString& message) {
    clearShown();
    m_status->setText(tr("Vowel space failed: %1").arg(message));
    emit finished(false);
}

void VowelSpacePanel::showSpace(analysis::VowelSpace space, std::size_t hits) {
    const QString unit = QString::fromStdString(space.unit);
    const QStringList headers{tr("group"),
                              tr("n"),
                              tr("F1 mean (%1)").arg(unit),
                              tr("F1 sd"),
                              tr("F2 mean (%1)").arg(unit),
                              tr("F2 sd")};
    m_table->clear();
    m_table->setColumnCount(static_cast<int>(headers.size()));
    m_table->setHorizontalHeaderLabels(headers);
    m_table->setRowCount(static_cast<int>(space.groups.size()));
    for (std::size_t i = 0; i < space.groups.size(); ++i) {
        const analysis::VowelGroup& g = space.groups[i];
        const QString cells[] = {
            QString::fromStdString(g.label),      QString::number(static_cast<qulonglong>(g.n)),
            vowelPanelCell(g.meanF1, space.unit), vowelPanelCell(g.sdF1, space.unit),
            vowelPanelCell(g.meanF2, space.unit), vowelPanelCell(g.sdF2, space.unit)};
        for (int c = 0; c < static_cast<int>(headers.size()); ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_table->setItem(static_cast<int>(i), c, item);
        }
    }
    m_table->resizeColumnsToContents();
    m_statement->setText(
        tr("F1 and F2 of track %1 %2, in %3; normalisation: %4")
            .arg(QString::fromStdString(space.options.track),
                 space.options.at == VowelMeasure::kMid ? tr("at the temporal midpoint")
                                                        : tr("averaged over the segment"),
                 unit, QString::fromUtf8(analysis::normalisationName(space.normalisation))));
    m_status->setText(
        space.missed.empty()
            ? tr("%n token(s) in %1 group(s).", nullptr, static_cast<int>(space.tokens.size()))
                  .arg(space.groups.size())
            : tr("%1 of %2 hits have no F1 or F2 (no times, or no formant there) and are left "
                 "out; %3 tokens in %4 groups.")
                  .arg(space.missed.size())
                  .arg(hits)
                  .arg(space.tokens.size())
                  .arg(space.groups.size()));
    m_space = std::move(space);
    m_exportChart->setEnabled(true);
    m_exportTable->setEnabled(true);
}

void VowelSpacePanel::clearShown() {
    m_space.reset();
    m_view->clear();
    m_table->clear();
    m_table->setRowCount(0);
    m_table->setColumnCount(0);
    m_statement->clear();
    m_exportChart->setEnabled(false);
    m_exportTable->setEnabled(false);
}

void VowelSpacePanel::exportChart(const std::filesystem::path& file,
                                  const charts::PlotSize& size) const {
    if (!m_space)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, file.string(),
                            "the vowel space shows no chart to export");
    m_view->exportFigure(file, size);
}

void VowelSpacePanel::exportTable(const std::filesystem::path& file) const {
    if (!m_space)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, file.string(),
                            "the vowel space shows no table to export");
    std::ofstream out(file, std::ios::binary);
    if (out) {
        writeCsvLine(out, {"group", "n", "F1_mean", "F1_sd", "F2_mean", "F2_sd", "unit",
                           "normalisation", "at"});
        for (const analysis::VowelGroup& g : m_space->groups)
            writeCsvLine(out, {g.label, std::to_string(g.n), vowelPanelCsvNumber(g.meanF1),
                               vowelPanelCsvNumber(g.sdF1), vowelPanelCsvNumber(g.meanF2),
                               vowelPanelCsvNumber(g.sdF2), m_space->unit,
                               analysis::normalisationName(m_space->normalisation),
                               vowelPanelMeasureName(m_space->options.at)});
    }
    out.close();
    if (!out) throw schema::Error(schema::ErrorKind::kIo, file.string(), "cannot be written");
}

void VowelSpacePanel::chooseChartFile() {
    QString selected;
    const QString file =
        QFileDialog::getSaveFileName(this, tr("Export chart"), QStringLiteral("vowels.png"),
                                     tr("PNG image (*.png);;SVG drawing (*.svg)"), &selected);
    if (file.isEmpty()) return;
    try {
        exportChart(file.toStdString());
        m_status->setText(tr("Wrote %1").arg(file));
    } catch (const schema::Error& e) {
        QMessageBox::warning(this, tr("Export chart"), vowelPanelError(e));
    }
}

void VowelSpacePanel::chooseTableFile() {
    const QString file = QFileDialog::getSaveFileName(
        this, tr("Export table"), QStringLiteral("vowels.csv"), tr("CSV (*.csv)"));
    if (file.isEmpty()) return;
    try {
        exportTable(file.toStdString());
        m_status->setText(tr("Wrote %1").arg(file));
    } catch (const schema::Error& e) {
        QMessageBox::warning(this, tr("Export table"), vowelPanelError(e));
    }
}

}  // namespace prosodb::studio
