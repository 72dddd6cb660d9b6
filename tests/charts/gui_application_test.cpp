// tests/charts/gui_application_test.cpp: plotting from a program that has no Qt application, as
// the CLI does, and alongside the application a program already has, as the studio does.
#include "app/charts/gui_application.h"

#include <QImage>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "app/charts/plot_file.h"
#include "tests/charts/qt_app.h"
#include "tests/support/temp_dir.h"

namespace prosodb {
namespace {

// Runs in a child process started afresh (the "threadsafe" death-test style re-runs only this
// test), where no QApplication exists yet; exits 0 when writeFigure drew the PNG with an
// application of its own and deleted that application again.
[[noreturn]] void plotWithoutApplication() {
    if (QCoreApplication::instance()) std::_Exit(2);
    testing::TempDir dir;
    const auto path = dir / "plot.png";
    charts::writeFigure(testing::twoGroupFigure(), path, {500, 300, 96.0});
    QImage image;
    const bool drawn =
        image.load(QString::fromStdString(path.string())) && image.size() == QSize(500, 300);
    const bool gone = QCoreApplication::instance() == nullptr;
    // _Exit: the child's Qt and font caches are not ours to tear down or leak-check.
    std::_Exit(drawn && gone ? 0 : 3);
}

TEST(GuiApplicationDeathTest, WriteFigureMakesAndEndsItsOwnApplicationWhenThereIsNone) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(plotWithoutApplication(), ::testing::ExitedWithCode(0), "");
}

TEST(GuiApplicationTest, ScopeLeavesAnExistingApplicationAlone) {
    testing::ensureChartsApp();
    QCoreApplication* before = QCoreApplication::instance();
    {
        const charts::GuiApplicationScope scope;
        EXPECT_FALSE(scope.ownsApplication());
        EXPECT_EQ(QCoreApplication::instance(), before);
    }
    EXPECT_EQ(QCoreApplication::instance(), before);
}

}  // namespace
}  // namespace prosodb
