// app/charts/gui_application.cpp: an offscreen QApplication on demand.
#include "app/charts/gui_application.h"

#include <QApplication>
#include <cerrno>
#include <cstdlib>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "schema/error.h"

namespace prosodb::charts {

struct GuiApplicationScope::Impl {
    // QApplication keeps references to argc and argv for its whole life.
    int argc = 1;
    char name[8] = "prosodb";
    char platformFlag[10] = "-platform";
    char platform[11] = "offscreen";
    char* argv[4] = {name, nullptr, nullptr, nullptr};
    std::unique_ptr<QApplication> app;
};

GuiApplicationScope::GuiApplicationScope() {
    if (QCoreApplication* existing = QCoreApplication::instance()) {
        if (!qobject_cast<QApplication*>(existing))
            throw schema::Error(
                schema::ErrorKind::kUnsupported, "charts",
                "the program runs a Qt application without widgets, which cannot draw charts");
        return;
    }
    prepareQtEnvironment();
    m_impl = std::make_unique<Impl>();
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        m_impl->argv[1] = m_impl->platformFlag;
        m_impl->argv[2] = m_impl->platform;
        m_impl->argc = 3;
    }
    m_impl->app = std::make_unique<QApplication>(m_impl->argc, m_impl->argv);
}

GuiApplicationScope::~GuiApplicationScope() = default;

void prepareQtEnvironment() {
    if (const char* dir = std::getenv("XDG_RUNTIME_DIR"); dir && *dir) return;
    const std::string dir = "/tmp/runtime-" + std::to_string(getuid());
    struct stat info {};
    if (mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) return;
    // Qt refuses (and warns about) a folder that is not the user's own with mode 0700; so do we.
    if (stat(dir.c_str(), &info) != 0 || info.st_uid != getuid() || (info.st_mode & 0777) != 0700)
        return;
    setenv("XDG_RUNTIME_DIR", dir.c_str(), 0);
}

}  // namespace prosodb::charts
