#pragma once
#include <string>

#include "experiment/Experiment.h"
#include "figures/PlotWriter.h"
#include "results/Analysis.h"
#include "results/StoredResults.h"

namespace hopperlab {

// The velocity_density plot: the band velocity against the band density,
// one translucent dot per snapshot (in each scene's colour while every
// scene has its own, else grey), each scene's time average as a marker, and
// the analysis's bilinear fit with its critical density when it converged.
void drawVelocityDensity(const PlotOutputs& plot, const StoredResults& results, const ResultsAnalysis& analysis,
                         const std::string& file, PlotWriter& out);

}  // namespace hopperlab
