#pragma once
#include <string>
#include <vector>

#include "experiment/Experiment.h"
#include "results/Statistics.h"

// What the error-against-cost study (`hopperlab accuracy`, studies/Accuracy.h)
// measured, for its report (figures/AccuracyReport.h).
namespace hopperlab {

// One (integrator, dt) of the error-against-cost study.
struct AccuracyRow {
    Integrator integrator = Integrator::VelocityVerlet;
    double dtFraction = 0.0;   // dt / t_c
    double dt = 0.0;           // s
    MeanError flowrate;        // over the samples, 1/s
    // Same seeds as the reference: mean over samples of Q - Q_ref, and its
    // standard error. Chaos decorrelates the trajectories within seconds,
    // so this is a statistical estimate, not a deterministic difference.
    double difference = 0.0, differenceError = 0.0;
    double wallPerSample = 0.0;       // s, one thread
    double restitutionError = 0.0;    // |e - e_analytic| / e_analytic, single collision
    double contactTimeError = 0.0;    // |t - t_c| / t_c, single collision
    bool failed = false;              // a guard stopped a sample
    bool reference = false;
};

// Standard error of the flowrate from the first `samples` samples over
// [warmup, duration], and what that cost.
struct SamplingRow {
    int samples = 0;
    double duration = 0.0;
    double stderror = 0.0;
    double wallSeconds = 0.0;
};

struct AccuracyReport {
    double collisionTime = 0.0;  // t_c, s
    std::vector<AccuracyRow> rows;
    std::vector<SamplingRow> sampling;
    std::string samplingFrom;    // which row the sampling study used
};

}  // namespace hopperlab
