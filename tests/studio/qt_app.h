// tests/studio/qt_app.h: the one QApplication of the studio tests (offscreen) and the ae
// corpus they share. Header-only: the studio test program globs only *_test.cpp files.
#pragma once

#include <QApplication>
#include <QKeyEvent>
#include <QWidget>
#include <atomic>
#include <filesystem>
#include <memory>
#include <string>

#include "app/pipeline/analyse.h"
#include "app/pipeline/import_emudb.h"
#include "db/corpus.h"
#include "tests/support/temp_dir.h"

namespace prosodb::testing {

// The application, created by ensureQtApp and deleted by the test environment's tear-down
// (qt_environment_test.cpp): a QApplication destroyed by an exit handler would outlive the
// Qt globals its destructor reaches.
inline QApplication*& qtAppSlot() {
    static QApplication* app = nullptr;
    return app;
}

// Creates the QApplication on first use (QT_QPA_PLATFORM=offscreen unless set).
inline void ensureQtApp() {
    static int argc = 1;
    static char name[] = "studio_tests";
    static char* argv[] = {name, nullptr};
    if (qtAppSlot()) return;
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    qtAppSlot() = new QApplication(argc, argv);
}

// The ae emuDB imported and analysed (f0, intensity) once per test run into a temporary
// corpus; an empty path when ../shared/data/emu-ae is not there.
inline const std::filesystem::path& aeCorpus() {
    static std::unique_ptr<TempDir> dir;
    static const std::filesystem::path corpus = []() -> std::filesystem::path {
        const std::filesystem::path ae = sharedData() / "emu-ae/ae_emuDB";
        if (sharedData().empty() || !std::filesystem::exists(ae)) return {};
        dir = std::make_unique<TempDir>();
        const std::filesystem::path file = *dir / "ae.prosodb";
        db::Corpus c = db::Corpus::create(file);
        pipeline::importEmuDb(c, ae);
        pipeline::analyseCorpus(c, pipeline::AnalyseOptions{});
        return file;
    }();
    return corpus;
}

// A private copy of aeCorpus() for a test that writes, named `prefix`-N.prosodb beside the shared
// corpus so that its relative media paths still reach the audio; empty when there is no ae.
inline std::filesystem::path aeCorpusCopy(const std::string& prefix) {
    const std::filesystem::path& ae = aeCorpus();
    if (ae.empty()) return {};
    static std::atomic<int> counter{0};
    const std::filesystem::path copy =
        ae.parent_path() / (prefix + "-" + std::to_string(++counter) + ".prosodb");
    std::filesystem::copy_file(ae, copy, std::filesystem::copy_options::overwrite_existing);
    return copy;
}

// Removes a copy made by aeCorpusCopy with its WAL files; nothing for an empty path.
inline void removeCorpusCopy(const std::filesystem::path& copy) {
    if (copy.empty()) return;
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(copy.string() + suffix);
}

// Sends a key press and release to `widget` as typing would (Qt Test is not linked).
inline void pressKey(QWidget* widget,
                     int key,
                     const QString& text = {},
                     Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QKeyEvent press(QEvent::KeyPress, key, modifiers, text);
    QApplication::sendEvent(widget, &press);
    QKeyEvent release(QEvent::KeyRelease, key, modifiers, text);
    QApplication::sendEvent(widget, &release);
}

#define PROSODB_AE_CORPUS(var)                                        \
    const std::filesystem::path var = ::prosodb::testing::aeCorpus(); \
    if (var.empty()) GTEST_SKIP() << "needs ../shared/data/emu-ae/ae_emuDB, which is not there"

}  // namespace prosodb::testing
