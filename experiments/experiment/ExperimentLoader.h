#pragma once
#include <string>

#include "experiment/EnumNames.h"
#include "experiment/Experiment.h"
#include "experiment/ResolvedYaml.h"
#include "experiment/Validation.h"

// The only place that reads YAML: the raw text is checked (TextCheck.h),
// the document read field by field (ExperimentReader.h), then the checks
// that span fields are made (Validation.h). This header is the loader's
// face: it brings along what callers use with it, RunOverrides,
// validatePoints, resolvedYaml and the enum names.
namespace hopperlab {

// The experiment in the file at `path`. Every bad input throws InputError
// naming the file, line, column and field path, before any work starts.
Experiment loadExperiment(const std::string& path);
// The same for text already read, named `sourceName` in errors.
Experiment parseExperiment(const std::string& text, const std::string& sourceName);

}  // namespace hopperlab
