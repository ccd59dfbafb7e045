#pragma once
#include <string>

#include "experiment/Experiment.h"
#include "figures/PlotWriter.h"
#include "results/Analysis.h"

namespace hopperlab {

// The three figures of an optimum_vs plot, from the analysis's optima
// against x: the best flowrate over each obstacle dimension and the
// flowrate without obstacle (<file>_flowrate.png); the optimal dimension
// (_location); A/d there (_aperture). Errors: bootstrap over samples
// (best, where), standard error of the mean (no obstacle).
void drawOptimum(const PlotOutputs& plot, const ResultsAnalysis& analysis, const std::string& file, PlotWriter& out);

}  // namespace hopperlab
