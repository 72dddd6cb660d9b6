// app/studio/studio_options.cpp: QCommandLineParser over the studio's options.
#include "app/studio/studio_options.h"

#include <QCommandLineParser>
#include <QRegularExpression>

#include "schema/version.h"

namespace prosodb::studio {

QStringList screenshotViews() {
    return {QStringLiteral("main"),    QStringLiteral("signal"),  QStringLiteral("results"),
            QStringLiteral("browser"), QStringLiteral("compare"), QStringLiteral("review"),
            QStringLiteral("vowels")};
}

std::optional<StudioOptions> parseStudioOptions(const QStringList& arguments, QString* error) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("prosodb studio: browse, query, look at and listen to a corpus"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("corpus"),
                                 QStringLiteral("The corpus file (*.prosodb) to open."));
    const QCommandLineOption screenshot(
        QStringLiteral("screenshot"),
        QStringLiteral("Render the window to FILE.png offscreen and exit."),
        QStringLiteral("FILE.png"));
    const QCommandLineOption size(
        QStringLiteral("size"), QStringLiteral("Window size for --screenshot (default 1600x1000)."),
        QStringLiteral("WxH"));
    const QCommandLineOption query(QStringLiteral("query"),
                                   QStringLiteral("Run this EQL query first."),
                                   QStringLiteral("EQL"));
    const QCommandLineOption open(
        QStringLiteral("open"),
        QStringLiteral(
            "Open this bundle (session/bundle or name); with --query, the first hit's otherwise."),
        QStringLiteral("BUNDLE"));
    const QCommandLineOption view(
        QStringLiteral("view"),
        QStringLiteral("What --screenshot renders: main, signal, results, browser, compare, "
                       "review (the window with the Review dock and its least confident "
                       "boundary, of --open's bundle if given, chosen) or vowels (the Vowel "
                       "space window)."),
        QStringLiteral("NAME"));
    const QCommandLineOption timings(
        QStringLiteral("timings"),
        QStringLiteral("Print the corpus open and query times (ms) to stderr."));
    const QCommandLineOption curves(
        QStringLiteral("curves"),
        QStringLiteral("Curves the signal view draws, comma-separated patterns over its "
                       "tracks: f0, intensity, param:*, *.lip_aperture ..."),
        QStringLiteral("PATTERNS"));
    const QCommandLineOption compare(
        QStringLiteral("compare"),
        QStringLiteral("Compare the hits of this EQL query with those of the other --compare "
                       "queries in the compare view (give two or more)."),
        QStringLiteral("EQL"));
    const QCommandLineOption compareLabel(
        QStringLiteral("compare-label"),
        QStringLiteral("A name for each --compare group, in their order (default: the query)."),
        QStringLiteral("NAME"));
    const QCommandLineOption vowels(
        QStringLiteral("vowels"),
        QStringLiteral("Show the Vowel space window (Analyse › Vowel space…) with the hits of "
                       "this EQL query, and of any other --vowels queries, drawn."),
        QStringLiteral("EQL"));
    const QCommandLineOption vowelsBy(
        QStringLiteral("vowels-by"),
        QStringLiteral("How --vowels groups its tokens: phoneme (default), phoneme+stress, "
                       "condition or speaker."),
        QStringLiteral("NAME"));
    parser.addOptions({screenshot, size, query, open, view, timings, curves, compare, compareLabel,
                       vowels, vowelsBy});
    if (!parser.parse(arguments)) {
        *error = parser.errorText();
        return std::nullopt;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        // Parsed before the QApplication exists, the parser cannot name the program itself; the
        // man page (help2man) takes its synopsis from this line.
        *error = parser.helpText().replace(QStringLiteral("<executable_name>"),
                                           QStringLiteral("prosodb-studio"));
        return std::nullopt;
    }
    if (parser.isSet(QStringLiteral("version"))) {
        *error = QString::fromLatin1(schema::projectVersion());
        return std::nullopt;
    }
    StudioOptions o;
    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1) {
        *error = QStringLiteral("one corpus at most, got %1 arguments").arg(positional.size());
        return std::nullopt;
    }
    if (!positional.isEmpty()) o.corpus = positional.front();
    o.screenshot = parser.value(screenshot);
    o.query = parser.value(query);
    o.open = parser.value(open);
    o.timings = parser.isSet(timings);
    o.compare = parser.values(compare);
    o.compareLabels = parser.values(compareLabel);
    o.vowels = parser.values(vowels);
    if (parser.isSet(vowelsBy)) {
        o.vowelsBy = parser.value(vowelsBy);
        const QStringList groupings{QStringLiteral("phoneme"), QStringLiteral("phoneme+stress"),
                                    QStringLiteral("condition"), QStringLiteral("speaker")};
        if (!groupings.contains(o.vowelsBy)) {
            *error = QStringLiteral("--vowels-by %1: expected one of %2")
                         .arg(o.vowelsBy, groupings.join(QStringLiteral(", ")));
            return std::nullopt;
        }
        if (o.vowels.isEmpty()) {
            *error = QStringLiteral("--vowels-by needs --vowels");
            return std::nullopt;
        }
    }
    if (parser.isSet(curves))
        o.curves = parser.value(curves).split(QLatin1Char(','), Qt::SkipEmptyParts);
    if (parser.isSet(size)) {
        static const QRegularExpression kSize(QStringLiteral("^(\\d{3,5})x(\\d{3,5})$"));
        const QRegularExpressionMatch m = kSize.match(parser.value(size));
        const int w = m.hasMatch() ? m.captured(1).toInt() : 0;
        const int h = m.hasMatch() ? m.captured(2).toInt() : 0;
        if (w < 100 || h < 100 || w > 10000 || h > 10000) {
            *error = QStringLiteral("--size %1: expected WxH, each 100 to 10000 pixels")
                         .arg(parser.value(size));
            return std::nullopt;
        }
        o.size = QSize(w, h);
    }
    if (parser.isSet(view)) {
        o.view = parser.value(view);
        if (!screenshotViews().contains(o.view)) {
            *error = QStringLiteral("--view %1: expected one of %2")
                         .arg(o.view, screenshotViews().join(QStringLiteral(", ")));
            return std::nullopt;
        }
    }
    if ((parser.isSet(size) || parser.isSet(view)) && o.screenshot.isEmpty()) {
        *error = QStringLiteral("--size and --view need --screenshot");
        return std::nullopt;
    }
    if ((!o.query.isEmpty() || !o.open.isEmpty() || !o.compare.isEmpty() || !o.vowels.isEmpty()) &&
        o.corpus.isEmpty()) {
        *error = QStringLiteral("--query, --open, --compare and --vowels need a corpus");
        return std::nullopt;
    }
    if (o.compare.size() == 1) {
        *error = QStringLiteral("--compare needs two or more queries, got one");
        return std::nullopt;
    }
    if (!o.compareLabels.isEmpty() && o.compareLabels.size() != o.compare.size()) {
        *error = QStringLiteral("%1 --compare-label for %2 --compare queries")
                     .arg(o.compareLabels.size())
                     .arg(o.compare.size());
        return std::nullopt;
    }
    return o;
}

}  // namespace prosodb::studio
