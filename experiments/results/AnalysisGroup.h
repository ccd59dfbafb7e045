#pragma once
#include <hdf5.h>

#include "results/Analysis.h"

namespace hopperlab {

// /analysis: the fits and optima of analyzeResults (experiments/README.md, "Results
// file"), as tables: one row per fitted group, its swept values under
// sweep/<parameter>.
// Shared by the run's results.h5 and `plot`'s rewrite of it (ResultsFile.h).
void writeAnalysisGroup(hid_t file, const ResultsAnalysis& analysis);

}  // namespace hopperlab
