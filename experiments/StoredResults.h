#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "Experiment.h"

namespace hopperlab {

// What the plots and `hopperlab export` need, as read back from results.h5:
// the figures are always drawn from the file, so `hopperlab plot` redraws
// exactly what `run` drew.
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
    double neckWidth(int point) const { return experiment.sceneAt(point).hopper.neckWidth; }
};

}  // namespace hopperlab
