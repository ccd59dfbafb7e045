#pragma once
#include <string>
#include <vector>

#include "experiment/Experiment.h"
#include "results/AccuracyResult.h"

namespace hopperlab {

// Runs the study described by experiment.accuracy on `jobs` threads.
AccuracyReport runAccuracyStudy(const Experiment& experiment, int jobs, bool progress);

}  // namespace hopperlab
