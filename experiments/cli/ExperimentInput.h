#pragma once
#include <string>

#include "experiment/ExperimentLoader.h"

namespace hopperlab {

// The experiment a command's FILE argument names: the file, or with "-"
// the YAML read from standard input (for a generated experiment piped in,
// `... | hopperlab run -`). Errors name "<stdin>:line:col" then, and the
// default output folder is out/<name> as for a file.
Experiment loadExperimentArgument(const std::string& fileOrDash);

}  // namespace hopperlab
