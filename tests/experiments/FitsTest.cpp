#include <gtest/gtest.h>

#include <cmath>

#include "results/Fits.h"
#include "sim/Random.h"

namespace hopperlab {
namespace {

TEST(Fits, BilinearRecoversItsBreakpointExactly) {
    std::vector<double> x, y;
    for (int i = 0; i <= 40; ++i) {
        x.push_back(i * 0.5);
        y.push_back(x.back() < 7.3 ? 9.0 - 0.1 * x.back() : 9.0 - 0.73 - 0.4 * (x.back() - 7.3));
    }
    const PiecewiseLinearFit f = fitPiecewiseLinear(x, y, {}, 1);
    ASSERT_TRUE(f.ok);
    EXPECT_NEAR(f.breakpoints[0], 7.3, 1e-6);
    EXPECT_NEAR(f.slopes[0], -0.1, 1e-9);
    EXPECT_NEAR(f.slopes[1], -0.4, 1e-9);
    EXPECT_NEAR(f.at(0.0), 9.0, 1e-9);
    EXPECT_LT(f.residualSumOfSquares, 1e-18);
}

TEST(Fits, ThreeZonesWithNoiseFindBothBreakpoints) {
    Random rng(4);
    std::vector<double> x, y, w;
    auto truth = [](double v) { return v < 1.5 ? 2.0 * v : v < 2.4 ? 3.0 - 1.0 * (v - 1.5) : 2.1 + 0.5 * (v - 2.4); };
    for (int i = 0; i <= 30; ++i) {
        x.push_back(1.0 + i * 0.0667);
        y.push_back(truth(x.back()) + 0.01 * (rng.uniform() - 0.5));
        w.push_back(1.0 / (0.01 * 0.01));
    }
    const PiecewiseLinearFit f = fitPiecewiseLinear(x, y, w, 2);
    ASSERT_TRUE(f.ok);
    EXPECT_NEAR(f.breakpoints[0], 1.5, 0.02);
    EXPECT_NEAR(f.breakpoints[1], 2.4, 0.02);
    EXPECT_NEAR(f.slopes[1], -1.0, 0.05);
}

TEST(Fits, BreakpointErrorsCoverTheTruthAndShrinkWithTheNoise) {
    auto truth = [](double v) { return v < 1.5 ? 2.0 * v : v < 2.4 ? 3.0 - 1.0 * (v - 1.5) : 2.1 + 0.5 * (v - 2.4); };
    auto fitWithNoise = [&](double sigma, std::uint64_t seed) {
        Random rng(seed);
        std::vector<double> x, y, w;
        for (int i = 0; i <= 30; ++i) {
            x.push_back(1.0 + i * 0.0667);
            y.push_back(truth(x.back()) + sigma * std::sqrt(12.0) * (rng.uniform() - 0.5));
            w.push_back(1.0 / (sigma * sigma));
        }
        return fitPiecewiseLinear(x, y, w, 2);
    };
    const PiecewiseLinearFit coarse = fitWithNoise(0.05, 3), fine = fitWithNoise(0.005, 3);
    ASSERT_TRUE(coarse.ok && fine.ok);
    ASSERT_EQ(coarse.breakpointErrors.size(), 2u);
    EXPECT_EQ(coarse.points, 31);
    for (int j = 0; j < 2; ++j) {
        EXPECT_GT(coarse.breakpointErrors[j], 0.0);
        EXPECT_LT(coarse.breakpointErrors[j], 0.2);
        EXPECT_LT(fine.breakpointErrors[j], 0.5 * coarse.breakpointErrors[j]) << j;
        EXPECT_NEAR(coarse.breakpoints[j], j ? 2.4 : 1.5, 3.0 * coarse.breakpointErrors[j]) << j;
        EXPECT_NEAR(fine.breakpoints[j], j ? 2.4 : 1.5, 3.0 * fine.breakpointErrors[j] + 1e-3) << j;
    }
}

TEST(Fits, ExactDataHaveNoBreakpointErrorAndTooFewHaveNone) {
    std::vector<double> x, y;
    for (int i = 0; i <= 40; ++i) {
        x.push_back(i * 0.5);
        y.push_back(x.back() < 7.3 ? 9.0 - 0.1 * x.back() : 9.0 - 0.73 - 0.4 * (x.back() - 7.3));
    }
    const PiecewiseLinearFit f = fitPiecewiseLinear(x, y, {}, 1);
    ASSERT_TRUE(f.ok);
    EXPECT_LT(f.breakpointErrors[0], 1e-6);
    // Four points, two zones of two: no degree of freedom left.
    const PiecewiseLinearFit g = fitPiecewiseLinear({1, 2, 3, 4}, {1, 2, 2, 1}, {}, 1);
    ASSERT_TRUE(g.ok);
    EXPECT_TRUE(std::isnan(g.breakpointErrors[0]));
}

TEST(Fits, ABreakTheDataShowIsResolvedAndOneTheyDoNotShowIsNot) {
    Random rng(11);
    std::vector<double> x, bent, straight;
    for (int i = 0; i <= 400; ++i) {
        x.push_back(5.0 + 20.0 * i / 400.0);
        const double noise = 0.05 * std::sqrt(12.0) * (rng.uniform() - 0.5);
        bent.push_back((x.back() < 13.0 ? 2.0 - 0.10 * (x.back() - 13.0) : 2.0 - 0.02 * (x.back() - 13.0)) + noise);
        straight.push_back(3.0 - 0.05 * x.back() + noise);
    }
    const PiecewiseLinearFit b = fitPiecewiseLinear(x, bent, {}, 1);
    ASSERT_TRUE(b.ok);
    ASSERT_EQ(b.breakpointResolved.size(), 1u);
    EXPECT_TRUE(b.breakpointResolved[0]);
    EXPECT_NEAR(b.breakpoints[0], 13.0, 3.0 * b.breakpointErrors[0]);
    EXPECT_LT(b.breakpointErrors[0], 1.0);
    // A straight line has no break: wherever the fit puts one, the residuals
    // stay flat towards one end of the data, and its "error" is only the
    // distance to that end.
    const PiecewiseLinearFit s = fitPiecewiseLinear(x, straight, {}, 1);
    ASSERT_TRUE(s.ok);
    ASSERT_EQ(s.breakpointResolved.size(), 1u);
    EXPECT_FALSE(s.breakpointResolved[0]);
    // Exact data are resolved with no error; no degree of freedom, not at all.
    EXPECT_TRUE(fitPiecewiseLinear({0, 1, 2, 3, 4, 5}, {0, 1, 2, 2, 2, 2}, {}, 1).breakpointResolved[0]);
    EXPECT_FALSE(fitPiecewiseLinear({1, 2, 3, 4}, {1, 2, 2, 1}, {}, 1).breakpointResolved[0]);
}

TEST(Fits, TooFewPointsForTheZonesIsNotAFit) {
    EXPECT_FALSE(fitPiecewiseLinear({1, 2, 3}, {1, 2, 3}, {}, 1).ok);
}

TEST(Fits, PeakOfANoisyParabolaWithABootstrapError) {
    Random rng(9);
    std::vector<double> x;
    std::vector<std::vector<double>> q;
    for (int i = 0; i <= 20; ++i) {
        x.push_back(1.0 + 0.1 * i);
        q.emplace_back();
        for (int s = 0; s < 16; ++s)
            q.back().push_back(100.0 - 20.0 * std::pow(x.back() - 1.83, 2) + 2.0 * (rng.uniform() - 0.5) * std::sqrt(12.0));
    }
    const PeakEstimate p = estimatePeak(x, q);
    ASSERT_TRUE(p.ok);
    EXPECT_TRUE(p.interior);
    EXPECT_GT(p.locationError, 0.0);
    EXPECT_LT(p.locationError, 0.2);
    EXPECT_NEAR(p.location, 1.83, 3.0 * p.locationError + 0.02);
    EXPECT_NEAR(p.value, 100.0, 3.0 * p.valueError + 0.5);
}

TEST(Fits, PeakAtTheEdgeIsFlaggedNotInterior) {
    const PeakEstimate p = estimatePeak({1, 2, 3}, {{5, 5}, {4, 4}, {3, 3}});
    ASSERT_TRUE(p.ok);
    EXPECT_FALSE(p.interior);
    EXPECT_EQ(p.location, 1.0);
}

}  // namespace
}  // namespace hopperlab
