// app/studio/screenshot.h: setting the window up as the command line asks and rendering it
// (or one panel) to a PNG, for tests, documentation and bug reports.
#pragma once

#include <QString>

#include "app/studio/studio_options.h"

namespace prosodb::studio {

class MainWindow;

// Applies the options to the window: opens the corpus, runs the query, opens the bundle
// (--open, else the first hit, else the first bundle) with the hit's segment selected.
// false with `error` set when the corpus cannot be opened, the query fails or the bundle is
// unknown.
bool prepareWindow(MainWindow& window, const StudioOptions& options, QString* error);

// Resizes and shows the window, waits (up to 10 s) for the spectrogram tiles in view, and
// writes the chosen view to options.screenshot. false with `error` when the file cannot be written.
bool renderScreenshot(MainWindow& window, const StudioOptions& options, QString* error);

}  // namespace prosodb::studio
