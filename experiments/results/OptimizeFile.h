#pragma once
#include <string>

#include "results/OptimizeResult.h"
#include "results/OptimizeStudy.h"

namespace hopperlab {

// optimize.h5 (format_version 2; the layout is documented in README.md,
// "optimize"): the search's settings, verdict and provenance as
// root attributes, every evaluated point and each of its samples (flowrate,
// seed, wall time, failure). Written as results.h5 is (writePartialFile,
// then commitResults): a failure removes the partial file, leaves an
// earlier optimize.h5 as it was and throws std::runtime_error naming it.
void writeOptimizeFile(const std::string& path, const OptimizeStudy& study, const OptimizeResult& result);

}  // namespace hopperlab
