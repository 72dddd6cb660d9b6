// tests/charts/charts_environment_test.cpp: deletes the tests' QApplication after the last test,
// while Qt's globals still exist.
#include <gtest/gtest.h>

#include "tests/charts/qt_app.h"

namespace {

class ChartsAppEnvironment : public ::testing::Environment {
public:
    void TearDown() override {
        delete prosodb::testing::chartsAppSlot();
        prosodb::testing::chartsAppSlot() = nullptr;
    }
};

[[maybe_unused]] ::testing::Environment* const kChartsApp =
    ::testing::AddGlobalTestEnvironment(new ChartsAppEnvironment);

}  // namespace
