#pragma once
#include <string>
#include <vector>

#include "figures/PlotWriter.h"
#include "results/VerdictFactorial.h"

namespace hopperlab {

// The figures of `hopperlab factorial` (FactorialReport.h), each drawn by
// `plots` into its folder under `name`; each throws std::runtime_error when
// the figure cannot be drawn or written.

// Every main effect and the interactions beyond two standard errors on G_D,
// one marker each at x = its number, +- its standard error; `held` names
// the factors held over the cells ("" when every factor varies).
void drawEffectsOnGain(PlotWriter& plots, const FactorialEffects& e, const std::string& held, const std::string& name);
// The interaction x on G_D: the mean gain against its first factor's two
// levels, one line per level of the second.
void drawLargestInteraction(PlotWriter& plots, const std::vector<GainCell>& cells, const Effect& x,
                            const std::string& name);

}  // namespace hopperlab
