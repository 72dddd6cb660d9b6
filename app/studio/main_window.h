// app/studio/main_window.h: the studio's window: corpus browser, query bar, results table and
// signal view, and the background work started from its menus. It delegates each panel to
// its own class and holds the corpus session, which owns the open corpus and its query engine.
#pragma once

#include <QMainWindow>
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>

#include "app/pipeline/analyse.h"
#include "app/studio/jobs/background_job.h"
#include "db/eql/result.h"
#include "db/hierarchy_store.h"
#include "schema/session.h"

class QAction;
class QDockWidget;
class QLabel;
class QProgressBar;
class QPushButton;

namespace prosodb::db {
class Corpus;
}

namespace prosodb::studio {

enum class ImportKind;
struct FitRequest;
struct ImportRequest;
struct SegmentRequest;
class ComparePanel;
class CorpusSession;
class CoverageChart;
class VisemeLibraryDialog;
class CorpusBrowser;
class FaceView;
class EditHistoryPanel;
class QueryBar;
class ResultsPanel;
class ReviewPanel;
class BundleNotesPanel;
class SignalView;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Opens a corpus, replacing the open one (through the session, which tells the panels
    // first). false, with the reason in errorMessage() and a dialog when `interactive`, when it
    // cannot be opened; the open corpus then stays.
    bool openCorpus(const std::filesystem::path& file, bool interactive = true);
    bool hasCorpus() const;
    // The owner of the open corpus; it lives as long as the window.
    CorpusSession* session() const { return m_session.get(); }
    // Runs an EQL query and shows its rows; a bad query marks the query bar and returns -1.
    int runQuery(const QString& eql);
    // Shows a bundle in the signal view; false when the corpus has no such bundle.
    bool openBundle(schema::RowId bundleId);
    // "session/bundle" or a bundle name (the first of that name); false when there is none.
    bool openBundleByName(const QString& name);
    // Opens the hit's bundle and shows its segment selected.
    bool openHit(const db::eql::ResultRow& row);
    // Background jobs (one at a time; false when one runs or no corpus is open). Each opens
    // its own connection to the corpus's file and writes in one transaction, so a failure or a
    // cancel leaves the corpus as it was, and opening another corpus meanwhile does not reach
    // it. When a job ends the browser, the query vocabulary and the shown bundle are read again
    // (from the corpus open then), and a failure is shown in a dialog (file, place, problem).
    // The menus' dialogs end in these.
    bool startAnalysis(const pipeline::AnalyseOptions& options = {});
    bool startImport(const ImportRequest& request);
    bool startFit(const FitRequest& request);
    // File › Segment…: bundle by bundle, each its own transaction (runSegmentRequest), so a
    // cancel keeps the bundles written and says how many; the views are read again after a
    // cancel too, and a summary of more than one line (failures, letter-to-sound words) is
    // shown in a dialog.
    bool startSegment(const SegmentRequest& request);
    // Opens the boundary's bundle (if not shown) with one second around it selected, so that
    // Space plays the view and c the second around it, and the boundary preselected in the
    // editor (arrow keys and drags move it). false when the bundle cannot be opened.
    bool openBoundary(const db::ReviewBoundary& boundary);
    // How the last job ended: its summary or error, and whether it succeeded.
    const QString& lastJobMessage() const { return m_jobMessage; }
    bool lastJobOk() const { return m_jobOk; }

    const QString& errorMessage() const { return m_error; }
    double lastOpenMs() const { return m_openMs; }
    // The last query: the engine alone, and with filling the table.
    double lastEngineMs() const { return m_engineMs; }
    double lastQueryMs() const { return m_queryMs; }

    CorpusBrowser* browser() const { return m_browser; }
    QueryBar* queryBar() const { return m_queryBar; }
    ResultsPanel* results() const { return m_results; }
    SignalView* signalView() const { return m_signal; }
    FaceView* faceView() const { return m_face; }
    QDockWidget* faceDock() const { return m_faceDock; }
    BackgroundJob* job() const { return m_job; }
    EditHistoryPanel* editHistory() const { return m_history; }
    // The least confident boundaries, in a dock (hidden until Edit > Review…).
    ReviewPanel* review() const { return m_review; }
    BundleNotesPanel* bundleNotes() const { return m_notes; }
    // The status bar's message (refused edits show here).
    QString statusText() const;
    // The compare view, in a dock (hidden until View > Compare view or a --compare screenshot).
    ComparePanel* comparePanel() const { return m_compare; }
    QDockWidget* compareDock() const { return m_compareDock; }
    // Analyse > Viseme library… and Analyse > Phoneme coverage…, windows of their own.
    VisemeLibraryDialog* visemeLibrary() const { return m_visemes; }
    CoverageChart* coverageChart() const { return m_coverage; }

private:
    using CorpusWork =
        std::function<QString(db::Corpus&, const JobProgress&, const std::atomic<bool>& cancel)>;

    void buildMenus();
    // The Edit menu and the editing wiring: undo/redo, snapping toggles, the history dock.
    void buildEditing();
    // Connects the panels to the session: what they drop when its corpus closes, what they
    // read when one opens.
    void followSession();
    // After an edit of bundleId: its rows in the results table, asked again (see the .cpp).
    void followEditInResults(schema::RowId bundleId);
    // Empties the signal view, the face view and the results table.
    void clearShown();
    void chooseCorpus();
    void updateVocabulary();
    void showImportDialog(ImportKind kind);
    void showAnalyseDialog();
    void showFitDialog(bool align, bool fit);
    void showSegmentDialog();
    bool startJob(const QString& title, CorpusWork work);
    void jobProgress(int done, int total, const QString& what);
    void jobFinished(bool ok, const QString& message, bool cancelled);
    void reloadAfterJob();

    // First, so that it exists before the panels that observe it are made.
    std::unique_ptr<CorpusSession> m_session;
    CorpusBrowser* m_browser;
    QueryBar* m_queryBar;
    ResultsPanel* m_results;
    SignalView* m_signal;
    FaceView* m_face;
    QDockWidget* m_faceDock;
    BackgroundJob* m_job;
    EditHistoryPanel* m_history;
    ReviewPanel* m_review;
    BundleNotesPanel* m_notes;
    ComparePanel* m_compare;
    QDockWidget* m_compareDock;
    VisemeLibraryDialog* m_visemes;
    CoverageChart* m_coverage;
    QProgressBar* m_progress;
    QPushButton* m_cancel;
    QLabel* m_status;
    QList<QAction*> m_jobActions;  // Disabled while a job runs.
    QString m_error;
    QString m_jobMessage;
    bool m_jobOk = false;
    double m_openMs = -1;
    double m_queryMs = -1;
    double m_engineMs = -1;
};

}  // namespace prosodb::studio
