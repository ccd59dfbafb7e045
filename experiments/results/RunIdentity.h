#pragma once
#include <string>

#include "experiment/Experiment.h"

namespace hopperlab {

// Whose run the results file at `path` records, for a run about to replace
// it: "" when it is an earlier results file of the same run (the same
// experiment name, and a replay of the same point and sample, or no replay
// on both sides), which a rerun replaces as it always has; else why it is
// another's ("it holds the results of the whole run 'default'; a replay of
// one sample writes elsewhere"), which the run refuses to replace. A file
// that is not a results file at all (an optimize file, a trajectory) is
// another's too.
std::string resultsOfAnotherRun(const std::string& path, const Experiment& run);

// The same for the file of a search (optimize.h5) about to be replaced: ""
// when it is of the same experiment name over the same `parameter`
// ("obstacle.diameter"), else why it is another's.
std::string searchOfAnotherExperiment(const std::string& path, const Experiment& search, const std::string& parameter);

}  // namespace hopperlab
