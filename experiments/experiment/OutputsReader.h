#pragma once
#include <yaml-cpp/yaml.h>

#include "experiment/Experiment.h"
#include "experiment/FieldReader.h"

namespace hopperlab {

// The `outputs:` section: the results file, snapshots, trajectories, panels
// and plots, each field checked on its own. Checks against the run and the
// sweep come later (validateOutputs), as the command line may change them.
void readOutputs(const FieldReader& r, const YAML::Node& node, OutputsDef& out);

}  // namespace hopperlab
