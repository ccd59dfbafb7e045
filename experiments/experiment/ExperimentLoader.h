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

// Flowrates from elsewhere (a published study) for the figures of
// `hopperlab angles`, from a YAML map of up to three lists of
// {label, flowrate, error, x} (the `references` of a plot, Experiment.h):
// `optimum` on the flowrate-against-angle figure and `gain` on the
// gain-against-angle one (x: the hopper angle in degrees), `aperture` on
// the flowrate-against-A/d figures (x: A/d). Bad input throws InputError as
// loadExperiment does.
struct ReferenceSet {
    std::vector<ReferenceFlowrate> optimum, gain, aperture;
};
ReferenceSet loadReferenceSet(const std::string& path);
ReferenceSet parseReferenceSet(const std::string& text, const std::string& sourceName);

}  // namespace hopperlab
