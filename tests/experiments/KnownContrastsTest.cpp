#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "results/Factorial.h"
#include "results/Statistics.h"
#include "results/VerdictFactorial.h"

// Direct tests of two pieces of arithmetic that the suite otherwise checks
// through what depends on them (issue 40, point 2): the standard error of
// a point (sample deviation, n - 1) on hand-made samples, and every
// factorial contrast and its error on designs built from a known model,
// through Factorial.h and through the verdict factorial's three responses.
namespace hopperlab {
namespace {

// ---- the standard error, ddof 1 ----

// Two samples 3 and 5: mean 4, sample variance ((3-4)^2 + (5-4)^2) / (2 - 1)
// = 2, standard error sqrt(2) / sqrt(2) = 1 (with n instead of n - 1:
// sqrt(2/2) / sqrt(2) = 0.707).
TEST(StandardErrorByHand, TwoSamplesThreeAndFiveGiveOne) {
    const MeanError m = meanAndError({3.0, 5.0});
    EXPECT_EQ(m.count, 2);
    EXPECT_DOUBLE_EQ(m.mean, 4.0);
    EXPECT_DOUBLE_EQ(m.stderror, 1.0);
}

// Failed samples (NaN) count in neither the mean, the deviation nor n:
// 2, 4, 9 have mean 5, squares 9 + 1 + 16 = 26, variance 26 / 2 = 13,
// standard error sqrt(13 / 3) = 2.0817.
TEST(StandardErrorByHand, FailedSamplesAreLeftOutOfTheMeanTheDeviationAndTheCount) {
    const MeanError m = meanAndError({NAN, 2.0, 4.0, NAN, 9.0});
    EXPECT_EQ(m.count, 3);
    EXPECT_DOUBLE_EQ(m.mean, 5.0);
    EXPECT_NEAR(m.stderror, std::sqrt(13.0 / 3.0), 1e-15);
}

// 1e9 + 1, 2, 3, 4: mean 1e9 + 2.5, squares 2.25 + 0.25 + 0.25 + 2.25 = 5,
// standard error sqrt(5 / 3) / 2 = 0.6455, to the last digits: the
// deviations are taken from the mean (two passes), not as sum x^2 - n mean^2,
// which at 1e18 has an ulp of 128 and would lose the whole scatter.
TEST(StandardErrorByHand, ALargeCommonOffsetDoesNotSwampTheScatter) {
    const MeanError m = meanAndError({1e9 + 1.0, 1e9 + 2.0, 1e9 + 3.0, 1e9 + 4.0});
    EXPECT_EQ(m.count, 4);
    EXPECT_DOUBLE_EQ(m.mean, 1e9 + 2.5);
    EXPECT_NEAR(m.stderror, std::sqrt(5.0 / 3.0) / 2.0, 1e-12);
}

// One valid sample has a mean and no error; none has neither.
TEST(StandardErrorByHand, OneSampleHasNoErrorAndNoneHasNoMean) {
    const MeanError one = meanAndError({NAN, 7.0});
    EXPECT_EQ(one.count, 1);
    EXPECT_DOUBLE_EQ(one.mean, 7.0);
    EXPECT_TRUE(std::isnan(one.stderror));
    const MeanError none = meanAndError({NAN, NAN});
    EXPECT_EQ(none.count, 0);
    EXPECT_TRUE(std::isnan(none.mean));
    EXPECT_TRUE(std::isnan(none.stderror));
}

// ---- factorial contrasts on designs whose effects are known ----

// Cell i of a full 2^k design in standard order: factor f at +1 when bit f of i is set.
int level(int i, int f) { return (i >> f) & 1 ? 1 : -1; }

// y = 20 + 1.5 x0 - 0.5 x1 + 0.25 x2 + 0.75 x0 x1 - 1.0 x0 x2 + 0.125 x1 x2
//     + 2.0 x0 x1 x2 on the full 2^3 design. Each effect is the mean at +1
// minus the mean at -1 of its column, twice its coefficient: mains 3.0,
// -1.0, 0.5; interactions (0,1) 1.5, (0,2) -2.0, (1,2) 0.25; the
// three-factor term is orthogonal to all six columns and moves none. Cell
// i's error is 0.1 (i + 1), all different; every effect averages 4 cells
// against 4, so its error is sqrt(sum se^2 / 4^2) = sqrt(0.01 (1 + 4 + 9 +
// 16 + 25 + 36 + 49 + 64)) / 4 = sqrt(2.04) / 4 = 0.35707.
TEST(KnownContrasts, EveryEffectOfAFullDesignIsTwiceItsCoefficientWithThePropagatedError) {
    std::vector<DesignCell> cells;
    for (int i = 0; i < 8; ++i) {
        const int a = level(i, 0), b = level(i, 1), c = level(i, 2);
        DesignCell cell;
        cell.levels = {a, b, c};
        cell.response = 20.0 + 1.5 * a - 0.5 * b + 0.25 * c + 0.75 * a * b - 1.0 * a * c + 0.125 * b * c + 2.0 * a * b * c;
        cell.stderror = 0.1 * (i + 1);
        cells.push_back(cell);
    }
    const FactorialEffects e = twoLevelEffects(3, cells);
    ASSERT_EQ(e.main.size(), 3u);
    ASSERT_EQ(e.interactions.size(), 3u);
    const double mains[] = {3.0, -1.0, 0.5};
    for (int f = 0; f < 3; ++f) {
        EXPECT_EQ(e.main[f].factors, std::vector<int>{f});
        EXPECT_NEAR(e.main[f].estimate, mains[f], 1e-12) << f;
    }
    const std::vector<std::vector<int>> pairs = {{0, 1}, {0, 2}, {1, 2}};
    const double interactions[] = {1.5, -2.0, 0.25};
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(e.interactions[k].factors, pairs[k]);
        EXPECT_NEAR(e.interactions[k].estimate, interactions[k], 1e-12) << k;
    }
    for (const std::vector<Effect>* list : {&e.main, &e.interactions})
        for (const Effect& x : *list) EXPECT_NEAR(x.stderror, std::sqrt(2.04) / 4.0, 1e-12);
}

// In the half fraction I = +ABCDE of a 2^5 design, x0 x1 x2 x3 x4 = +1, so
// the column x0 x1 equals x2 x3 x4: the interaction (0,1) estimates the
// sum of the two. With y = 5 + 1.0 x2 + 0.5 x0 x1 + 0.75 x2 x3 x4 it is
// 2 (0.5 + 0.75) = 2.5 there, and 2 (0.5 - 0.75) = -0.5 in I = -ABCDE
// (where x0 x1 = -x2 x3 x4); the main effect of 2 is 2.0 in both (aliased
// only with x0 x1 x3 x4, absent), every other effect 0. Every cell's error
// 0.4: 8 against 8, sqrt(16 x 0.16 / 64) = 0.2.
TEST(KnownContrasts, AHalfFractionAliasesEachInteractionWithItsThreeFactorComplement) {
    for (int sign : {+1, -1}) {
        SCOPED_TRACE(sign);
        std::vector<DesignCell> half;
        for (int i = 0; i < 32; ++i) {
            std::vector<int> x;
            int product = 1;
            for (int f = 0; f < 5; ++f) x.push_back(level(i, f)), product *= level(i, f);
            if (product != sign) continue;
            half.push_back({x, 5.0 + 1.0 * x[2] + 0.5 * x[0] * x[1] + 0.75 * x[2] * x[3] * x[4], 0.4});
        }
        ASSERT_EQ(half.size(), 16u);
        const FactorialEffects e = twoLevelEffects(5, half);
        for (const Effect& m : e.main) EXPECT_NEAR(m.estimate, m.factors[0] == 2 ? 2.0 : 0.0, 1e-12) << m.factors[0];
        for (const Effect& x : e.interactions) {
            const bool ab = x.factors == std::vector<int>{0, 1};
            EXPECT_NEAR(x.estimate, ab ? (sign > 0 ? 2.5 : -0.5) : 0.0, 1e-12) << x.factors[0] << x.factors[1];
            EXPECT_NEAR(x.stderror, 0.2, 1e-12);
        }
    }
}

// The verdict factorial's three responses on a full 2^5 design over the
// five factors, each from its own known model (coefficients all different,
// so that no response can stand in for another):
//   open flowrate, fresh:  70 + b_f = 0.3 (f + 1),  c_fg = 0.02 (5 f + g + 1)
//   gain over D:            1 + b_f = 0.1 (f + 1),  c_fg = 0.01 (5 f + g + 1)
//   gain over H:           -1 + b_f = -0.2 (f + 1), c_fg = 0.03 (f - g)
// The scan's open flowrate differs from the fresh one by 0.5 x3 + 1.0 x1 x2
// (it would move the effect of 3 by 1 and the interaction (1,2) by 2): a
// confirmed cell's open-flowrate effects are the fresh ones. Every effect is
// 2 b_f or 2 c_fg. Cell i's errors: open 0.1 + 0.01 i, G_D 0.2 + 0.005 i,
// G_H 0.3 - 0.005 i; each effect averages 16 cells against 16, so its error
// is sqrt(sum se_i^2) / 16, with sum i = 496 and sum i^2 = 10416 over i =
// 0 ... 31:
//   open: 32 x 0.01 + 2 x 0.1 x 0.01 x 496 + 0.0001 x 10416   = 0.32 + 0.992 + 1.0416 = 2.3536
//   G_D:  32 x 0.04 + 2 x 0.2 x 0.005 x 496 + 0.000025 x 10416 = 1.28 + 0.992 + 0.2604 = 2.5324
//   G_H:  32 x 0.09 - 2 x 0.3 x 0.005 x 496 + 0.000025 x 10416 = 2.88 - 1.488 + 0.2604 = 1.6524
struct Model {
    double mean;
    double (*b)(int f);
    double (*c)(int f, int g);
    double at(const std::vector<int>& x) const {
        double y = mean;
        for (int f = 0; f < 5; ++f) {
            y += b(f) * x[std::size_t(f)];
            for (int g = f + 1; g < 5; ++g) y += c(f, g) * x[std::size_t(f)] * x[std::size_t(g)];
        }
        return y;
    }
};
const Model kOpen{70.0, [](int f) { return 0.3 * (f + 1); }, [](int f, int g) { return 0.02 * (5 * f + g + 1); }};
const Model kGainD{1.0, [](int f) { return 0.1 * (f + 1); }, [](int f, int g) { return 0.01 * (5 * f + g + 1); }};
const Model kGainH{-1.0, [](int f) { return -0.2 * (f + 1); }, [](int f, int g) { return 0.03 * (f - g); }};

std::vector<GainCell> knownCells() {
    std::vector<GainCell> cells;
    for (int i = 0; i < 32; ++i) {
        GainCell c;
        for (int f = 0; f < 5; ++f) c.levels.push_back(level(i, f));
        const std::vector<int>& x = c.levels;
        // Factor values as a scan would give them (wall thickness 0 or
        // 0.1585, wall friction same or 0.5, refill keep or rest, friction
        // 0.2 or 0.3, damping mass effective or particle): names only here.
        c.values = {x[0] > 0 ? 0.1585 : 0.0, x[1] > 0 ? 0.5 : NAN, x[2] > 0 ? 1.0 : 0.0, x[3] > 0 ? 0.3 : 0.2,
                    x[4] > 0 ? 1.0 : 0.0};
        c.label = cellLabel(c.values);
        c.open = {kOpen.at(x) + 0.5 * x[3] + 1.0 * x[1] * x[2], 0.05, 4};
        c.confirmed = true;
        c.openFresh = {kOpen.at(x), 0.1 + 0.01 * i, 4};
        c.gainD = kGainD.at(x), c.gainDError = 0.2 + 0.005 * i;
        c.gainH = kGainH.at(x), c.gainHError = 0.3 - 0.005 * i;
        cells.push_back(c);
    }
    return cells;
}

void expectModel(const FactorialEffects& e, const Model& m, double error) {
    ASSERT_EQ(e.main.size(), 5u);
    ASSERT_EQ(e.interactions.size(), 10u);
    for (int f = 0; f < 5; ++f) {
        EXPECT_EQ(e.main[std::size_t(f)].factors, std::vector<int>{f});
        EXPECT_NEAR(e.main[std::size_t(f)].estimate, 2.0 * m.b(f), 1e-12) << f;
        EXPECT_NEAR(e.main[std::size_t(f)].stderror, error, 1e-12) << f;
    }
    std::size_t k = 0;
    for (int f = 0; f < 5; ++f)
        for (int g = f + 1; g < 5; ++g, ++k) {
            const Effect& x = e.interactions[k];
            EXPECT_EQ(x.factors, (std::vector<int>{f, g}));
            EXPECT_NEAR(x.estimate, 2.0 * m.c(f, g), 1e-12) << f << g;
            EXPECT_NEAR(x.stderror, error, 1e-12) << f << g;
        }
}

TEST(KnownContrasts, EachVerdictResponseGivesItsOwnModelsEffectsAndErrors) {
    const std::vector<GainCell> cells = knownCells();
    {
        SCOPED_TRACE("open flowrate");
        expectModel(gainEffects(cells, GainResponse::OpenFlowrate), kOpen, std::sqrt(2.3536) / 16.0);
    }
    {
        SCOPED_TRACE("gain over D");
        expectModel(gainEffects(cells, GainResponse::GainOverD), kGainD, std::sqrt(2.5324) / 16.0);
    }
    {
        SCOPED_TRACE("gain over H");
        expectModel(gainEffects(cells, GainResponse::GainOverH), kGainH, std::sqrt(1.6524) / 16.0);
    }
}

}  // namespace
}  // namespace hopperlab
