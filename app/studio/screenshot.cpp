// app/studio/screenshot.cpp: the --screenshot path.
#include "app/studio/screenshot.h"

#include <QApplication>
#include <QDockWidget>
#include <QPixmap>
#include <map>

#include "app/studio/main_window.h"
#include "app/studio/panels/compare_panel.h"
#include "app/studio/panels/corpus_browser.h"
#include "app/studio/panels/query_bar.h"
#include "app/studio/panels/results_panel.h"
#include "app/studio/panels/review_panel.h"
#include "app/studio/panels/vowel_space_panel.h"
#include "app/studio/views/signal_view.h"
#include "db/corpus.h"

namespace prosodb::studio {

namespace {

// The Review dock shown beside the signal view, with its least confident boundary (of the
// --open bundle, when given) chosen.
bool prepareReview(MainWindow& window, const StudioOptions& options, QString* error) {
    ReviewPanel* review = window.review();
    review->show();
    if (!options.open.isEmpty()) {
        if (!window.openBundleByName(options.open)) {
            *error = window.errorMessage();
            return false;
        }
        review->setBundleFilter(window.signalView()->bundle()->bundle.id);
    }
    // The dock reads its rows once it is shown, which an offscreen window is not yet.
    review->refresh();
    if (!review->choose(0)) {
        *error = QStringLiteral("review: no boundary has a confidence (segment the corpus first)");
        return false;
    }
    return true;
}

VowelSpacePanel* vowelSpace(MainWindow& window) {
    return window.findChild<VowelSpacePanel*>(QStringLiteral("vowelSpace"));
}

// The Vowel space window with the --vowels queries drawn.
bool prepareVowels(MainWindow& window, const StudioOptions& options, QString* error) {
    VowelSpacePanel* panel = vowelSpace(window);
    VowelSpaceRequest request;
    request.queries = options.vowels;
    const std::map<QString, analysis::VowelGrouping> groupings{
        {QStringLiteral("phoneme"), analysis::VowelGrouping::kPhoneme},
        {QStringLiteral("phoneme+stress"), analysis::VowelGrouping::kPhonemeStress},
        {QStringLiteral("condition"), analysis::VowelGrouping::kCondition},
        {QStringLiteral("speaker"), analysis::VowelGrouping::kSpeaker}};
    request.options.grouping = groupings.at(options.vowelsBy);
    panel->setRequest(request);
    panel->show();
    if (!panel->run() || !panel->waitForResult(600000) || !panel->hasResult()) {
        *error = QStringLiteral("vowels: %1").arg(panel->statusText());
        return false;
    }
    return true;
}

}  // namespace

bool prepareWindow(MainWindow& window, const StudioOptions& options, QString* error) {
    if (!options.curves.isEmpty()) {
        std::vector<std::string> patterns;
        for (const QString& p : options.curves) patterns.push_back(p.trimmed().toStdString());
        window.signalView()->setCurvePatterns(std::move(patterns));
    }
    if (options.corpus.isEmpty()) return true;
    if (!window.openCorpus(options.corpus.toStdString(), false)) {
        *error = window.errorMessage();
        return false;
    }
    if (!options.compare.isEmpty()) {
        std::vector<analysis::ComparisonGroup> groups;
        for (qsizetype i = 0; i < options.compare.size(); ++i) {
            const QString label =
                i < options.compareLabels.size() ? options.compareLabels[i] : QString();
            groups.push_back({label.toStdString(), options.compare[i].toStdString()});
        }
        window.compareDock()->show();
        window.comparePanel()->setGroups(groups);
        // A comparison of a few hundred hits takes seconds; a screenshot waits for it.
        if (!window.comparePanel()->run() || !window.comparePanel()->waitForResult(600000) ||
            !window.comparePanel()->hasResult()) {
            *error = QStringLiteral("compare: %1").arg(window.comparePanel()->statusText());
            return false;
        }
    }
    if (!options.vowels.isEmpty() && !prepareVowels(window, options, error)) return false;
    if (options.view == QStringLiteral("review")) return prepareReview(window, options, error);
    if (!options.query.isEmpty() && window.runQuery(options.query) < 0) {
        *error = QStringLiteral("query: %1").arg(window.queryBar()->errorText());
        return false;
    }
    if (!options.open.isEmpty()) {
        if (!window.openBundleByName(options.open)) {
            *error = window.errorMessage();
            return false;
        }
        // The first hit in that bundle, if the query has one there.
        for (int r = 0; r < window.results()->visibleRows(); ++r) {
            const db::eql::ResultRow& row = window.results()->visibleRow(r);
            if (row.bundleId == window.signalView()->bundle()->bundle.id) {
                window.results()->activate(r);
                break;
            }
        }
        return true;
    }
    if (window.results()->visibleRows() > 0) {
        window.results()->activate(0);
    }
    return true;
}

bool renderScreenshot(MainWindow& window, const StudioOptions& options, QString* error) {
    // The compare view alone gets the whole size: its dock floats as a window of its own.
    if (options.view == QStringLiteral("compare")) {
        window.compareDock()->show();
        window.compareDock()->setFloating(true);
        window.compareDock()->resize(options.size);
    }
    window.resize(options.size);
    window.show();
    QApplication::processEvents();
    // Layout settles over a few passes; the tiles for the final widths are requested after it.
    for (int i = 0; i < 3; ++i) QApplication::processEvents();
    window.signalView()->waitForTiles(10000);
    QApplication::processEvents();
    QWidget* target = &window;
    if (options.view == QStringLiteral("signal")) target = window.signalView();
    if (options.view == QStringLiteral("results")) target = window.results();
    if (options.view == QStringLiteral("browser")) target = window.browser();
    if (options.view == QStringLiteral("compare")) target = window.comparePanel();
    if (options.view == QStringLiteral("vowels")) {
        // A window of its own: it gets the whole size.
        target = vowelSpace(window);
        target->resize(options.size);
        target->show();
        for (int i = 0; i < 3; ++i) QApplication::processEvents();
    }
    const QPixmap pixmap = target->grab();
    if (pixmap.isNull() || !pixmap.save(options.screenshot, "PNG")) {
        *error = QStringLiteral("%1: cannot be written").arg(options.screenshot);
        return false;
    }
    return true;
}

}  // namespace prosodb::studio
