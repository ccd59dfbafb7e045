#pragma once
#include <yaml-cpp/yaml.h>

#include "experiment/Experiment.h"
#include "experiment/FieldReader.h"

namespace hopperlab {

// The `outputs:` section: the results file, snapshots, trajectories, panels
// and plots, each field checked on its own. Checks against the run and the
// sweep come later (validateOutputs), as the command line may change them.
void readOutputs(const FieldReader& r, const YAML::Node& node, OutputsDef& out);

// A non-empty list of reference flowrates ({label, flowrate, error, x}), as
// a plot's `references` takes them (PlotOutputs) and a reference file holds
// them (ExperimentLoader.h, loadReferenceSet).
std::vector<ReferenceFlowrate> readReferenceFlowrates(const FieldReader& r, const YAML::Node& n,
                                                      const std::string& path);

}  // namespace hopperlab
