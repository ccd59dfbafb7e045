#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "render/Ticks.h"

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

// --- logarithmic axes -------------------------------------------------------

std::vector<double> powersOfTen(int first, int last) {
    std::vector<double> values;
    for (int k = first; k <= last; ++k) values.push_back(std::pow(10.0, k));
    return values;
}

void expectValues(const std::vector<double>& actual, const std::vector<double>& expected) {
    ASSERT_EQ(actual.size(), expected.size());
    for (size_t i = 0; i < actual.size(); ++i) EXPECT_NEAR(actual[i], expected[i], 1e-9 * expected[i]) << i;
}

TEST(LogTicks, DecadesOutsideTheThousandthToTenThousandRangeArePowersOfTen) {
    const AxisTicks ticks = logTicks(6.7e-5, 1.6, 8);
    expectValues(ticks.values, powersOfTen(-4, 0));
    EXPECT_EQ(ticks.labels, (std::vector<std::string>{"10⁻⁴", "10⁻³", "10⁻²", "10⁻¹", "10⁰"}));
    // 7, 8, 9 x 10^-5, then 2..9 x 10^k for k = -4..-1, then none above 1.6.
    EXPECT_EQ(ticks.minor.size(), 3u + 4u * 8u);
    EXPECT_NEAR(ticks.minor.front(), 7e-5, 1e-15);
    EXPECT_NEAR(ticks.minor.back(), 0.9, 1e-12);
}

TEST(LogTicks, DecadesInsideTheThousandthToTenThousandRangeArePlainNumbers) {
    const AxisTicks ticks = logTicks(0.37, 270.0, 8);
    expectValues(ticks.values, {1.0, 10.0, 100.0});
    EXPECT_EQ(ticks.labels, (std::vector<std::string>{"1", "10", "100"}));
    const AxisTicks small = logTicks(5e-4, 20.0, 8);
    EXPECT_EQ(small.labels, (std::vector<std::string>{"0.001", "0.01", "0.1", "1", "10"}));
    const AxisTicks large = logTicks(3.0, 2e4, 8);
    EXPECT_EQ(large.labels, (std::vector<std::string>{"10", "100", "1000", "10000"}));
    // One label beyond 10^4 turns the whole axis into powers.
    const AxisTicks larger = logTicks(3.0, 2e5, 8);
    EXPECT_EQ(larger.labels, (std::vector<std::string>{"10¹", "10²", "10³", "10⁴", "10⁵"}));
}

TEST(LogTicks, MinorTicksAtTwoToNineTimesEachDecade) {
    const AxisTicks ticks = logTicks(0.37, 270.0, 8);
    expectValues(ticks.minor, {0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 2, 3, 4, 5, 6, 7, 8, 9, 20, 30, 40, 50, 60, 70, 80, 90,
                               200});
}

TEST(LogTicks, ManyDecadesLabelEveryFewDecadesAndMarkTheOthers) {
    const AxisTicks ticks = logTicks(1e-20, 1e20, 6);
    expectValues(ticks.values, {1e-20, 1e-10, 1.0, 1e10, 1e20});
    EXPECT_EQ(ticks.labels, (std::vector<std::string>{"10⁻²⁰", "10⁻¹⁰", "10⁰", "10¹⁰", "10²⁰"}));
    EXPECT_EQ(ticks.minor.size(), 41u - 5u);  // the other decades, no 2..9 x 10^k
    // Thirteen decades: every 2nd fits 7 labels, 6 labels need every 3rd.
    expectValues(logTicks(1e-6, 1e6, 7).values, {1e-6, 1e-4, 1e-2, 1.0, 1e2, 1e4, 1e6});
    expectValues(logTicks(1e-6, 1e6, 6).values, {1e-6, 1e-3, 1.0, 1e3, 1e6});
}

TEST(LogTicks, NoTwoToNineMinorTicksOverManyDecades) {
    const AxisTicks ticks = logTicks(1e-4, 1e4, 10);  // 8 decades, every one labelled
    EXPECT_EQ(ticks.values.size(), 9u);
    EXPECT_TRUE(ticks.minor.empty());
}

TEST(LogTicks, NeverMoreLabelsThanAskedForOverThreeOrMoreDecades) {
    for (int maxTicks = 2; maxTicks <= 10; ++maxTicks) {
        for (double decades : {3.0, 4.5, 7.0, 12.0, 33.0, 150.0}) {
            const AxisTicks ticks = logTicks(0.5, 0.5 * std::pow(10.0, decades), maxTicks);
            EXPECT_LE(ticks.values.size(), static_cast<size_t>(maxTicks)) << decades << " decades, max " << maxTicks;
            EXPECT_GE(ticks.values.size(), 1u);
            EXPECT_EQ(ticks.labels.size(), ticks.values.size());
        }
    }
}

TEST(LogTicks, UnderADecadeTicksSitAtOneTwoFive) {
    const AxisTicks ticks = logTicks(0.3, 2.5, 8);
    expectValues(ticks.values, {0.5, 1.0, 2.0});
    EXPECT_EQ(ticks.labels, (std::vector<std::string>{"0.5", "1", "2"}));
    expectValues(ticks.minor, {0.3, 0.4, 0.6, 0.7, 0.8, 0.9});
    // 3 to 80 has a single power of ten inside: 1, 2, 5 again.
    EXPECT_EQ(logTicks(3.0, 80.0, 8).labels, (std::vector<std::string>{"5", "10", "20", "50"}));
}

TEST(LogTicks, TwoDecadesInsideGetOneTwoFiveWhenTheyFitAndDecadesOtherwise) {
    EXPECT_EQ(logTicks(0.0011, 0.9, 10).labels,
              (std::vector<std::string>{"0.002", "0.005", "0.01", "0.02", "0.05", "0.1", "0.2", "0.5"}));
    EXPECT_EQ(logTicks(0.0011, 0.9, 6).labels, (std::vector<std::string>{"0.003", "0.01", "0.03", "0.1", "0.3"}));
    EXPECT_EQ(logTicks(0.0011, 0.9, 4).labels, (std::vector<std::string>{"0.01", "0.1"}));
}

TEST(LogTicks, OneTwoFiveOutsideThePlainRangeAreMantissaTimesPower) {
    EXPECT_EQ(logTicks(3e-6, 2.2e-5, 8).labels, (std::vector<std::string>{"5×10⁻⁶", "10⁻⁵", "2×10⁻⁵"}));
}

TEST(LogTicks, ANarrowRangeFallsBackToLinearTicks) {
    const AxisTicks ticks = logTicks(2.5, 4.5, 6);
    expectValues(ticks.values, {2.5, 3.0, 3.5, 4.0, 4.5});
    EXPECT_EQ(ticks.labels, (std::vector<std::string>{"2.5", "3.0", "3.5", "4.0", "4.5"}));
    EXPECT_TRUE(ticks.minor.empty());
}

TEST(LogTicks, NonPositiveOrEmptyRangesHaveNoTicks) {
    EXPECT_TRUE(logTicks(0.0, 10.0, 5).values.empty());
    EXPECT_TRUE(logTicks(-1.0, 10.0, 5).values.empty());
    EXPECT_TRUE(logTicks(10.0, 10.0, 5).values.empty());
    EXPECT_TRUE(logTicks(10.0, 1.0, 5).values.empty());
    EXPECT_TRUE(logTicks(1.0, std::numeric_limits<double>::infinity(), 5).values.empty());
    EXPECT_TRUE(logTicks(std::nan(""), 10.0, 5).values.empty());
}

}  // namespace
}  // namespace hopperlab::render
