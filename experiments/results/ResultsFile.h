#pragma once
#include <string>

#include "results/Analysis.h"
#include "experiment/Experiment.h"
#include "execution/Runner.h"
#include "results/StoredResults.h"

namespace hopperlab {

// The root attribute `format_version` of what writeResults writes: what
// readers may rely on, bumped when a path, a type or the storage changes
// (experiments/README.md, "Results file"). readResults reads it and every
// earlier one (format 1 had no such attribute).
constexpr long long kResultsFormatVersion = 3;

// results.h5 (with Hdf5Writing.h, the helpers it shares with optimize.h5 in
// OptimizeFile.cpp and the H5MD trajectories in H5mdTrajectory.cpp;
// nothing else touches HDF5). The layout is documented in
// experiments/README.md ("Results file"). The file is written under a temporary name in the same
// folder and renamed into place only when complete, so an interrupted run
// never leaves a file that looks finished; the root attribute `complete`
// is 1 in every renamed file. Throws std::runtime_error on a write error,
// leaving any earlier file at `path` untouched.
void writeResults(const std::string& path, const Experiment& experiment,
                  const ExperimentResult& result);

// writeResults in two halves, for a run that draws figures in between and
// must not replace an earlier file if they fail: the complete file, synced
// to disk, under `path + ".partial"` (returned; removed again on an error,
// whose message names `path` and the system's reason, e.g. "No space left
// on device"), then its rename into place. `stored` and `analysis` are
// the run's own (storedResultsOf, analyzeResults), which its figures and
// report use too: one summary and one analysis per run.
std::string writeResultsPartial(const std::string& path, const Experiment& experiment,
                                const ExperimentResult& result, const StoredResults& stored,
                                const ResultsAnalysis& analysis);
void commitResults(const std::string& partial, const std::string& path);

// Reads a complete results file back. Throws std::runtime_error naming the
// file and what is missing (an unfinished file has no `complete` attribute).
StoredResults readResults(const std::string& path);

}  // namespace hopperlab
