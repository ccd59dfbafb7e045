#include "results/Factorial.h"

#include <cmath>
#include <set>
#include <stdexcept>

namespace hopperlab {

namespace {

// The contrast column of an effect: the product of its factors' levels.
std::vector<int> column(const std::vector<DesignCell>& cells, const std::vector<int>& factors) {
    std::vector<int> c;
    for (const DesignCell& cell : cells) {
        int v = 1;
        for (int f : factors) v *= cell.levels[f];
        c.push_back(v);
    }
    return c;
}

Effect contrast(const std::vector<DesignCell>& cells, const std::vector<int>& factors) {
    const std::vector<int> c = column(cells, factors);
    double plus = 0.0, minus = 0.0, varPlus = 0.0, varMinus = 0.0;
    int nPlus = 0, nMinus = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const double se2 = cells[i].stderror * cells[i].stderror;
        if (c[i] > 0)
            plus += cells[i].response, varPlus += se2, ++nPlus;
        else
            minus += cells[i].response, varMinus += se2, ++nMinus;
    }
    Effect e;
    e.factors = factors;
    e.estimate = plus / nPlus - minus / nMinus;
    e.stderror = std::sqrt(varPlus / (double(nPlus) * nPlus) + varMinus / (double(nMinus) * nMinus));
    return e;
}

}  // namespace

FactorialEffects twoLevelEffects(int factors, const std::vector<DesignCell>& cells) {
    if (factors < 1) throw std::invalid_argument("a factorial design needs at least one factor");
    std::set<std::vector<int>> seen;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const DesignCell& cell = cells[i];
        if (int(cell.levels.size()) != factors)
            throw std::invalid_argument("cell " + std::to_string(i) + " has " + std::to_string(cell.levels.size()) +
                                        " levels, expected " + std::to_string(factors));
        for (int l : cell.levels)
            if (l != -1 && l != 1) throw std::invalid_argument("cell " + std::to_string(i) + " has a level that is not -1 or +1");
        if (!seen.insert(cell.levels).second)
            throw std::invalid_argument("cell " + std::to_string(i) + " repeats the levels of an earlier cell");
    }
    std::vector<std::vector<int>> effects;
    for (int a = 0; a < factors; ++a) effects.push_back({a});
    for (int a = 0; a < factors; ++a)
        for (int b = a + 1; b < factors; ++b) effects.push_back({a, b});
    std::vector<std::vector<int>> columns;
    for (const std::vector<int>& f : effects) columns.push_back(column(cells, f));
    auto name = [](const std::vector<int>& f) {
        std::string s;
        for (int x : f) s += (s.empty() ? "" : "x") + std::to_string(x);
        return s;
    };
    for (std::size_t i = 0; i < columns.size(); ++i) {
        int sum = 0;
        for (int v : columns[i]) sum += v;
        if (sum != 0)
            throw std::invalid_argument("the design is not balanced in effect " + name(effects[i]) +
                                        ": it is not a full two-level factorial or a regular fraction");
        for (std::size_t j = i + 1; j < columns.size(); ++j) {
            int dot = 0;
            for (std::size_t k = 0; k < cells.size(); ++k) dot += columns[i][k] * columns[j][k];
            if (dot != 0)
                throw std::invalid_argument("effects " + name(effects[i]) + " and " + name(effects[j]) +
                                            " are aliased: the fraction's resolution is below V");
        }
    }
    FactorialEffects out;
    for (const std::vector<int>& f : effects) (f.size() == 1 ? out.main : out.interactions).push_back(contrast(cells, f));
    return out;
}

}  // namespace hopperlab
