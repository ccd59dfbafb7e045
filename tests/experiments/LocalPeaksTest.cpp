#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "results/LocalPeaks.h"

namespace hopperlab {
namespace {

// Every point's samples all equal its mean: the errors are zero.
std::vector<std::vector<double>> exact(const std::vector<double>& means) {
    std::vector<std::vector<double>> v;
    for (double m : means) v.push_back(std::vector<double>(4, m));
    return v;
}

TEST(LocalPeaks, FindsEveryInteriorMaximumWithItsProminence) {
    const std::vector<double> x{0, 1, 2, 3, 4, 5, 6};
    const std::vector<LocalPeak> peaks = findLocalPeaks(x, exact({1, 3, 2, 2, 5, 4, 6}));
    ASSERT_EQ(peaks.size(), 2u);  // 6 at the right end is not a peak
    EXPECT_EQ(peaks[0].index, 1);
    EXPECT_EQ(peaks[0].x, 1.0);
    EXPECT_DOUBLE_EQ(peaks[0].value, 3.0);
    EXPECT_DOUBLE_EQ(peaks[0].prominence, 1.0);  // above the higher neighbour, 2
    // The parabola through (0, 1), (1, 3), (2, 2): y = 1 + 3.5 x - 1.5 x^2, vertex 7/6.
    EXPECT_NEAR(peaks[0].location, 7.0 / 6.0, 1e-12);
    EXPECT_EQ(peaks[1].index, 4);
    EXPECT_DOUBLE_EQ(peaks[1].prominence, 1.0);
    EXPECT_NEAR(peaks[1].location, 4.25, 1e-12);  // through (3, 2), (4, 5), (5, 4)
    EXPECT_DOUBLE_EQ(peaks[0].valueError, 0.0);
    EXPECT_DOUBLE_EQ(peaks[0].prominenceError, 0.0);
    EXPECT_TRUE(peaks[0].significant());
}

TEST(LocalPeaks, PlateausEndsAndGapsAreNotPeaks) {
    const std::vector<double> x{0, 1, 2, 3, 4};
    EXPECT_TRUE(findLocalPeaks(x, exact({1, 2, 2, 1, 0})).empty());
    EXPECT_TRUE(findLocalPeaks(x, exact({5, 4, 3, 2, 1})).empty());
    EXPECT_TRUE(findLocalPeaks(x, exact({1, NAN, 3, NAN, 1})).empty());
    EXPECT_TRUE(findLocalPeaks({0, 1}, exact({1, 2})).empty());
}

// With 8 noisy samples per point, sigma 3, 9 points of one true flowrate:
// how often is a "significant" peak reported? Measured 1.4% of interior
// points over 300 curves, below the 2.3% of a one-sided 2-sigma test; the
// assertion allows 3%. A true bump of 5 standard errors of a point's mean
// above flat neighbours is found and called significant in 93% of curves
// (asserted: 85%); a 3-error bump in only half of them, since the
// prominence carries the noise of the higher neighbour too.
TEST(LocalPeaks, TwoSigmaRuleHasALowFalsePositiveRateAndFindsARealBump) {
    std::mt19937_64 rng(11);
    std::normal_distribution<double> noise(0.0, 3.0);
    const std::vector<double> x{1.6, 1.7, 1.8, 1.9, 2.0, 2.1, 2.2, 2.3, 2.4};
    auto curve = [&](double bump) {
        std::vector<std::vector<double>> v(x.size());
        for (std::size_t i = 0; i < x.size(); ++i)
            for (int s = 0; s < 8; ++s) v[i].push_back(100.0 + (i == 4 ? bump : 0.0) + noise(rng));
        return v;
    };
    constexpr double kBump = 5.0;  // in standard errors of a point's mean
    int falsePeaks = 0, found = 0;
    const int curves = 300;
    for (int c = 0; c < curves; ++c) {
        for (const LocalPeak& p : findLocalPeaks(x, curve(0.0), 200, c + 1)) falsePeaks += p.significant();
        for (const LocalPeak& p : findLocalPeaks(x, curve(kBump * 3.0 / std::sqrt(8.0)), 200, c + 1))
            found += p.index == 4 && p.significant();
    }
    EXPECT_LT(double(falsePeaks) / (curves * 7), 0.03);
    EXPECT_GT(double(found) / curves, 0.85);
}

}  // namespace
}  // namespace hopperlab
