#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "results/NumberText.h"

namespace hopperlab {
namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();

// A missing value reads "-" in every form, never "nan" or "inf".
TEST(NumberText, AMissingValueIsADash) {
    EXPECT_EQ(numberText(kNan, "%.2f"), "-");
    EXPECT_EQ(numberText(INFINITY, "%.2f"), "-");
    EXPECT_EQ(plainNumber(kNan), "-");
    EXPECT_EQ(shortNumber(-INFINITY), "-");
    EXPECT_EQ(withError(kNan, 0.1), "-");
}

TEST(NumberText, AValueWithItsErrorTakesOnePatternForBoth) {
    EXPECT_EQ(withError(74.2, 0.1), "74.20 +- 0.10");
    EXPECT_EQ(withError(-3.034, 0.2449, "%.3f"), "-3.034 +- 0.245");
    // Without an error (one sample) the value stands alone.
    EXPECT_EQ(withError(74.2, kNan), "74.20");
}

TEST(NumberText, PlainAndShortNumbersDropTrailingZeros) {
    EXPECT_EQ(plainNumber(1.6000000000000001), "1.6");
    EXPECT_EQ(plainNumber(0.1585), "0.1585");
    EXPECT_EQ(plainNumber(2.0), "2");
    EXPECT_EQ(plainNumber(1e-5), "1e-05");
    EXPECT_EQ(shortNumber(2.14285), "2.143");
    EXPECT_EQ(shortNumber(30.0), "30");
    EXPECT_EQ(numberText(0.5, "%+.1f"), "+0.5");
}

}  // namespace
}  // namespace hopperlab
