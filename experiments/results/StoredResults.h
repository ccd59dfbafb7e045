#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "experiment/Experiment.h"
#include "execution/Runner.h"

namespace hopperlab {

// A run's measurements as results.h5 stores them: what the analysis, the
// plots, report.md and `hopperlab export` work from. `run` builds it once in
// memory (storedResultsOf) and writes the file, the figures and the report
// from it; `plot` and `export` read it back (readResults, ResultsFile.h),
// and ResultsRoundTrip.* checks that the two are the same, so `plot`
// redraws exactly what `run` drew.
struct StoredResults {
    Experiment experiment;  // parsed from the file's `experiment` attribute
    int points = 0, samples = 0, snapshots = 0;
    std::vector<double> flowrateMean, flowrateStderr;  // [P], 1/s
    std::vector<double> flowrateSamples;               // [P * S], NaN for failed samples
    std::vector<double> aperture, clearAperture;       // [P], m: nominal and to the walls' surface
    std::vector<double> apertureOverD;                 // [P]
    std::vector<double> bandDensity, bandVelocity;     // [P * S * K]
    std::vector<double> bandDensityMean, bandVelocityMean, hydrodynamicFlowrate;  // [P]
    std::vector<int> failed;                           // [P * S], 1 where a guard stopped the sample
    std::vector<std::string> failure;                  // [P * S], the guard's message, else empty
    std::vector<std::uint64_t> seeds;                  // [P * S]; empty in files older than /samples/seed
    std::vector<double> snapshotTimes;                 // [K], s: when each band snapshot was taken
    // [P * S * K]: the discharge curve N(t) at the band snapshots, -1 where
    // missing; empty in files older than /samples/refills.
    std::vector<long long> refillsAtSnapshot;
    // What the run cost: the wall time of the command that completed the
    // file (a resumed run counts only its own part) on `jobs` threads, and
    // each sample's own wall time on one thread ([P * S], s). NaN, 0 and
    // empty in files that do not hold them.
    double wallSeconds = NAN;
    int jobs = 0;
    std::vector<double> sampleWallSeconds;
    double neckWidth(int point) const { return experiment.sceneAt(point).hopper.neckWidth; }
};

// The stored form of a run's result: the experiment parsed back from its
// resolved YAML, the per-point summaries (Statistics.h) and every sample's
// numbers, NaN (or -1 for the discharge curve) where a sample failed.
// Throws std::runtime_error if the resolved experiment does not load.
StoredResults storedResultsOf(const Experiment& experiment, const ExperimentResult& result);

}  // namespace hopperlab
