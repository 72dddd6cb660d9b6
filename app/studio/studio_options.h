// app/studio/studio_options.h: the studio's command line.
#pragma once

#include <QSize>
#include <QString>
#include <QStringList>
#include <optional>

namespace prosodb::studio {

// prosodb-studio [CORPUS] [--curves PATTERNS] [--screenshot FILE.png [--size WxH] [--query EQL]
// [--open BUNDLE] [--view NAME]] [--compare EQL --compare EQL ... [--compare-label NAME ...]]
// [--vowels EQL ... [--vowels-by phoneme|phoneme+stress|condition|speaker]] [--timings]
struct StudioOptions {
    QString corpus;      // Empty: start without one.
    QString screenshot;  // Render to this PNG offscreen and exit.
    QSize size{1600, 1000};
    QString query;
    QString open;  // "session/bundle" or a bundle name; default with --query: the first hit.
    // main, signal, results, browser, compare, review (the main window with the Review dock
    // and its first boundary, of --open's bundle when given, chosen) or vowels (the Vowel space
    // window).
    QString view = QStringLiteral("main");
    bool timings = false;  // Print how long opening the corpus and the query took, to stderr.
    // The signal view's curves (curve_choice.h patterns, comma-separated on the command line);
    // empty: SignalView::kDefaultCurves.
    QStringList curves;
    // Two or more queries for the compare view, which then shows and runs them (the screenshot
    // waits for the result).
    QStringList compare;
    QStringList compareLabels;  // Empty, or one per --compare query.
    // Queries for the Vowel space window, which then shows and draws them grouped by vowelsBy
    // (the screenshot waits for the result).
    QStringList vowels;
    QString vowelsBy = QStringLiteral("phoneme");
};

// The view names --view takes.
QStringList screenshotViews();

// Parses arguments (argv[0] first). nullopt with `error` set to the text to print for --help
// (the usage) and --version (the project version, as prosodb --version prints it), and for bad
// usage: an unknown option, a size not of the form WxH with both in 100…10000, an unknown view, a
// single --compare, --compare-label not once per --compare, an unknown --vowels-by or one
// without --vowels, or --query/--open/--compare/--vowels/--view/--size without --screenshot or
// a corpus.
std::optional<StudioOptions> parseStudioOptions(const QStringList& arguments, QString* error);

}  // namespace prosodb::studio
