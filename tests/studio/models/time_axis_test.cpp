// tests/studio/models/time_axis_test.cpp: zoom, scroll and clamping of the shared time axis.
#include "app/studio/models/time_axis.h"

#include <gtest/gtest.h>

namespace prosodb::studio {
namespace {

TEST(TimeAxisTest, ZoomKeepsTheAnchorAtItsPlaceOnScreen) {
    TimeAxis axis;
    axis.reset(10.0);
    axis.zoom(0.5, 2.5);
    EXPECT_NEAR(axis.visible().length(), 5.0, 1e-12);
    // 2.5 s was at a quarter of the width before and still is.
    EXPECT_NEAR(axis.xAt(2.5, 1000), 250.0, 1e-9);
}

TEST(TimeAxisTest, ScrollingStopsAtTheEndsOfTheSignal) {
    TimeAxis axis;
    axis.reset(3.0);
    axis.setVisible({1.0, 2.0});
    for (int i = 0; i < 20; ++i) axis.scroll(0.25);
    EXPECT_NEAR(axis.visible().end, 3.0, 1e-12);
    EXPECT_NEAR(axis.visible().length(), 1.0, 1e-12);
    for (int i = 0; i < 20; ++i) axis.scroll(-0.25);
    EXPECT_NEAR(axis.visible().start, 0.0, 1e-12);
}

TEST(TimeAxisTest, ZoomStopsAtTheMinimumSpanAndAtTheWholeSignal) {
    TimeAxis axis;
    axis.reset(2.0);
    for (int i = 0; i < 40; ++i) axis.zoom(0.5);
    EXPECT_NEAR(axis.visible().length(), TimeAxis::kMinSpan, 1e-12);
    for (int i = 0; i < 40; ++i) axis.zoom(2.0);
    EXPECT_NEAR(axis.visible().start, 0.0, 1e-12);
    EXPECT_NEAR(axis.visible().end, 2.0, 1e-12);
}

TEST(TimeAxisTest, ZoomToSelectionShowsExactlyTheSelection) {
    TimeAxis axis;
    axis.reset(5.0);
    axis.setSelection(TimeSpan{3.2, 1.1});  // Given backwards, stored forwards.
    axis.zoomToSelection();
    EXPECT_NEAR(axis.visible().start, 1.1, 1e-12);
    EXPECT_NEAR(axis.visible().end, 3.2, 1e-12);
    axis.showAll();
    EXPECT_NEAR(axis.visible().length(), 5.0, 1e-12);
}

}  // namespace
}  // namespace prosodb::studio
