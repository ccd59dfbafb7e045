#pragma once
#include <cstdio>

#include "experiment/Experiment.h"
#include "execution/Runner.h"

namespace hopperlab {

// The table printed at the end of a run: per point, A/d, Q +- standard
// error, J, samples used and failed, and the cost.
void printSummaryTable(std::FILE* out, const Experiment& e, const ExperimentResult& r);

}  // namespace hopperlab
