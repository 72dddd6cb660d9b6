// app/studio/main_window.h: the studio's window: corpus browser, query bar, results table and
// signal view, and the background work started from its menus. It delegates each panel to
// its own class and holds only the open corpus and its query engine.
#pragma once

#include <QMainWindow>

#include <filesystem>
#include <memory>

#include "db/eql/result.h"
#include "schema/session.h"

class QDockWidget;
class QLabel;
class QProgressBar;
class QPushButton;

namespace prosodb::db {
class Corpus;
namespace eql {
class QueryEngine;
}
}  // namespace prosodb::db

namespace prosodb::studio {

class BackgroundJob;
class CorpusBrowser;
class FaceView;
class QueryBar;
class ResultsPanel;
class SignalView;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Opens a corpus, replacing the open one. false, with the reason in errorMessage() and a
    // dialog when `interactive`, when it cannot be opened.
    bool openCorpus(const std::filesystem::path& file, bool interactive = true);
    bool hasCorpus() const { return m_corpus != nullptr; }
    // Runs an EQL query and shows its rows; a bad query marks the query bar and returns -1.
    int runQuery(const QString& eql);
    // Shows a bundle in the signal view; false when the corpus has no such bundle.
    bool openBundle(schema::RowId bundleId);
    // "session/bundle" or a bundle name (the first of that name); false when there is none.
    bool openBundleByName(const QString& name);
    // Opens the hit's bundle and shows its segment selected.
    bool openHit(const db::eql::ResultRow& row);
    // Starts F0 and intensity analysis of every bundle in the background.
    bool startAnalysis();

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

private:
    void buildMenus();
    void chooseCorpus();
    void updateVocabulary();
    void jobProgress(int done, int total, const QString& what);
    void jobFinished(bool ok, const QString& message);

    std::unique_ptr<db::Corpus> m_corpus;
    std::unique_ptr<db::eql::QueryEngine> m_engine;
    CorpusBrowser* m_browser;
    QueryBar* m_queryBar;
    ResultsPanel* m_results;
    SignalView* m_signal;
    FaceView* m_face;
    QDockWidget* m_faceDock;
    BackgroundJob* m_job;
    QProgressBar* m_progress;
    QPushButton* m_cancel;
    QLabel* m_status;
    QString m_error;
    double m_openMs = -1;
    double m_queryMs = -1;
    double m_engineMs = -1;
};

}  // namespace prosodb::studio
