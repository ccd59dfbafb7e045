#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "experiment/Experiment.h"
#include "results/OptimizeResult.h"

namespace hopperlab {

// The search behind `hopperlab optimize`: the obstacle diameter or
// height with the highest flowrate, found with a fixed budget of simulated
// samples, and whether that obstacle beats no obstacle by more than two
// combined standard errors. No simulation here: the samples come from an
// Evaluator, the real one runs the DEM (OptimizeRounds.h), a test's is a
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

// The smallest budget that can work: a three-point grid and a reserve of
// 2 x samplesPerPoint for the final comparison.
int minimumBudget(int samplesPerPoint);

// Throws std::invalid_argument with what is wrong (range, budget, samples).
OptimizePlan planOptimize(const OptimizeSettings& settings);

// Verdict (OptimizeResult.h) says what the threshold means.
constexpr double kVerdictSigmas = 2.0;
Verdict compareWithNoObstacle(const MeanError& best, const MeanError& none, double threshold = kVerdictSigmas);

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
