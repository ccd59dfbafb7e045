#pragma once
#include <string>

#include "experiment/Experiment.h"

namespace hopperlab {

// The experiment with every default filled in, as YAML: what actually ran.
// results.h5 stores it, and parseExperiment reads it back.
std::string resolvedYaml(const Experiment& experiment);

}  // namespace hopperlab
