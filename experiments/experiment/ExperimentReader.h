#pragma once
#include <yaml-cpp/yaml.h>

#include <string>

#include "experiment/Experiment.h"

namespace hopperlab {

// The experiment that the file's one YAML document describes: every field
// checked as it is read, with its place kept in Experiment::marks. The
// checks that need the whole scene at each sweep point come after
// (validatePoints, validateOutputs). Throws InputError naming `sourceName`.
Experiment readExperiment(const YAML::Node& root, const std::string& sourceName);

}  // namespace hopperlab
