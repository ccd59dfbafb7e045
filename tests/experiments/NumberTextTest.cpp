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

// What is written to be read back holds every bit: the fewest of 15 to 17
// digits, so short values read as they were typed.
TEST(NumberText, AnExactNumberReadsBackAsTheSameDouble) {
    EXPECT_EQ(exactNumber(1.8350000000000002), "1.8350000000000002");
    EXPECT_EQ(exactNumber(1.835), "1.835");
    EXPECT_EQ(exactNumber(0.1585), "0.1585");
    EXPECT_EQ(exactNumber(0.2), "0.2");
    EXPECT_EQ(exactNumber(1e-5), "1e-05");
    EXPECT_EQ(exactNumber(74.0), "74");
    EXPECT_EQ(exactNumber(kNan), "nan");
    for (double v : {1.8350000000000002, 0.1 + 0.2, 1.0 / 3.0, -2.0000000000000004, 5e-324, 1.7976931348623157e308}) {
        const ExactNumber back = readExactNumber(exactNumber(v));
        EXPECT_EQ(back.refusal, "") << exactNumber(v);
        EXPECT_EQ(back.value, v) << exactNumber(v);
    }
}

// A number is the whole text or refused: never read in part (strtod stops
// at "1.5x"), never an infinity from an overflow.
TEST(NumberText, ATextThatIsNotExactlyANumberIsRefusedWithTheReason) {
    for (const char* text : {"", "1.5x", " 1.5", "1.5 ", "+1.5", "0x1p3", "1,5", "one"})
        EXPECT_EQ(readExactNumber(text).refusal, "is not a number") << "'" << text << "'";
    EXPECT_EQ(readExactNumber("1e999").refusal, "is out of the range of a double");
    EXPECT_EQ(readExactNumber("-1e999").refusal, "is out of the range of a double");
    EXPECT_EQ(readExactNumber("inf").refusal, "is not finite");
    EXPECT_EQ(readExactNumber("-infinity").refusal, "is not finite");
    EXPECT_TRUE(std::isnan(readExactNumber("nan").value));  // a missing value, as the writers spell it
    EXPECT_EQ(readExactNumber("nan").refusal, "");
    EXPECT_EQ(readExactNumber("-3e-2").value, -0.03);
}

}  // namespace
}  // namespace hopperlab
