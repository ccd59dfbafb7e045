#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "experiment/Experiment.h"
#include "results/Fits.h"
#include "results/Statistics.h"

namespace hopperlab {

// The search behind `hopperlab optimize` (issue 4): the obstacle diameter or
// height with the highest flowrate, found with a fixed budget of simulated
// samples, and whether that obstacle beats no obstacle by more than two
// combined standard errors. No simulation here: the samples come from an
// Evaluator, the real one runs the DEM (OptimizeCommand.cpp), a test's is a
// noisy function.

// Simulate `count` samples, firstSample ... firstSample + count - 1, of the
// scene with the searched parameter at `value` (nullopt: no obstacle).
// `point` is the seed index: sample s of it has the seed
// sampleSeed(run.seed, point, s), so topping a point up continues its
// sequence and a rerun repeats every number.
struct EvaluationRequest {
    int point = 0;
    SweepValue value;
    int firstSample = 0;
    int count = 0;
};

// One vector of flowrates (1/s) per request, in order; NaN for a failed
// sample (which still counts against the budget). A batch is one round, so
// the evaluator may run all of it at once on several threads.
using Evaluator = std::function<std::vector<std::vector<double>>(const std::vector<EvaluationRequest>&)>;

struct OptimizeSettings {
    double lo = 1.0, hi = 3.0;  // the searched range, both ends included
    int budget = 64;            // samples in all, the no-obstacle reference included; never exceeded
    int samplesPerPoint = 4;    // samples of each new point (at least 2, for a standard error)
    double resolution = 0.0;    // the finest spacing worth resolving; 0: (hi - lo) / 40
    std::uint64_t bootstrapSeed = 1;
};

// The smallest budget that can work: a three-point grid and a reserve of
// 2 x samplesPerPoint for the final comparison.
int minimumBudget(int samplesPerPoint);

// How the budget is split, known before any sample runs.
struct OptimizePlan {
    int gridPoints = 0;      // the coarse grid over [lo, hi]
    double gridSpacing = 0.0;
    int reserve = 0;         // kept for the final comparison (best point and reference)
    double resolution = 0.0;
};
// Throws std::invalid_argument with what is wrong (range, budget, samples).
OptimizePlan planOptimize(const OptimizeSettings& settings);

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
constexpr double kVerdictSigmas = 2.0;
Verdict compareWithNoObstacle(const MeanError& best, const MeanError& none, double threshold = kVerdictSigmas);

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

// The search, deterministic for a deterministic evaluator:
//  1. grid: planOptimize's gridPoints evenly over [lo, hi], samplesPerPoint each;
//  2. refine: around the best mean so far, two new points at +- half the
//     last spacing, the spacing halved each round, while the spacing stays
//     at or above the resolution and the budget beyond the reserve allows;
//  3. sharpen: when the spacing reaches the resolution, samplesPerPoint more
//     for the best point and its two neighbours, while the budget allows;
//  4. confirm: the fitted optimum (the parabola's vertex, on the resolution
//     grid; the best point if the fit is not interior) and the no-obstacle
//     reference get half of what is left each, as fresh samples; the
//     verdict compares those two means, free of the selection's bias.
// `onRound` (may be empty) sees the result so far after every round.
OptimizeResult optimize(const OptimizeSettings& settings, const Evaluator& evaluate,
                        const std::function<void(const OptimizeResult&, const std::string& stage)>& onRound = {});

}  // namespace hopperlab
