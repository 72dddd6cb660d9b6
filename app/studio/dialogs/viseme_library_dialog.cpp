// app/studio/dialogs/viseme_library_dialog.cpp: the library's controls, its background build, the
// groups table, the trajectory preview and the exports.
#include "app/studio/dialogs/viseme_library_dialog.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

#include "app/analysis/synthetic_mark.h"
#include "app/analysis/viseme_library_json.h"
#include "app/charts/comparison_figure.h"
#include "app/charts/comparison_view.h"
#include "app/studio/jobs/background_job.h"
#include "app/studio/models/corpus_session.h"
#include "app/studio/models/result_table_model.h"
#include "app/studio/panels/synthetic_banner.h"
#include "db/corpus.h"
#include "fitting/rig_definition.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

constexpr analysis::VisemeGrouping kGroupings[] = {
    analysis::VisemeGrouping::kPhoneme, analysis::VisemeGrouping::kPhonemeStress,
    analysis::VisemeGrouping::kPhonemeCondition, analysis::VisemeGrouping::kPhonemeStressCondition};

QTableWidgetItem* numberItem(double value, int decimals) {
    auto* item = new QTableWidgetItem(std::isnan(value) ? QStringLiteral("NA")
                                                        : QString::number(value, 'f', decimals));
    item->setData(Qt::UserRole, value);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

void writeText(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    if (out) out << text;
    out.close();
    if (!out) throw schema::Error(schema::ErrorKind::kIo, file.string(), "cannot be written");
}

}  // namespace

VisemeLibraryDialog::VisemeLibraryDialog(QWidget* parent)
    : QDialog(parent),
      m_job(new BackgroundJob(this)),
      m_query(new QLineEdit(QStringLiteral("Phoneme =~ .*"))),
      m_grouping(new QComboBox),
      m_points(new QSpinBox),
      m_fit(new QLineEdit),
      m_build(new QPushButton(tr("Build library"))),
      m_status(new QLabel),
      m_syntheticBanner(makeSyntheticBanner()),
      m_groups(new QTableWidget),
      m_parameter(new QComboBox),
      m_preview(new charts::ComparisonView),
      m_exportJson(new QPushButton(tr("Export JSON…"))),
      m_exportCsv(new QPushButton(tr("Export CSV…"))) {
    setWindowTitle(tr("Viseme library"));
    for (analysis::VisemeGrouping g : kGroupings)
        m_grouping->addItem(QString::fromUtf8(analysis::visemeGroupingName(g)));
    m_points->setRange(2, 1000);
    m_points->setValue(11);
    m_fit->setPlaceholderText(tr("latest fit; or lm, grid, a fit id"));
    for (const std::string& p : fitting::rigParameterNames())
        m_parameter->addItem(QString::fromStdString(p));

    auto* form = new QFormLayout;
    form->addRow(tr("Query"), m_query);
    form->addRow(tr("Groups"), m_grouping);
    form->addRow(tr("Trajectory points"), m_points);
    form->addRow(tr("Fit"), m_fit);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_build);
    buttons->addStretch(1);
    buttons->addWidget(m_exportJson);
    buttons->addWidget(m_exportCsv);
    m_exportJson->setEnabled(false);
    m_exportCsv->setEnabled(false);

    QStringList headers{tr("group"), tr("n"), tr("duration (ms)")};
    for (const std::string& p : fitting::rigParameterNames()) headers << QString::fromStdString(p);
    m_groups->setColumnCount(static_cast<int>(headers.size()));
    m_groups->setHorizontalHeaderLabels(headers);
    m_groups->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_groups->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_groups->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_groups->verticalHeader()->setVisible(false);
    m_groups->setToolTip(
        tr("Parameter columns: the mean at the temporal midpoint. Select groups to preview their "
           "trajectories."));

    auto* previewPane = new QWidget;
    auto* previewLayout = new QVBoxLayout(previewPane);
    previewLayout->setContentsMargins(0, 0, 0, 0);
    auto* parameterRow = new QHBoxLayout;
    parameterRow->addWidget(new QLabel(tr("Trajectory of")));
    parameterRow->addWidget(m_parameter, 1);
    previewLayout->addLayout(parameterRow);
    previewLayout->addWidget(m_preview, 1);
    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(m_groups);
    split->addWidget(previewPane);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);

    m_status->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(m_syntheticBanner);
    layout->addWidget(m_status);
    layout->addWidget(split, 1);
    resize(1200, 700);

    connect(m_build, &QPushButton::clicked, this, &VisemeLibraryDialog::build);
    connect(m_job, &BackgroundJob::finished, this, &VisemeLibraryDialog::jobFinished);
    connect(m_groups, &QTableWidget::itemSelectionChanged, this,
            &VisemeLibraryDialog::updatePreview);
    connect(m_parameter, &QComboBox::currentIndexChanged, this,
            &VisemeLibraryDialog::updatePreview);
    connect(m_exportJson, &QPushButton::clicked, this, [this] { chooseFile(true); });
    connect(m_exportCsv, &QPushButton::clicked, this, [this] { chooseFile(false); });
    m_status->setText(tr("Build a library from the corpus's fitted parameters."));
}

VisemeLibraryDialog::~VisemeLibraryDialog() = default;

void VisemeLibraryDialog::setCorpus(const std::filesystem::path& file) {
    m_job->cancel();
    m_pending.reset();
    m_library.reset();
    m_synthetic.reset();
    showSyntheticBanner(m_syntheticBanner, std::nullopt);
    m_groups->setRowCount(0);
    m_preview->clear();
    m_exportJson->setEnabled(false);
    m_exportCsv->setEnabled(false);
    m_corpus = file;
}

void VisemeLibraryDialog::followSession(CorpusSession& session) {
    connect(&session, &CorpusSession::aboutToClose, this, [this] { setCorpus({}); });
    connect(&session, &CorpusSession::opened, this, [this, s = &session] { setCorpus(s->path()); });
}

analysis::VisemeLibraryOptions VisemeLibraryDialog::options() const {
    analysis::VisemeLibraryOptions o;
    o.query = m_query->text().trimmed().toStdString();
    o.grouping = kGroupings[std::max(0, m_grouping->currentIndex())];
    o.points = m_points->value();
    o.fit = m_fit->text().trimmed().toStdString();
    return o;
}

void VisemeLibraryDialog::setOptions(const analysis::VisemeLibraryOptions& options) {
    m_query->setText(QString::fromStdString(options.query));
    for (int i = 0; i < static_cast<int>(std::size(kGroupings)); ++i) {
        if (kGroupings[i] == options.grouping) m_grouping->setCurrentIndex(i);
    }
    m_points->setValue(options.points);
    m_fit->setText(QString::fromStdString(options.fit));
}

bool VisemeLibraryDialog::build() {
    if (m_corpus.empty() || m_job->running()) {
        m_status->setText(m_corpus.empty() ? tr("No corpus is open.")
                                           : tr("A library is being built."));
        return false;
    }
    auto slot = std::make_shared<std::optional<VisemeLibraryRun>>();
    const std::filesystem::path corpus = m_corpus;
    const analysis::VisemeLibraryOptions options = this->options();
    m_job->start(tr("Viseme library"), [slot, corpus, options](const JobProgress&) {
        VisemeLibraryRun run{analysis::buildVisemeLibrary(corpus, options), std::nullopt};
        db::Corpus store = db::Corpus::open(corpus, db::OpenMode::kReadOnly);
        run.synthetic = analysis::visemeLibrarySyntheticNote(store, run.library);
        *slot = std::move(run);
        return QString();
    });
    m_pending = slot;
    m_build->setEnabled(false);
    m_status->setText(tr("Building the library…"));
    return true;
}

bool VisemeLibraryDialog::waitForResult(int timeoutMs) {
    return m_job->waitAndDeliver(timeoutMs, this);
}

QString VisemeLibraryDialog::statusText() const {
    return m_status->text();
}

QString VisemeLibraryDialog::syntheticBanner() const {
    return m_syntheticBanner->isHidden() ? QString() : m_syntheticBanner->text();
}

void VisemeLibraryDialog::jobFinished(bool ok, const QString& message) {
    m_build->setEnabled(true);
    const auto slot = std::exchange(m_pending, nullptr);
    if (!slot) return;
    if (!ok || !*slot) {
        m_status->setText(tr("No library: %1").arg(message));
        emit finished(false);
        return;
    }
    showLibrary(std::move(**slot));
    emit finished(true);
}

void VisemeLibraryDialog::showLibrary(VisemeLibraryRun run) {
    m_library = std::move(run.library);
    m_synthetic = std::move(run.synthetic);
    showSyntheticBanner(m_syntheticBanner, m_synthetic);
    const auto& groups = m_library->groups;
    m_groups->setRowCount(static_cast<int>(groups.size()));
    for (int r = 0; r < static_cast<int>(groups.size()); ++r) {
        const analysis::VisemeGroup& g = groups[static_cast<std::size_t>(r)];
        m_groups->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(g.key)));
        auto* n = new QTableWidgetItem(QString::number(g.n));
        n->setData(Qt::UserRole, static_cast<qulonglong>(g.n));
        n->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_groups->setItem(r, 1, n);
        m_groups->setItem(r, 2, numberItem(g.durationMs.mean, 1));
        for (std::size_t k = 0; k < fitting::kRigParameters; ++k) {
            m_groups->setItem(r, 3 + static_cast<int>(k),
                              numberItem(g.midpoint[k].n ? g.midpoint[k].mean : std::nan(""), 3));
        }
    }
    m_groups->resizeColumnsToContents();
    m_exportJson->setEnabled(true);
    m_exportCsv->setEnabled(true);
    m_status->setText(
        tr("%1 groups from %2 hits (%3 without a fit, left out), %4 fits; grouped by %5. Select "
           "groups to preview them.")
            .arg(groups.size())
            .arg(m_library->hits)
            .arg(m_library->hitsWithoutFit)
            .arg(m_library->fits.size())
            .arg(QString::fromUtf8(analysis::visemeGroupingName(m_library->grouping))));
    if (!groups.empty()) m_groups->selectRow(0);
}

void VisemeLibraryDialog::updatePreview() {
    std::vector<int> rows;
    for (const QModelIndex& index : m_groups->selectionModel()->selectedRows())
        rows.push_back(index.row());
    std::sort(rows.begin(), rows.end());
    previewGroups(rows, m_parameter->currentIndex());
}

void VisemeLibraryDialog::previewGroups(const std::vector<int>& rows, int parameter) {
    if (!m_library || parameter < 0 || parameter >= static_cast<int>(fitting::kRigParameters)) {
        m_preview->clear();
        return;
    }
    const auto k = static_cast<std::size_t>(parameter);
    const std::string& name = fitting::rigParameterNames()[k];
    charts::CurvePanel panel;
    panel.title = name + " trajectory";
    panel.xLabel = "normalised time (%)";
    panel.yLabel = name;
    for (int r : rows) {
        if (r < 0 || r >= static_cast<int>(m_library->groups.size())) continue;
        const analysis::VisemeGroup& g = m_library->groups[static_cast<std::size_t>(r)];
        charts::CurveSeries series;
        series.name = g.key + " (n = " + std::to_string(g.n) + ")";
        const std::size_t points = g.trajectory.size();
        for (std::size_t i = 0; i < points; ++i) {
            series.x.push_back(points > 1 ? 100.0 * static_cast<double>(i) /
                                                static_cast<double>(points - 1)
                                          : 0.0);
            series.mean.push_back(g.trajectory[i][k].mean);
            series.sd.push_back(g.trajectory[i][k].sd);
        }
        panel.series.push_back(std::move(series));
    }
    if (panel.series.empty()) {
        m_preview->clear();
        return;
    }
    charts::ComparisonFigure figure;
    figure.caption = "mean ± 1 sd over the group's hits, in the fitted parameter's unit";
    figure.panels.emplace_back(std::move(panel));
    if (m_synthetic) {
        charts::markFigureSynthetic(figure);
        charts::markPanelSynthetic(figure.panels.front());
    }
    m_preview->setFigure(figure);
}

void VisemeLibraryDialog::exportJson(const std::filesystem::path& file) const {
    if (!m_library)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, file.string(),
                            "no viseme library has been built");
    nlohmann::json document = analysis::visemeLibraryJson(*m_library);
    document["synthetic_note"] = analysis::visemeSyntheticNoteJson(m_synthetic);
    writeText(file, document.dump(1) + "\n");
}

void VisemeLibraryDialog::exportCsv(const std::filesystem::path& file) const {
    if (!m_library)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, file.string(),
                            "no viseme library has been built");
    std::ostringstream text;
    for (const auto& row : analysis::withSyntheticColumn(analysis::visemeLibraryCsvRows(*m_library),
                                                         m_synthetic.has_value()))
        writeCsvLine(text, row);
    writeText(file, text.str());
}

void VisemeLibraryDialog::chooseFile(bool json) {
    const QString file = QFileDialog::getSaveFileName(
        this, json ? tr("Export viseme library (JSON)") : tr("Export viseme library (CSV)"),
        json ? QStringLiteral("visemes.json") : QStringLiteral("visemes.csv"),
        json ? tr("JSON (*.json)") : tr("CSV (*.csv)"));
    if (file.isEmpty()) return;
    try {
        if (json)
            exportJson(file.toStdString());
        else
            exportCsv(file.toStdString());
        m_status->setText(tr("Wrote %1").arg(file));
    } catch (const schema::Error& e) {
        QMessageBox::warning(this, tr("Export viseme library"),
                             QString::fromStdString(e.where() + ": " + e.message()));
    }
}

}  // namespace prosodb::studio
