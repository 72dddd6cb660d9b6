// app/studio/panels/compare_panel.cpp: the compare view's controls, its background run and its
// exports.
#include "app/studio/panels/compare_panel.h"

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <fstream>
#include <set>
#include <utility>

#include "app/charts/comparison_figure.h"
#include "app/charts/comparison_view.h"
#include "app/studio/jobs/background_job.h"
#include "app/studio/models/corpus_session.h"
#include "app/studio/panels/compare_panel_table.h"
#include "app/studio/panels/synthetic_banner.h"
#include "db/corpus.h"
#include "db/fit_store.h"
#include "db/track_store.h"
#include "fitting/rig_definition.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

// Derived measures of a take are stored as "<take>.<measure>" with this algorithm.
constexpr const char* kMeasureAlgorithm = "mocap-distance";
// More panels than this and the figure is laid out four to a row, so that two rows hold it.
constexpr std::size_t kWidePanels = 6;

void fillList(QListWidget* list, const std::vector<CompareChoices::Choice>& choices) {
    list->clear();
    for (const CompareChoices::Choice& c : choices) {
        auto* item = new QListWidgetItem(QString::fromStdString(c.name), list);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
        item->setCheckState(c.chosen ? Qt::Checked : Qt::Unchecked);
    }
}

QStringList listNames(const QListWidget* list, bool onlyChecked) {
    QStringList out;
    for (int i = 0; i < list->count(); ++i) {
        const QListWidgetItem* item = list->item(i);
        if (!onlyChecked || item->checkState() == Qt::Checked) out << item->text();
    }
    return out;
}

QStringList checkNames(QListWidget* list, const QStringList& names) {
    QStringList unknown = names;
    for (int i = 0; i < list->count(); ++i) {
        QListWidgetItem* item = list->item(i);
        item->setCheckState(names.contains(item->text()) ? Qt::Checked : Qt::Unchecked);
        unknown.removeAll(item->text());
    }
    return unknown;
}

QListWidget* choiceList() {
    auto* list = new QListWidget;
    list->setSelectionMode(QAbstractItemView::NoSelection);
    list->setUniformItemSizes(true);
    return list;
}

}  // namespace

CompareChoices compareChoices(const std::filesystem::path& corpusFile) {
    db::Corpus corpus = db::Corpus::open(corpusFile, db::OpenMode::kReadOnly);
    std::set<std::string> stored;
    std::set<std::string> measures;
    for (const db::TrackSummary& t : corpus.tracks().list()) {
        const std::size_t dot = t.name.rfind('.');
        if (t.algorithm == kMeasureAlgorithm && dot != std::string::npos &&
            dot + 1 < t.name.size()) {
            measures.insert(t.name.substr(dot + 1));
        } else {
            stored.insert(t.name);
        }
    }
    const bool parameters = !corpus.fits().list().empty() || stored.count("param:OPEN_JAW") > 0;
    CompareChoices out;
    auto track = [&](const std::string& name, bool chosen) {
        out.tracks.push_back({name, chosen});
        stored.erase(name);
    };
    auto measure = [&](const std::string& name, bool chosen) {
        out.measures.push_back({name, chosen});
    };
    measure("duration", true);
    for (const char* acoustic : {"f0", "intensity"}) {
        if (!stored.count(acoustic)) continue;
        track(acoustic, true);
        measure(std::string(acoustic) + ":mean", true);
        measure(std::string(acoustic) + ":peak", true);
        measure(std::string(acoustic) + ":min", false);
    }
    for (const std::string& m : measures) {
        track(m, false);
        measure(m + ":mean", false);
        measure(m + ":peak", false);
        measure(m + ":min", false);
    }
    if (parameters) {
        for (const std::string& p : fitting::rigParameterNames()) {
            track("param:" + p, p == "OPEN_JAW");
            measure("param:" + p + ":mid", true);
        }
        for (const std::string& p : fitting::rigParameterNames())
            measure("param:" + p + ":extreme", false);
    }
    if (stored.count("fit:error_mm")) {
        track("fit:error_mm", false);
        measure("fit:error_mm:mean", false);
    }
    // Other stored tracks (imported SSFF, formants) as they are; parameter tracks of unknown
    // names as well.
    for (const std::string& name : std::vector<std::string>(stored.begin(), stored.end()))
        track(name, false);
    return out;
}

ComparePanel::ComparePanel(QWidget* parent)
    : QWidget(parent),
      m_job(new BackgroundJob(this)),
      m_groupRows(new QVBoxLayout),
      m_tracks(choiceList()),
      m_measures(choiceList()),
      m_extraMeasures(new QLineEdit),
      m_points(new QSpinBox),
      m_context(new QDoubleSpinBox),
      m_run(new QPushButton(tr("Compare"))),
      m_status(new QLabel),
      m_summary(new QLabel),
      m_view(new charts::ComparisonView),
      m_table(new ComparisonTableModel(this)),
      m_tableView(new QTableView),
      m_exportChart(new QToolButton),
      m_exportTable(new QPushButton(tr("Export table (CSV)…"))) {
    auto* groupsBox = new QGroupBox(tr("Groups (EQL queries)"));
    auto* groupsLayout = new QVBoxLayout(groupsBox);
    groupsLayout->addLayout(m_groupRows);
    auto* add = new QPushButton(tr("Add group"));
    groupsLayout->addWidget(add);
    connect(add, &QPushButton::clicked, this, [this] { addGroup(); });
    addGroup();
    addGroup();

    auto* tracksBox = new QGroupBox(tr("Tracks (curves)"));
    (new QVBoxLayout(tracksBox))->addWidget(m_tracks);
    auto* measuresBox = new QGroupBox(tr("Measures (bars, statistics)"));
    auto* measuresLayout = new QVBoxLayout(measuresBox);
    measuresLayout->addWidget(m_measures);
    m_extraMeasures->setPlaceholderText(tr("more: TRACK:STAT, … (mean, peak, min, mid, extreme)"));
    measuresLayout->addWidget(m_extraMeasures);

    m_points->setRange(2, 1000);
    m_points->setValue(21);
    m_context->setRange(0.0, 5.0);
    m_context->setSingleStep(0.05);
    m_context->setDecimals(3);
    m_context->setSuffix(tr(" s"));
    auto* form = new QFormLayout;
    form->addRow(tr("Normalised points"), m_points);
    form->addRow(tr("Context"), m_context);

    m_status->setWordWrap(true);
    auto* controls = new QWidget;
    auto* left = new QVBoxLayout(controls);
    left->addWidget(groupsBox);
    left->addWidget(tracksBox, 1);
    left->addWidget(measuresBox, 2);
    left->addLayout(form);
    left->addWidget(m_run);
    left->addWidget(m_status);
    controls->setMinimumWidth(280);
    controls->setMaximumWidth(420);

    m_exportChart->setText(tr("Export chart…"));
    m_exportChart->setPopupMode(QToolButton::InstantPopup);
    m_exportChart->setMenu(new QMenu(m_exportChart));
    m_exportChart->setEnabled(false);
    m_exportTable->setEnabled(false);
    connect(m_exportTable, &QPushButton::clicked, this, &ComparePanel::chooseTableFile);
    m_summary->setWordWrap(true);
    auto* bar = new QHBoxLayout;
    bar->addWidget(m_summary, 1);
    bar->addWidget(m_exportChart);
    bar->addWidget(m_exportTable);

    m_tableView->setModel(m_table);
    m_tableView->setSortingEnabled(false);
    m_tableView->verticalHeader()->setVisible(false);
    m_tableView->verticalHeader()->setDefaultSectionSize(m_tableView->fontMetrics().height() + 6);
    m_tableView->horizontalHeader()->setStretchLastSection(true);
    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(m_view);
    right->addWidget(m_tableView);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 1);
    auto* results = new QWidget;
    auto* resultsLayout = new QVBoxLayout(results);
    resultsLayout->setContentsMargins(0, 0, 0, 0);
    resultsLayout->addLayout(bar);
    resultsLayout->addWidget(right, 1);

    auto* layout = new QHBoxLayout(this);
    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(controls);
    split->addWidget(results);
    split->setStretchFactor(1, 1);
    layout->addWidget(split);

    connect(m_run, &QPushButton::clicked, this, &ComparePanel::run);
    connect(m_job, &BackgroundJob::finished, this, &ComparePanel::jobFinished);
    m_status->setText(tr("Open a corpus, write two or more queries and press Compare."));
}

ComparePanel::~ComparePanel() = default;

bool ComparePanel::setCorpus(const std::filesystem::path& file) {
    m_job->cancel();
    m_pending.reset();
    m_result.reset();
    m_synthetic.reset();
    m_view->clear();
    m_table->setComparison({});
    m_summary->clear();
    m_exportChart->setEnabled(false);
    m_exportTable->setEnabled(false);
    m_tracks->clear();
    m_measures->clear();
    m_corpus = file;
    if (file.empty()) return true;
    try {
        const CompareChoices choices = compareChoices(file);
        fillList(m_tracks, choices.tracks);
        fillList(m_measures, choices.measures);
    } catch (const schema::Error& e) {
        m_corpus.clear();
        m_status->setText(QString::fromStdString(e.where() + ": " + e.message()));
        return false;
    }
    m_status->setText(tr("Write two or more queries and press Compare."));
    return true;
}

void ComparePanel::followSession(CorpusSession& session) {
    connect(&session, &CorpusSession::aboutToClose, this, [this] { setCorpus({}); });
    connect(&session, &CorpusSession::opened, this, [this, s = &session] { setCorpus(s->path()); });
}

void ComparePanel::addGroup(const QString& label, const QString& eql) {
    auto* row = new QWidget;
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* name = new QLineEdit(label);
    name->setObjectName(QStringLiteral("label"));
    name->setPlaceholderText(tr("label"));
    name->setMaximumWidth(90);
    auto* query = new QLineEdit(eql);
    query->setObjectName(QStringLiteral("query"));
    query->setPlaceholderText(m_groupRows->count() == 0 ? tr("e.g. Phoneme == AH0")
                                                        : tr("e.g. Phoneme == AH1"));
    connect(query, &QLineEdit::returnPressed, this, &ComparePanel::run);
    auto* remove = new QToolButton;
    remove->setText(QStringLiteral("×"));
    remove->setToolTip(tr("Remove this group"));
    connect(remove, &QToolButton::clicked, row, &QObject::deleteLater);
    layout->addWidget(name);
    layout->addWidget(query, 1);
    layout->addWidget(remove);
    m_groupRows->addWidget(row);
}

void ComparePanel::setGroups(const std::vector<analysis::ComparisonGroup>& groups) {
    while (QLayoutItem* item = m_groupRows->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    for (const analysis::ComparisonGroup& g : groups)
        addGroup(QString::fromStdString(g.label), QString::fromStdString(g.eql));
    for (std::size_t i = groups.size(); i < 2; ++i) addGroup();
}

std::vector<analysis::ComparisonGroup> ComparePanel::groups() const {
    std::vector<analysis::ComparisonGroup> out;
    for (int i = 0; i < m_groupRows->count(); ++i) {
        const QWidget* row = m_groupRows->itemAt(i)->widget();
        const auto* query = row ? row->findChild<QLineEdit*>(QStringLiteral("query")) : nullptr;
        if (!query || query->text().trimmed().isEmpty()) continue;
        const auto* name = row->findChild<QLineEdit*>(QStringLiteral("label"));
        out.push_back(
            {name->text().trimmed().toStdString(), query->text().trimmed().toStdString()});
    }
    return out;
}

QStringList ComparePanel::chosenTracks() const {
    return listNames(m_tracks, true);
}
QStringList ComparePanel::chosenMeasures() const {
    return listNames(m_measures, true);
}
QStringList ComparePanel::chooseTracks(const QStringList& names) {
    return checkNames(m_tracks, names);
}
QStringList ComparePanel::chooseMeasures(const QStringList& names) {
    return checkNames(m_measures, names);
}
QStringList ComparePanel::availableTracks() const {
    return listNames(m_tracks, false);
}
QStringList ComparePanel::availableMeasures() const {
    return listNames(m_measures, false);
}

analysis::ComparisonOptions ComparePanel::options() const {
    analysis::ComparisonOptions o;
    for (const QString& t : chosenTracks()) o.tracks.push_back(t.toStdString());
    for (const QString& m : chosenMeasures()) o.measures.push_back(m.toStdString());
    for (const QString& m : m_extraMeasures->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const std::string name = m.trimmed().toStdString();
        if (!name.empty() &&
            std::find(o.measures.begin(), o.measures.end(), name) == o.measures.end())
            o.measures.push_back(name);
    }
    o.points = m_points->value();
    o.contextSeconds = m_context->value();
    return o;
}

bool ComparePanel::run() {
    const std::vector<analysis::ComparisonGroup> groups = this->groups();
    const analysis::ComparisonOptions options = this->options();
    QString refusal;
    if (m_corpus.empty())
        refusal = tr("No corpus is open.");
    else if (groups.size() < 2)
        refusal = tr("Write at least two queries.");
    else if (options.tracks.empty() && options.measures.empty())
        refusal = tr("Choose a track or a measure.");
    else if (m_job->running())
        refusal = tr("A comparison is running.");
    if (!refusal.isEmpty()) {
        m_status->setText(refusal);
        return false;
    }
    auto slot = std::make_shared<std::optional<CompareRun>>();
    const std::filesystem::path corpus = m_corpus;
    m_job->start(tr("Compare"), [slot, corpus, groups, options](const JobProgress&) {
        CompareRun run{analysis::compareGroups(corpus, groups, options), std::nullopt};
        run.synthetic = analysis::syntheticPartOf(corpus, groups, options, run.comparison);
        *slot = std::move(run);
        return QString();
    });
    m_pending = slot;
    m_run->setEnabled(false);
    m_status->setText(tr("Comparing %n group(s)…", nullptr, static_cast<int>(groups.size())));
    return true;
}

bool ComparePanel::running() const {
    return m_job->running();
}

bool ComparePanel::waitForResult(int timeoutMs) {
    return m_job->waitAndDeliver(timeoutMs, this);
}

QString ComparePanel::statusText() const {
    return m_status->text();
}

QString ComparePanel::summaryText() const {
    return m_summary->text();
}

void ComparePanel::jobFinished(bool ok, const QString& message) {
    m_run->setEnabled(true);
    const std::shared_ptr<std::optional<CompareRun>> slot = std::exchange(m_pending, nullptr);
    if (!slot) return;  // A run for a corpus no longer shown.
    if (!ok || !*slot) {
        m_status->setText(tr("Comparison failed: %1").arg(message));
        emit finished(false);
        return;
    }
    showComparison(std::move(**slot));
    emit finished(true);
}

void ComparePanel::showComparison(CompareRun run) {
    analysis::Comparison& comparison = run.comparison;
    charts::ComparisonFigure figure = charts::comparisonFigure(comparison);
    if (figure.panels.size() > kWidePanels) figure.columns = 4;
    if (run.synthetic) charts::markSynthetic(figure, comparison, *run.synthetic);
    m_synthetic = std::move(run.synthetic);
    QStringList summary;
    QStringList empty;
    for (const analysis::GroupSummary& g : comparison.groups) {
        summary << tr("<b>%1</b>: n = %2, %3 ± %4 ms")
                       .arg(QString::fromStdString(g.label).toHtmlEscaped())
                       .arg(static_cast<qulonglong>(g.n))
                       .arg(g.durationMs.mean, 0, 'f', 1)
                       .arg(g.durationMs.sd, 0, 'f', 1);
        if (g.n == 0) empty << QString::fromStdString(g.label);
    }
    // As the CLI's compare states them: the figures come from the hand-corrected versions.
    if (!comparison.correctedTracks.empty()) {
        QStringList corrected;
        for (const std::string& t : comparison.correctedTracks)
            corrected << QString::fromStdString(t).toHtmlEscaped();
        summary << tr("hand-corrected tracks: %1").arg(corrected.join(QStringLiteral(", ")));
    }
    m_summary->setText(summary.join(QStringLiteral(" · ")));
    m_table->setComparison(comparison);
    m_tableView->resizeColumnsToContents();
    m_result = std::move(comparison);
    try {
        m_view->setFigure(figure);
    } catch (const schema::Error& e) {
        m_view->clear();
        m_status->setText(tr("Nothing to draw: %1").arg(QString::fromStdString(e.message())));
        m_exportTable->setEnabled(true);
        return;
    }
    rebuildExportMenu();
    m_exportChart->setEnabled(true);
    m_exportTable->setEnabled(true);
    m_status->setText(
        empty.isEmpty()
            ? tr("%n chart(s), %1 table row(s).", nullptr, static_cast<int>(figure.panels.size()))
                  .arg(m_table->rowCount())
            : tr("No hits with times: %1.").arg(empty.join(QStringLiteral(", "))));
}

void ComparePanel::rebuildExportMenu() {
    QMenu* menu = m_exportChart->menu();
    menu->clear();
    menu->addAction(tr("Whole figure…"), this, [this] { chooseChartFile(-1); });
    menu->addSeparator();
    const auto& panels = m_view->figure().panels;
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const std::string title = std::visit([](const auto& p) { return p.title; }, panels[i]);
        menu->addAction(tr("%1. %2…").arg(i + 1).arg(QString::fromStdString(title)), this,
                        [this, i] { chooseChartFile(static_cast<int>(i)); });
    }
}

void ComparePanel::exportChart(int index,
                               const std::filesystem::path& file,
                               const charts::PlotSize& size) const {
    if (index < 0)
        m_view->exportFigure(file, size);
    else
        m_view->exportPanel(static_cast<std::size_t>(index), file, size);
}

void ComparePanel::exportTable(const std::filesystem::path& file) const {
    if (!m_result)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, file.string(),
                            "the compare view shows no comparison to export");
    std::ofstream out(file, std::ios::binary);
    if (out) writeComparisonTableCsv(out, *m_result);
    out.close();
    if (!out) throw schema::Error(schema::ErrorKind::kIo, file.string(), "cannot be written");
}

void ComparePanel::chooseChartFile(int index) {
    QString selected;
    const QString file =
        QFileDialog::getSaveFileName(this, tr("Export chart"), QStringLiteral("compare.png"),
                                     tr("PNG image (*.png);;SVG drawing (*.svg)"), &selected);
    if (file.isEmpty()) return;
    try {
        exportChart(index, file.toStdString());
        m_status->setText(tr("Wrote %1").arg(file));
    } catch (const schema::Error& e) {
        QMessageBox::warning(this, tr("Export chart"),
                             QString::fromStdString(e.where() + ": " + e.message()));
    }
}

void ComparePanel::chooseTableFile() {
    const QString file = QFileDialog::getSaveFileName(
        this, tr("Export table"), QStringLiteral("compare.csv"), tr("CSV (*.csv)"));
    if (file.isEmpty()) return;
    try {
        exportTable(file.toStdString());
        m_status->setText(tr("Wrote %1").arg(file));
    } catch (const schema::Error& e) {
        QMessageBox::warning(this, tr("Export table"),
                             QString::fromStdString(e.where() + ": " + e.message()));
    }
}

}  // namespace prosodb::studio
