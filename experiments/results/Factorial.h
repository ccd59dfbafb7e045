#pragma once
#include <string>
#include <vector>

namespace hopperlab {

// The effects of a two-level factorial design (Box, Hunter & Hunter,
// "Statistics for Experimenters", ch. 5): every cell gives each factor a
// level, -1 or +1, and measures a response with a standard error. The
// effect of a factor is the mean response at its +1 level minus the mean at
// -1; the interaction of two factors is the same contrast on the product of
// their levels (half the difference between one factor's effect at the
// other's two levels, times two). In a full 2^k design, or a fraction of
// resolution V or more, every main effect and two-factor interaction is
// estimated without aliasing to another of them.
struct DesignCell {
    std::vector<int> levels;  // one per factor, -1 or +1
    double response = 0.0;
    double stderror = 0.0;    // of the response; the cells are independent
};

struct Effect {
    std::vector<int> factors;  // one factor (a main effect) or two (an interaction)
    double estimate = 0.0;
    // sqrt(sum over + cells of se^2 / n+^2 + the same over - cells): the
    // cells' own errors, propagated (no pooled residual is needed).
    double stderror = 0.0;
};

struct FactorialEffects {
    std::vector<Effect> main;          // one per factor, in order
    std::vector<Effect> interactions;  // (0,1), (0,2), ..., (k-2,k-1)
};

// Throws std::invalid_argument (naming the problem) unless every cell has
// k levels of +-1, no two cells are the same, every main-effect and
// two-factor-interaction column is balanced, and the columns are mutually
// orthogonal: the conditions under which the contrasts above are the
// least-squares estimates. A full 2^k design and a resolution-V fraction pass.
FactorialEffects twoLevelEffects(int factors, const std::vector<DesignCell>& cells);

}  // namespace hopperlab
