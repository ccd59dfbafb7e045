#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "results/Factorial.h"

namespace hopperlab {
namespace {

// The cells of a full 2^k design, in standard order.
std::vector<DesignCell> fullDesign(int k) {
    std::vector<DesignCell> cells;
    for (int i = 0; i < (1 << k); ++i) {
        DesignCell c;
        for (int f = 0; f < k; ++f) c.levels.push_back((i >> f) & 1 ? 1 : -1);
        cells.push_back(c);
    }
    return cells;
}

// y = 10 + sum b_f x_f + sum c_fg x_f x_g: the effect of f is 2 b_f, the
// interaction of f and g is 2 c_fg, exactly.
TEST(Factorial, RecoversKnownEffectsOfAFullDesign) {
    const int k = 5;
    const double b[k] = {1.5, -0.5, 0.0, 2.0, 0.25};
    auto c = [](int f, int g) { return f == 1 && g == 3 ? 1.25 : (f == 0 && g == 4 ? -0.75 : 0.0); };
    std::vector<DesignCell> cells = fullDesign(k);
    for (DesignCell& cell : cells) {
        cell.response = 10.0;
        for (int f = 0; f < k; ++f) {
            cell.response += b[f] * cell.levels[f];
            for (int g = f + 1; g < k; ++g) cell.response += c(f, g) * cell.levels[f] * cell.levels[g];
        }
        cell.stderror = 0.4;
    }
    const FactorialEffects e = twoLevelEffects(k, cells);
    ASSERT_EQ(e.main.size(), 5u);
    ASSERT_EQ(e.interactions.size(), 10u);
    for (int f = 0; f < k; ++f) EXPECT_NEAR(e.main[f].estimate, 2.0 * b[f], 1e-12) << f;
    for (const Effect& x : e.interactions)
        EXPECT_NEAR(x.estimate, 2.0 * c(x.factors[0], x.factors[1]), 1e-12) << x.factors[0] << x.factors[1];
    // 16 cells on each side: sqrt(2 * 16 * 0.4^2 / 16^2) = 0.4 / sqrt(8).
    EXPECT_NEAR(e.main[0].stderror, 0.4 / std::sqrt(8.0), 1e-12);
}

// With noise of known size, the stated error is the spread of the estimate
// over repetitions (within the 10% a 2000-repetition spread resolves).
TEST(Factorial, StatedErrorIsTheSpreadOfTheEstimate) {
    std::mt19937_64 rng(5);
    std::normal_distribution<double> noise(0.0, 1.0);
    double sum = 0.0, sum2 = 0.0, stated = 0.0;
    const int reps = 2000;
    for (int r = 0; r < reps; ++r) {
        std::vector<DesignCell> cells = fullDesign(3);
        for (DesignCell& cell : cells) {
            cell.stderror = 1.0 + 0.5 * (cell.levels[0] > 0);  // unequal cell errors
            cell.response = 3.0 * cell.levels[1] + cell.stderror * noise(rng);
        }
        const Effect x = twoLevelEffects(3, cells).main[1];
        sum += x.estimate, sum2 += x.estimate * x.estimate;
        stated = x.stderror;
    }
    const double mean = sum / reps, spread = std::sqrt(sum2 / reps - mean * mean);
    EXPECT_NEAR(mean, 6.0, 0.05);
    EXPECT_NEAR(spread, stated, 0.1 * stated);
}

// The half fraction I = ABCDE of a 2^5 design has resolution V: it
// estimates every main effect and two-factor interaction.
TEST(Factorial, AcceptsAResolutionFiveHalfFraction) {
    std::vector<DesignCell> half;
    for (DesignCell c : fullDesign(5)) {
        int p = 1;
        for (int l : c.levels) p *= l;
        if (p == 1) half.push_back(c);
    }
    ASSERT_EQ(half.size(), 16u);
    for (DesignCell& c : half) c.response = 2.0 * c.levels[2] + (c.levels[0] * c.levels[1]), c.stderror = 1.0;
    const FactorialEffects e = twoLevelEffects(5, half);
    EXPECT_NEAR(e.main[2].estimate, 4.0, 1e-12);
    EXPECT_NEAR(e.interactions[0].estimate, 2.0, 1e-12);  // factors 0 and 1
}

TEST(Factorial, RefusesDesignsThatDoNotEstimateEveryEffect) {
    std::vector<DesignCell> cells = fullDesign(3);
    cells.pop_back();
    EXPECT_THROW(twoLevelEffects(3, cells), std::invalid_argument);
    std::vector<DesignCell> quarter;  // I = ABC: main effects aliased with interactions
    for (DesignCell c : fullDesign(3))
        if (c.levels[0] * c.levels[1] * c.levels[2] == 1) quarter.push_back(c);
    try {
        twoLevelEffects(3, quarter);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("aliased"), std::string::npos) << e.what();
    }
    std::vector<DesignCell> repeated = fullDesign(2);
    repeated.push_back(repeated.front());
    EXPECT_THROW(twoLevelEffects(2, repeated), std::invalid_argument);
}

}  // namespace
}  // namespace hopperlab
