#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "experiment/Experiment.h"
#include "results/Fits.h"
#include "results/Statistics.h"

namespace hopperlab {

// What `hopperlab optimize`'s search (studies/Optimize.h) is asked and
// finds: here, below the search, so that optimize.h5 (OptimizeFile.h) and
// the figures and report (figures/OptimizeFigures.h) can be written from it.

struct OptimizeSettings {
    double lo = 1.0, hi = 3.0;  // the searched range, both ends included
    int budget = 64;            // samples in all, the no-obstacle reference included; never exceeded
    int samplesPerPoint = 4;    // samples of each new point (at least 2, for a standard error)
    double resolution = 0.0;    // the finest spacing worth resolving; 0: (hi - lo) / 40
    std::uint64_t bootstrapSeed = 1;
};

// How the budget is split, known before any sample runs.
struct OptimizePlan {
    int gridPoints = 0;      // the coarse grid over [lo, hi]
    double gridSpacing = 0.0;
    int reserve = 0;         // kept for the final comparison (best point and reference)
    double resolution = 0.0;
};

struct EvaluatedPoint {
    int point = 0;            // seed index; 0 is the no-obstacle reference
    SweepValue value;         // nullopt: no obstacle
    std::string stage;        // "grid", "refine 1", ..., "sharpen 1", ..., "confirm", "reference"
    std::vector<double> flowrates;  // one per sample, NaN when it failed
    MeanError flowrate() const { return meanAndError(flowrates); }
};

// Best against no obstacle: difference, combined standard error
// sqrt(se_best^2 + se_none^2), the difference in those units, and whether
// it exceeds `threshold` combined standard errors (default 2). With no true
// difference that happens by chance at a rate of P(Z > 2) = 2.3% for
// normal means, up to P(T > 2) = 4.6% for the t distribution of two means
// of 4 samples each (6 degrees of freedom): the false-positive rate of the
// "beats no obstacle" verdict. At one standard error it would be 16-18%.
struct Verdict {
    double difference = NAN;     // 1/s
    double combinedError = NAN;  // 1/s
    double sigmas = NAN;         // difference / combinedError
    bool beats = false;
};

struct OptimizeResult {
    std::vector<EvaluatedPoint> points;  // in the order first evaluated
    int reference = -1;                  // index into points: the no-obstacle run
    int best = -1;                       // index into points: the confirmed best obstacle
    // The parabola through the best mean and its neighbours (Fits.h), with
    // bootstrap errors over samples, over every obstacle point at the end.
    PeakEstimate peak;
    // The optimum lies inside the range: the best mean is not at an end and
    // the fitted vertex is more than half the resolution from both ends.
    bool interior = false;
    // Q of the best obstacle over its confirmation samples only (fresh, not
    // the ones that chose it, which favour it), and of no obstacle over as many.
    MeanError bestFlowrate, referenceFlowrate;
    int confirmFrom = 0;  // the best point's first confirmation sample
    Verdict verdict;
    OptimizePlan plan;
    int samplesUsed = 0;
    int budget = 0;
    int refinements = 0;  // zoom rounds
    int sharpenings = 0;  // rounds that added samples to the best point and its neighbours
};

}  // namespace hopperlab
