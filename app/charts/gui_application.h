// app/charts/gui_application.h: makes sure a QApplication exists while charts are drawn, so that a
// command-line program starts Qt only when it is asked to plot. Qt-free header.
#pragma once

#include <memory>

namespace prosodb::charts {

// While alive, a QApplication exists: the program's own if it has one, else one this scope
// creates and deletes when it ends. The created one uses the offscreen platform unless
// QT_QPA_PLATFORM says otherwise: a plot is drawn into a file and never needs a display, and a
// DISPLAY that cannot be reached must not abort the program. Create and end scopes on the main
// thread only; scopes nest. Throws schema::Error (kUnsupported) when the program runs a
// QCoreApplication or QGuiApplication, which cannot draw charts (they are widgets).
class GuiApplicationScope {
public:
    GuiApplicationScope();
    ~GuiApplicationScope();
    GuiApplicationScope(const GuiApplicationScope&) = delete;
    GuiApplicationScope& operator=(const GuiApplicationScope&) = delete;

    // Whether this scope created the application (and will delete it).
    bool ownsApplication() const { return m_impl != nullptr; }

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

// Call before a QApplication is made. When XDG_RUNTIME_DIR is unset (a root shell, a service, a
// CI job), points it at /tmp/runtime-<uid>, made with mode 0700 if need be: the folder Qt itself
// falls back to, but without the warning Qt prints on every start, which a user cannot act on.
// Leaves a set XDG_RUNTIME_DIR alone; when the folder cannot be made, leaves the variable unset
// (Qt then warns, as it would have).
void prepareQtEnvironment();

}  // namespace prosodb::charts
