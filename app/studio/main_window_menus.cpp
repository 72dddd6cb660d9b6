// app/studio/main_window_menus.cpp: the main window's menus and the editing wiring (undo,
// snapping, the history and review docks).
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenuBar>
#include <QSettings>
#include <algorithm>
#include <cstring>

#include "app/pipeline/import_festival.h"
#include "app/studio/dialogs/import_dialog.h"
#include "app/studio/dialogs/spectrogram_dialog.h"
#include "app/studio/dialogs/viseme_library_dialog.h"
#include "app/studio/main_window.h"
#include "app/studio/models/corpus_session.h"
#include "app/studio/models/result_table_model.h"
#include "app/studio/panels/bundle_notes_panel.h"
#include "app/studio/panels/coverage_chart.h"
#include "app/studio/panels/edit_history_panel.h"
#include "app/studio/panels/results_panel.h"
#include "app/studio/panels/review_panel.h"
#include "app/studio/panels/vowel_space_panel.h"
#include "app/studio/views/boundary_editor.h"
#include "app/studio/views/layers/spectrogram_layer.h"
#include "app/studio/views/signal_view.h"
#include "db/eql/query_engine.h"

namespace prosodb::studio {

void MainWindow::buildMenus() {
    // Job actions have object names, so that tests find them.
    const auto jobAction = [this](QMenu* menu, const QString& text, const char* name, auto slot) {
        QAction* action = menu->addAction(text, this, slot);
        action->setObjectName(QLatin1String(name));
        action->setEnabled(false);
        m_jobActions << action;
        return action;
    };
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open corpus…"), QKeySequence::Open, this, &MainWindow::chooseCorpus);
    QMenu* import = file->addMenu(tr("&Import"));
    jobAction(import, tr("&Audio files…"), "importAudio",
              [this] { showImportDialog(ImportKind::kAudio); });
    jobAction(import, tr("&emuDB…"), "importEmuDb",
              [this] { showImportDialog(ImportKind::kEmuDb); });
    jobAction(import, tr("&TextGrids…"), "importTextGrid",
              [this] { showImportDialog(ImportKind::kTextGrid); });
    jobAction(import, tr("&Motion capture (C3D, TRC)…"), "importMocap",
              [this] { showImportDialog(ImportKind::kMocap); });
    QAction* festival = jobAction(import, tr("&Festival speech from text…"), "importFestival",
                                  [this] { showImportDialog(ImportKind::kFestival); });
    // Segmenting reads the prompts with Festival too, whichever aligner times them.
    QAction* segment =
        jobAction(file, tr("&Segment from prompts…"), "segment", [this] { showSegmentDialog(); });
    if (!pipeline::findFestival()) {
        festival->setToolTip(tr("Festival is not installed"));
        segment->setToolTip(tr("Festival is not installed"));
        m_jobActions.removeOne(festival);
        m_jobActions.removeOne(segment);
    }
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, qApp, &QApplication::closeAllWindows);
    QMenu* analyse = menuBar()->addMenu(tr("&Analyse"));
    jobAction(analyse, tr("F0, intensity and &formants…"), "analyse",
              [this] { showAnalyseDialog(); });
    analyse->addSeparator();
    // A window of its own, found by its object name (tests, the screenshot).
    auto* vowels = new VowelSpacePanel(this);
    vowels->setObjectName(QStringLiteral("vowelSpace"));
    vowels->followSession(*m_session);
    analyse->addAction(tr("Vowel &space…"), vowels, [vowels] {
        vowels->show();
        vowels->raise();
    });
    analyse->addAction(tr("&Viseme library…"), m_visemes, &QWidget::show);
    analyse->addAction(tr("Phoneme &coverage…"), m_coverage, &QWidget::show);
    QMenu* fit = menuBar()->addMenu(tr("F&it"));
    jobAction(fit, tr("&Align takes on the head…"), "alignTakes",
              [this] { showFitDialog(true, false); });
    jobAction(fit, tr("&Fit the rig to takes…"), "fitTakes",
              [this] { showFitDialog(false, true); });
    QMenu* view = menuBar()->addMenu(tr("&View"));
    {
        // Kept between sessions, as Praat keeps its editor's settings.
        QSettings store(kSettingsOrganisation, kSettingsApplication);
        m_signal->setSpectrogramSettings(loadSpectrogramSettings(store));
        m_signal->setShowFormants(
            store.value(QStringLiteral("spectrogram/showFormants"), true).toBool());
        m_signal->setShowPitchOnSpectrogram(
            store.value(QStringLiteral("spectrogram/showPitch"), false).toBool());
    }
    view->addAction(tr("&Spectrogram settings…"), this, [this] {
        auto* dialog = new SpectrogramDialog(m_signal->spectrogramSettings(), this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        connect(dialog, &QDialog::accepted, this, [this, dialog] {
            m_signal->setSpectrogramSettings(dialog->settings());
            QSettings store(kSettingsOrganisation, kSettingsApplication);
            saveSpectrogramSettings(store, dialog->settings());
        });
        dialog->open();
    });
    QAction* formants = view->addAction(tr("Show &formants"));
    formants->setCheckable(true);
    formants->setChecked(m_signal->showFormants());
    connect(formants, &QAction::toggled, this, [this](bool on) {
        m_signal->setShowFormants(on);
        QSettings(kSettingsOrganisation, kSettingsApplication)
            .setValue(QStringLiteral("spectrogram/showFormants"), on);
    });
    QAction* pitch = view->addAction(tr("Show &pitch on spectrogram"));
    pitch->setCheckable(true);
    pitch->setChecked(m_signal->showPitchOnSpectrogram());
    connect(pitch, &QAction::toggled, this, [this](bool on) {
        m_signal->setShowPitchOnSpectrogram(on);
        QSettings(kSettingsOrganisation, kSettingsApplication)
            .setValue(QStringLiteral("spectrogram/showPitch"), on);
    });
    view->addSeparator();
    view->addAction(tr("&Curves…"), this, [this] {
        QStringList current;
        for (const std::string& p : m_signal->curvePatterns()) current << QString::fromStdString(p);
        bool ok = false;
        const QString text =
            QInputDialog::getText(this, tr("Curves"),
                                  tr("Tracks to draw, comma-separated (f0, intensity, param:*, "
                                     "*.lip_aperture, marker…):"),
                                  QLineEdit::Normal, current.join(QStringLiteral(", ")), &ok);
        if (!ok) return;
        std::vector<std::string> patterns;
        for (const QString& p : text.split(QLatin1Char(','), Qt::SkipEmptyParts))
            patterns.push_back(p.trimmed().toStdString());
        m_signal->setCurvePatterns(std::move(patterns));
    });
    m_faceDock->toggleViewAction()->setText(tr("&Face view"));
    view->addAction(m_faceDock->toggleViewAction());
    m_notes->toggleViewAction()->setText(tr("&Bundle notes (annotator, status, comments)"));
    view->addAction(m_notes->toggleViewAction());
    QAction* compare = m_compareDock->toggleViewAction();
    compare->setText(tr("Co&mpare view"));
    compare->setShortcut(QKeySequence(tr("Ctrl+Shift+C")));
    view->addAction(compare);
    view->addSeparator();
    view->addAction(
            tr("Signal view keys: w/s zoom, a/d scroll, e selection, q all, Space/c/f play"))
        ->setEnabled(false);
}

void MainWindow::buildEditing() {
    BoundaryEditor* editor = m_signal->editor();
    QMenu* edit = new QMenu(tr("&Edit"), this);
    menuBar()->insertMenu(menuBar()->actions().value(1), edit);
    edit->addAction(tr("&Undo"), QKeySequence::Undo, editor, &BoundaryEditor::undo);
    edit->addAction(tr("&Redo"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), editor,
                    &BoundaryEditor::redo);
    edit->addSeparator();
    QAction* zero = edit->addAction(tr("Snap drags to &zero crossings"));
    zero->setCheckable(true);
    connect(zero, &QAction::toggled, editor, &BoundaryEditor::setSnapToZeroCrossings);
    QAction* levels = edit->addAction(tr("Snap drags to the &levels above and below"));
    levels->setCheckable(true);
    connect(levels, &QAction::toggled, editor, &BoundaryEditor::setSnapToLevels);
    edit->addSeparator();
    QAction* history = m_history->toggleViewAction();
    history->setText(tr("Edit &history"));
    edit->addAction(history);
    QAction* review = m_review->toggleViewAction();
    review->setText(tr("&Review least confident boundaries"));
    edit->addAction(review);
    edit->addAction(tr("Keys: drag or ←/→ (Shift: 1 ms) a boundary, x/t/b snap, Enter add, "
                       "Backspace delete, F2 label"))
        ->setEnabled(false);
    addDockWidget(Qt::RightDockWidgetArea, m_history);
    m_history->hide();
    addDockWidget(Qt::RightDockWidgetArea, m_review);
    m_review->hide();
    connect(m_review, &ReviewPanel::boundaryChosen, this, &MainWindow::openBoundary);

    connect(editor, &BoundaryEditor::refused, this,
            [this](const QString& message) { m_status->setText(tr("Refused: %1").arg(message)); });
    connect(editor, &BoundaryEditor::edited, this,
            [this](schema::RowId bundleId, const QString& what) {
                m_history->refresh();
                // A moved boundary loses its confidence (it was checked); an undo restores it.
                m_review->refresh();
                m_status->setText(what);
                followEditInResults(bundleId);
                // An undo can reach a bundle other than the one shown: show it.
                if (!m_signal->bundle() || m_signal->bundle()->bundle.id != bundleId)
                    openBundle(bundleId);
            });
}

namespace {

// `name` as an ECMAScript pattern matching exactly it (QueryOptions' patterns are searches).
std::string mainWindowExactPattern(const std::string& name) {
    std::string out = "^";
    for (const char c : name) {
        if (c != '\0' && std::strchr("^$\\.*+?()[]{}|", c)) out += '\\';
        out += c;
    }
    return out + "$";
}

}  // namespace

// The rows of the edited bundle are asked again with the shown query, restricted to that
// bundle, so that their times (and, after a split or merge, the hits) are the store's; the
// other rows are not re-read.
void MainWindow::followEditInResults(schema::RowId bundleId) {
    db::eql::QueryEngine* engine = m_session->engine();
    const QString eql = m_results->query();
    if (!engine || eql.isEmpty() || !m_results->model()->hasBundle(bundleId)) return;
    const auto& shown = m_results->model()->allRows();
    const auto row = std::find_if(shown.begin(), shown.end(),
                                  [&](const auto& r) { return r.bundleId == bundleId; });
    db::eql::QueryOptions options;
    options.sessionPattern = mainWindowExactPattern(row->session);
    options.bundlePattern = mainWindowExactPattern(row->bundle);
    db::eql::ResultList rows;
    try {
        rows = engine->query(eql.toStdString(), options);
    } catch (const schema::Error& e) {
        // The query ran before the edit; failing now is the corpus's change (a level removed
        // elsewhere): the rows stay as they were and the status says so.
        m_status->setText(tr("Results not updated: %1").arg(QString::fromStdString(e.message())));
        return;
    }
    std::erase_if(rows, [&](const auto& r) { return r.bundleId != bundleId; });
    m_results->updateBundle(bundleId, std::move(rows));
}

}  // namespace prosodb::studio
