#include <gtest/gtest.h>

#include <cmath>

#include "Ticks.h"

namespace hopperlab::render {
namespace {

TEST(Ticks, NiceStepIsOneTwoTwoAndAHalfOrFiveTimesAPowerOfTen) {
    EXPECT_DOUBLE_EQ(niceStep(0.7), 1.0);
    EXPECT_DOUBLE_EQ(niceStep(1.0), 1.0);
    EXPECT_DOUBLE_EQ(niceStep(1.3), 2.0);
    EXPECT_DOUBLE_EQ(niceStep(2.2), 2.5);
    EXPECT_DOUBLE_EQ(niceStep(3.0), 5.0);
    EXPECT_DOUBLE_EQ(niceStep(6.0), 10.0);
    EXPECT_DOUBLE_EQ(niceStep(0.031), 0.05);
    EXPECT_DOUBLE_EQ(niceStep(180.0), 200.0);
}

TEST(Ticks, TicksAreRoundMultiplesInsideTheRange) {
    const TickSet ticks = niceTicks(0.93, 3.17, 6);
    ASSERT_FALSE(ticks.values.empty());
    EXPECT_LE(ticks.values.size(), 6u);
    for (double v : ticks.values) {
        EXPECT_GE(v, 0.93);
        EXPECT_LE(v, 3.17);
        EXPECT_NEAR(std::remainder(v, ticks.step), 0.0, 1e-12);
    }
    EXPECT_DOUBLE_EQ(ticks.step, 0.5);
    EXPECT_DOUBLE_EQ(ticks.values.front(), 1.0);
}

TEST(Ticks, NeverMoreThanAskedFor) {
    for (int maxTicks = 2; maxTicks <= 12; ++maxTicks) {
        for (double hi : {0.37, 1.0, 7.3, 42.0, 1234.0}) {
            EXPECT_LE(niceTicks(0.0, hi, maxTicks).values.size(), static_cast<size_t>(maxTicks))
                << "hi " << hi << " max " << maxTicks;
        }
    }
}

TEST(Ticks, AnEmptyRangeHasNoTicks) {
    EXPECT_TRUE(niceTicks(2.0, 2.0, 5).values.empty());
    EXPECT_TRUE(niceTicks(3.0, 1.0, 5).values.empty());
    EXPECT_TRUE(niceTicks(0.0, std::nan(""), 5).values.empty());
}

TEST(Ticks, ZeroIsExactlyZeroAcrossASignChange) {
    const TickSet ticks = niceTicks(-0.3, 0.3, 7);
    int zeros = 0;
    for (double v : ticks.values) zeros += v == 0.0;
    EXPECT_EQ(zeros, 1);
    EXPECT_EQ(formatTick(0.0, ticks), "0.0");
    EXPECT_EQ(formatTick(-0.2, ticks), "−0.2");  // U+2212, not a hyphen
}

TEST(Ticks, LabelsCarryTheDecimalsTheStepNeeds) {
    EXPECT_EQ(formatTick(5.0, niceTicks(0.0, 10.0, 5)), "5.0");   // step 2.5
    EXPECT_EQ(formatTick(25.0, niceTicks(0.0, 100.0, 5)), "25");  // step 25
    EXPECT_EQ(formatTick(0.05, niceTicks(0.0, 0.2, 5)), "0.05");  // step 0.05
    EXPECT_EQ(formatTick(3.0, niceTicks(0.0, 4.0, 5)), "3");      // step 1
}

TEST(Ticks, HugeValuesUseTimesTenToThePower) {
    const TickSet ticks = niceTicks(0.0, 4e6, 5);
    EXPECT_EQ(formatTick(2e6, ticks), "2×10⁶");
}

TEST(Ticks, NiceCeilRoundsUpToAnAxisEnd) {
    EXPECT_DOUBLE_EQ(niceCeil(3.7), 4.0);
    EXPECT_DOUBLE_EQ(niceCeil(4.0), 4.0);
    EXPECT_NEAR(niceCeil(0.62), 0.8, 1e-12);
    EXPECT_DOUBLE_EQ(niceCeil(17.0), 20.0);
}

}  // namespace
}  // namespace hopperlab::render
