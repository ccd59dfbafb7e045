#pragma once
#include <string>

#include "execution/OutputPlan.h"
#include "experiment/Experiment.h"

namespace hopperlab {

// Everything `hopperlab run` will write into `outDir` for `experiment`
// (read from `experimentFile`), as one plan to check before the simulation
// starts, so that a refusal replaces nothing: no link, folder or device
// where a file belongs, no output over the experiment file, and no results
// file or journal of another run (a replay into the whole run's folder,
// another experiment's journal, which --fresh would discard). `check` runs
// the same plan, so that what it says of the run is what the run does.
OutputPlan runOutputPlan(const std::string& experimentFile, const std::string& outDir, const Experiment& experiment);

}  // namespace hopperlab
