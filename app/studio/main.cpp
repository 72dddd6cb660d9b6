// app/studio/main.cpp: prosodb-studio [CORPUS] [--screenshot FILE.png ...].
#include <QApplication>
#include <cstdio>

#include "app/charts/gui_application.h"
#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "app/studio/studio_options.h"

int main(int argc, char** argv) {
    using namespace prosodb::studio;
    QStringList arguments;
    for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
    QString error;
    const std::optional<StudioOptions> options = parseStudioOptions(arguments, &error);
    if (!options) {
        // --help and --version are answers, printed to stdout with success; anything else is bad
        // usage.
        const bool answer = arguments.contains(QStringLiteral("--help")) ||
                            arguments.contains(QStringLiteral("-h")) ||
                            arguments.contains(QStringLiteral("--version")) ||
                            arguments.contains(QStringLiteral("-v"));
        std::fprintf(answer ? stdout : stderr, "%s%s\n",
                     answer ? "" : "prosodb-studio: error: ", error.toLocal8Bit().constData());
        return answer ? 0 : 2;
    }
    // A screenshot needs no display.
    if (!options->screenshot.isEmpty() && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    prosodb::charts::prepareQtEnvironment();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("prosodb-studio"));
    MainWindow window;
    // A failed step is reported, and the screenshot still shows the window as it then is (a
    // query error marked in the bar), which is what a bug report needs; the exit code says 1.
    const bool prepared = prepareWindow(window, *options, &error);
    if (!prepared)
        std::fprintf(stderr, "prosodb-studio: error: %s\n", error.toLocal8Bit().constData());
    if (options->timings) {
        std::fprintf(stderr, "open %.1f ms, query %.1f ms (engine %.1f ms, table %.1f ms)\n",
                     window.lastOpenMs(), window.lastQueryMs(), window.lastEngineMs(),
                     window.lastQueryMs() - window.lastEngineMs());
    }
    if (!options->screenshot.isEmpty()) {
        if (!renderScreenshot(window, *options, &error)) {
            std::fprintf(stderr, "prosodb-studio: error: %s\n", error.toLocal8Bit().constData());
            return 1;
        }
        return prepared ? 0 : 1;
    }
    window.resize(options->size);
    window.show();
    return QApplication::exec();
}
