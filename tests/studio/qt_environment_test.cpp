// tests/studio/qt_environment_test.cpp: deletes the tests' QApplication after the last test,
// while Qt's globals still exist.
#include <QThreadPool>

#include <gtest/gtest.h>

#include "tests/studio/qt_app.h"

namespace {

class QtAppEnvironment : public ::testing::Environment {
public:
    void TearDown() override {
        QThreadPool::globalInstance()->waitForDone();
        delete prosodb::testing::qtAppSlot();
        prosodb::testing::qtAppSlot() = nullptr;
    }
};

[[maybe_unused]] ::testing::Environment* const kQtApp =
    ::testing::AddGlobalTestEnvironment(new QtAppEnvironment);

}  // namespace
