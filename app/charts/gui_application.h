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

}  // namespace prosodb::charts
