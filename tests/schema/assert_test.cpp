// tests/schema/assert_test.cpp: PROSODB_ASSERT aborts with its message where the build checks
// contracts.
#include "schema/assert.h"

#include <gtest/gtest.h>

namespace prosodb::schema {
namespace {

int checkedIndex(int index, int size) {
    PROSODB_ASSERT(index >= 0 && index < size, "an index of the array");
    return index;
}

TEST(AssertTest, AHeldContractLetsTheCallThrough) {
    EXPECT_EQ(checkedIndex(2, 3), 2);
}

TEST(AssertTest, ABrokenContractAbortsNamingTheConditionAndTheMessage) {
    if (!kAssertsEnabled)
        GTEST_SKIP() << "this build does not check contracts (PROSODB_ASSERTS is off: release)";
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH(checkedIndex(3, 3),
                 "contract violated at .*assert_test.cpp:[0-9]+: index >= 0 && index < size \\(an "
                 "index of the array\\)");
}

TEST(AssertTest, TheReleaseBuildDoesNotEvaluateTheCondition) {
    if (kAssertsEnabled) GTEST_SKIP() << "this build checks contracts (PROSODB_ASSERTS is on)";
    int evaluations = 0;
    PROSODB_ASSERT(++evaluations > 0, "never evaluated");
    EXPECT_EQ(evaluations, 0);
}

}  // namespace
}  // namespace prosodb::schema
