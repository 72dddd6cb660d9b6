// app/studio/main_window.cpp: wiring the panels, the menus and the background jobs.
#include "app/studio/main_window.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QStatusBar>
#include <QThreadPool>
#include <QVBoxLayout>

#include "app/pipeline/analyse.h"
#include "app/pipeline/import_festival.h"
#include "app/studio/dialogs/analyse_dialog.h"
#include "app/studio/dialogs/fit_dialog.h"
#include "app/studio/dialogs/import_dialog.h"
#include "app/studio/dialogs/segment_dialog.h"
#include "app/studio/dialogs/viseme_library_dialog.h"
#include "app/studio/jobs/background_job.h"
#include "app/studio/jobs/fit_request.h"
#include "app/studio/jobs/import_request.h"
#include "app/studio/jobs/segment_request.h"
#include "app/studio/models/bundle_data.h"
#include "app/studio/models/corpus_session.h"
#include "app/studio/models/corpus_tree_model.h"
#include "app/studio/panels/bundle_notes_panel.h"
#include "app/studio/panels/compare_panel.h"
#include "app/studio/panels/corpus_browser.h"
#include "app/studio/panels/coverage_chart.h"
#include "app/studio/panels/edit_history_panel.h"
#include "app/studio/panels/query_bar.h"
#include "app/studio/panels/results_panel.h"
#include "app/studio/panels/review_panel.h"
#include "app/studio/views/boundary_editor.h"
#include "app/studio/views/face_view.h"
#include "app/studio/views/layers/spectrogram_layer.h"
#include "app/studio/views/signal_view.h"
#include "db/corpus.h"
#include "db/eql/query_engine.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/take_store.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

// The 1-based character a query error points at ("query, character N"), 0 when none.
int errorCharacter(const schema::Error& e) {
    const std::string prefix = "query, character ";
    if (e.where().rfind(prefix, 0) != 0) return 0;
    try {
        return std::stoi(e.where().substr(prefix.size()));
    } catch (const std::exception&) {
        return 0;
    }
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      m_session(std::make_unique<CorpusSession>()),
      m_browser(new CorpusBrowser),
      m_queryBar(new QueryBar),
      m_results(new ResultsPanel),
      m_signal(new SignalView),
      m_face(new FaceView),
      m_faceDock(new QDockWidget(tr("Face"), this)),
      m_job(new BackgroundJob(this)),
      m_history(new EditHistoryPanel(m_session.get(), this)),
      m_review(new ReviewPanel(m_session.get(), this)),
      m_notes(new BundleNotesPanel(m_session.get(), qEnvironmentVariable("USER"), this)),
      m_compare(new ComparePanel),
      m_compareDock(new QDockWidget(tr("Compare"), this)),
      m_visemes(new VisemeLibraryDialog(this)),
      m_coverage(new CoverageChart(this)),
      m_progress(new QProgressBar),
      m_cancel(new QPushButton(tr("Cancel"))),
      m_status(new QLabel) {
    setWindowTitle(tr("prosodb studio"));
    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(m_results);
    right->addWidget(m_signal);
    right->setStretchFactor(0, 1);
    right->setStretchFactor(1, 3);
    right->setSizes({220, 700});
    auto* main = new QSplitter(Qt::Horizontal);
    main->addWidget(m_browser);
    main->addWidget(right);
    main->setStretchFactor(1, 1);
    main->setSizes({280, 1320});
    auto* central = new QWidget;
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_queryBar);
    layout->addWidget(main, 1);
    setCentralWidget(central);
    m_compareDock->setObjectName(QStringLiteral("compare"));
    m_compareDock->setWidget(m_compare);
    addDockWidget(Qt::BottomDockWidgetArea, m_compareDock);
    m_compareDock->hide();

    statusBar()->addWidget(m_status, 1);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancel);
    m_progress->setVisible(false);
    m_progress->setMaximumWidth(240);
    m_cancel->setVisible(false);
    m_faceDock->setObjectName(QStringLiteral("faceDock"));
    m_faceDock->setWidget(m_face);
    addDockWidget(Qt::RightDockWidgetArea, m_faceDock);
    m_faceDock->hide();
    m_face->follow(m_signal->axis());
    addDockWidget(Qt::RightDockWidgetArea, m_notes);
    m_notes->hide();
    buildMenus();
    buildEditing();
    followSession();

    connect(m_queryBar, &QueryBar::queryRequested, this, &MainWindow::runQuery);
    connect(m_results, &ResultsPanel::rowActivated, this, &MainWindow::openHit);
    connect(m_browser, &CorpusBrowser::bundleActivated, this, &MainWindow::openBundle);
    connect(m_notes, &BundleNotesPanel::workChanged, this, [this](schema::RowId bundleId) {
        if (m_session->isOpen()) m_browser->updateWork(*m_session->corpus(), bundleId);
    });
    connect(m_signal->axis(), &TimeAxis::selectionChanged, this, [this] {
        const auto selection = m_signal->axis()->selection();
        m_notes->setPosition(selection ? std::optional(selection->start) : std::nullopt);
    });
    connect(m_job, &BackgroundJob::progress, this, &MainWindow::jobProgress);
    connect(m_job, &BackgroundJob::finished, this, &MainWindow::jobFinished);
    connect(m_cancel, &QPushButton::clicked, m_job, &BackgroundJob::cancel);
    m_status->setText(tr("Open a corpus (File > Open corpus…)."));
}

// Spectrogram tiles still queued are dropped and running ones finished while the layers and
// the application they report to still exist. The session goes with the members, before the
// child widgets; those that keep it hold a QPointer.
MainWindow::~MainWindow() {
    QThreadPool::globalInstance()->clear();
    QThreadPool::globalInstance()->waitForDone();
}

bool MainWindow::hasCorpus() const {
    return m_session->isOpen();
}

void MainWindow::clearShown() {
    m_signal->clear();
    m_face->clear();
    m_results->setResults({});
}

// What is shown came from the corpus being closed; the panels that read by path read the new
// file (each on its own connection), the editor and the history look the corpus up as they go.
void MainWindow::followSession() {
    connect(m_session.get(), &CorpusSession::aboutToClose, this, &MainWindow::clearShown);
    m_signal->editor()->setSession(m_session.get(), qEnvironmentVariable("USER"));
    m_compare->followSession(*m_session);
    m_visemes->followSession(*m_session);
    m_coverage->followSession(*m_session);
}

void MainWindow::chooseCorpus() {
    const QString file =
        QFileDialog::getOpenFileName(this, tr("Open corpus"), QString(), tr("Corpora (*.prosodb)"));
    if (!file.isEmpty()) openCorpus(file.toStdString());
}

bool MainWindow::openCorpus(const std::filesystem::path& file, bool interactive) {
    QElapsedTimer timer;
    timer.start();
    const bool replacing = m_session->isOpen();
    try {
        m_session->open(file);
    } catch (const schema::Error& e) {
        m_error = QString::fromStdString(e.where() + ": " + e.message());
        if (interactive) QMessageBox::critical(this, tr("Cannot open corpus"), m_error);
        return false;
    }
    // A replaced corpus's bundle and rows went on aboutToClose; the first corpus starts from
    // views cleared the same way (the results table sizes its columns to the headers).
    if (!replacing) clearShown();
    db::Corpus& corpus = *m_session->corpus();
    m_browser->load(corpus);
    updateVocabulary();
    // Shown for corpora with motion capture; the View menu toggles it.
    m_faceDock->setVisible(!corpus.takes().list().empty());
    for (QAction* a : m_jobActions) a->setEnabled(!m_job->running());
    setWindowTitle(tr("%1 — prosodb studio").arg(QString::fromStdString(file.filename().string())));
    m_openMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    m_status->setText(tr("%1: %2 bundles, opened in %3 ms")
                          .arg(QString::fromStdString(file.string()))
                          .arg(static_cast<qulonglong>(m_browser->model()->bundleCount()))
                          .arg(m_openMs, 0, 'f', 1));
    return true;
}

void MainWindow::updateVocabulary() {
    QStringList words{QStringLiteral("Start"), QStringLiteral("Medial"), QStringLiteral("End"),
                      QStringLiteral("Num")};
    const schema::HierarchyDef def = m_session->corpus()->hierarchy().definitions();
    for (const schema::LevelDef& level : def.levels) {
        for (const schema::AttributeDef& a : level.attributes) {
            words << QString::fromStdString(a.name);
            for (const schema::LabelGroup& g : a.labelGroups)
                words << QString::fromStdString(g.name);
        }
    }
    for (const schema::LabelGroup& g : def.labelGroups) words << QString::fromStdString(g.name);
    m_queryBar->setVocabulary(words);
}

int MainWindow::runQuery(const QString& eql) {
    db::eql::QueryEngine* engine = m_session->engine();
    if (!engine) {
        m_queryBar->showError(tr("no corpus is open"), 0);
        return -1;
    }
    if (m_queryBar->text() != eql) m_queryBar->setText(eql);
    QElapsedTimer timer;
    timer.start();
    db::eql::ResultList rows;
    try {
        rows = engine->query(eql.toStdString());
    } catch (const schema::Error& e) {
        const QString message = QString::fromStdString(e.message());
        m_queryBar->showError(message.section(u'\n', 0, 0), errorCharacter(e));
        m_status->setText(tr("Query failed: %1").arg(QString::fromStdString(e.where())));
        return -1;
    }
    m_engineMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    m_queryBar->clearError();
    const int count = static_cast<int>(rows.size());
    m_results->setResults(std::move(rows), m_engineMs, eql);
    m_queryMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    m_status->setText(tr("%n hit(s)", nullptr, count));
    return count;
}

bool MainWindow::openBundle(schema::RowId bundleId) {
    if (!m_session->isOpen()) return false;
    db::Corpus& corpus = *m_session->corpus();
    try {
        m_signal->setBundle(loadBundle(corpus, bundleId));
        m_face->setBundle(corpus, bundleId);
    } catch (const schema::Error& e) {
        m_error = QString::fromStdString(e.where() + ": " + e.message());
        m_status->setText(m_error);
        return false;
    }
    m_browser->select(bundleId);
    m_notes->setBundle(bundleId);
    if (!m_signal->bundle()->mediaWarning.empty()) {
        m_status->setText(QString::fromStdString(m_signal->bundle()->mediaWarning));
    }
    return true;
}

bool MainWindow::openBundleByName(const QString& name) {
    if (!m_session->isOpen()) return false;
    const QString session = name.contains(u'/') ? name.section(u'/', 0, 0) : QString();
    const QString bundle = name.section(u'/', -1);
    for (const schema::Bundle& b : m_session->corpus()->sessions().bundles()) {
        if (QString::fromStdString(b.name) == bundle &&
            (session.isEmpty() || QString::fromStdString(b.sessionName) == session)) {
            return openBundle(b.id);
        }
    }
    m_error = tr("no bundle %1 in the corpus").arg(name);
    return false;
}

bool MainWindow::openHit(const db::eql::ResultRow& row) {
    if (row.missing) return false;
    if (!m_signal->bundle() || m_signal->bundle()->bundle.id != row.bundleId) {
        if (!openBundle(row.bundleId)) return false;
    }
    if (row.startMs) {
        const double start = *row.startMs / 1000.0;
        const double end = row.endMs && *row.endMs > 0 ? *row.endMs / 1000.0 : start;
        m_signal->showSpan(start, end);
    }
    m_signal->setFocus();
    return true;
}

void MainWindow::showImportDialog(ImportKind kind) {
    auto* dialog = new ImportDialog(kind, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] { startImport(dialog->request()); });
    dialog->open();
}

void MainWindow::showSegmentDialog() {
    auto* dialog = new SegmentDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] { startSegment(dialog->request()); });
    dialog->open();
}

void MainWindow::showAnalyseDialog() {
    auto* dialog = new AnalyseDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] { startAnalysis(dialog->options()); });
    dialog->open();
}

void MainWindow::showFitDialog(bool align, bool fit) {
    if (!m_session->isOpen()) return;
    auto* dialog = new FitDialog(*m_session->corpus(), align, fit, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] { startFit(dialog->request()); });
    dialog->open();
}

bool MainWindow::startAnalysis(const pipeline::AnalyseOptions& options) {
    return startJob(tr("F0, intensity and formants"), [options](db::Corpus& corpus,
                                                                const JobProgress& progress,
                                                                const std::atomic<bool>&) {
        const pipeline::AnalyseReport report = pipeline::analyseCorpus(corpus, options, progress);
        return tr("analysed %1 bundles: %2 tracks written, %3 already up to date")
            .arg(report.bundles)
            .arg(report.written)
            .arg(report.unchanged);
    });
}

bool MainWindow::startImport(const ImportRequest& request) {
    return startJob(
        importTitle(request.kind),
        [request](db::Corpus& corpus, const JobProgress& progress, const std::atomic<bool>&) {
            return runImport(corpus, request, progress);
        });
}

bool MainWindow::startFit(const FitRequest& request) {
    const QString title = request.fit ? tr("Fit takes") : tr("Align takes");
    return startJob(title, [request](db::Corpus& corpus, const JobProgress& progress,
                                     const std::atomic<bool>&) {
        return runFitRequest(corpus, request, progress);
    });
}

bool MainWindow::startSegment(const SegmentRequest& request) {
    return startJob(tr("Segment"), [request](db::Corpus& corpus, const JobProgress& progress,
                                             const std::atomic<bool>& cancel) {
        return runSegmentRequest(corpus, request, progress, cancel);
    });
}

bool MainWindow::openBoundary(const db::ReviewBoundary& boundary) {
    if (!m_signal->bundle() || m_signal->bundle()->bundle.id != boundary.bundleId) {
        if (!openBundle(boundary.bundleId)) return false;
    }
    const double at = ReviewPanel::seconds(boundary);
    constexpr double kAround = 0.5;  // Seconds either side, as a query hit's span is shown.
    const double duration = m_signal->axis()->duration();
    m_signal->showSpan(std::max(0.0, at - kAround), std::min(duration, at + kAround));
    m_signal->axis()->setCursor(at);
    BoundaryEditor* editor = m_signal->editor();
    const QString level = QString::fromStdString(boundary.level);
    editor->setCurrentLevel(level);
    // Within a sample: the boundary itself, not a neighbour.
    editor->preselect(editor->nearest(level, at, 1.5 / boundary.sampleRate));
    m_status->setText(tr("%1/%2 %3 boundary of %4 at %5 s, confidence %6")
                          .arg(QString::fromStdString(boundary.session),
                               QString::fromStdString(boundary.bundle), level,
                               QString::fromStdString(boundary.label))
                          .arg(at, 0, 'f', 3)
                          .arg(boundary.confidence, 0, 'f', 3));
    m_signal->setFocus();
    return true;
}

bool MainWindow::startJob(const QString& title, CorpusWork work) {
    if (!m_session->isOpen()) return false;
    // The job opens its own connection to the file: it runs on after the session replaces or
    // closes its corpus, and reloadAfterJob then reads whichever corpus is open.
    const std::filesystem::path file = m_session->path();
    const bool started =
        m_job->start(title, [file, work = std::move(work)](const JobProgress& progress,
                                                           const std::atomic<bool>& cancel) {
            db::Corpus corpus = db::Corpus::open(file);
            return work(corpus, progress, cancel);
        });
    if (!started) {
        m_status->setText(tr("%1 is still running").arg(m_job->title()));
        return false;
    }
    for (QAction* a : m_jobActions) a->setEnabled(false);
    m_jobOk = false;
    m_jobMessage.clear();
    m_progress->setRange(0, 0);
    m_progress->setVisible(true);
    m_cancel->setVisible(true);
    m_status->setText(tr("%1…").arg(title));
    return true;
}

void MainWindow::jobProgress(int done, int total, const QString& what) {
    m_progress->setRange(0, total);
    m_progress->setValue(done);
    m_status->setText(tr("%1: %2 (%3 of %4)").arg(m_job->title(), what).arg(done).arg(total));
}

void MainWindow::jobFinished(bool ok, const QString& message, bool cancelled) {
    m_progress->setVisible(false);
    m_cancel->setVisible(false);
    for (QAction* a : m_jobActions) a->setEnabled(m_session->isOpen());
    m_jobOk = ok;
    m_jobMessage = message;
    m_status->setText(message.section(u'\n', 0, 0));
    // A cancelled job may have written part of its work (Segment keeps the bundles done).
    if (ok || cancelled) reloadAfterJob();
    if (ok && message.contains(u'\n')) {
        auto* box = new QMessageBox(QMessageBox::Information, m_job->title(),
                                    message.section(u'\n', 0, 0), QMessageBox::Ok, this);
        box->setDetailedText(message.section(u'\n', 1));
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
    }
    if (!ok && !cancelled) {
        // Not exec(): the window, its tests and the next job do not wait for the dialog.
        auto* box = new QMessageBox(QMessageBox::Warning, tr("%1 failed").arg(m_job->title()),
                                    message, QMessageBox::Ok, this);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
    }
}

// New bundles, sessions, levels and tracks show once the browser, the query engine and the
// shown bundle are read again.
void MainWindow::reloadAfterJob() {
    if (!m_session->isOpen()) return;
    try {
        m_session->reopenEngine();
    } catch (const schema::Error& e) {
        m_status->setText(QString::fromStdString(e.where() + ": " + e.message()));
    }
    const schema::RowId shown = m_signal->bundle() ? m_signal->bundle()->bundle.id : 0;
    m_browser->load(*m_session->corpus());
    updateVocabulary();
    m_review->refreshBundles();
    if (shown) openBundle(shown);
}

QString MainWindow::statusText() const {
    return m_status->text();
}

}  // namespace prosodb::studio
