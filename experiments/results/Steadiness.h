#pragma once
#include <cmath>
#include <vector>

#include "results/StoredResults.h"

namespace hopperlab {

// A point whose flowrate still drifts over the measured window is not
// measured yet: most often run.warmup was too short (a 1 s warm-up of the
// default scene counts the hopper filling up). Each sample's discharge
// curve N(t) at the band snapshots gives its flowrate over the first and
// over the second half of the window; their difference, paired per sample,
// is tested against its standard error over the samples.
constexpr double kSteadinessSigmas = 3.0;

struct SteadinessCheck {
    int point = 0;
    int samples = 0;           // samples with a whole discharge curve
    double firstHalf = NAN;    // mean flowrate over the window's first half, 1/s
    double secondHalf = NAN;   // and over its second half
    double difference = NAN;   // second - first, mean over samples, 1/s
    double stderror = NAN;     // its standard error over the samples
    // Tested at all: two samples or more, three snapshots or more.
    bool tested() const { return std::isfinite(stderror); }
    // Drifts by more than kSteadinessSigmas standard errors. For a steady
    // point the false-alarm rate is that of Student's t with samples - 1
    // degrees of freedom beyond +-3: 2.0% at 8 samples, 0.9% at 16, 0.5% at 32.
    bool drifts() const {
        return tested() && (std::fabs(difference) > kSteadinessSigmas * stderror || (stderror == 0 && difference != 0));
    }
};

// One check per point (empty for a file without discharge curves).
std::vector<SteadinessCheck> checkSteadiness(const StoredResults& results);

}  // namespace hopperlab
