#pragma once
#include <vector>

#include "sim/Sample.h"

namespace hopperlab {

// Mean and standard error sigma / sqrt(s) over the samples that did not fail
// (sigma: the sample standard deviation, with s - 1).
struct MeanError {
    double mean = 0.0;
    double stderror = 0.0;
    int count = 0;
};
MeanError meanAndError(const std::vector<double>& values);

// What the samples cost on one thread each (warm-up included), over the
// samples that were timed: a NaN is a sample read back without timing.
struct SampleTime {
    double seconds = 0.0;
    int timed = 0;
    void add(double wallSeconds);
    SampleTime& operator+=(const SampleTime& other);
    double perSample() const { return timed ? seconds / timed : 0.0; }
};
SampleTime sampleTime(const std::vector<double>& wallSeconds);

struct PointSummary {
    MeanError flowrate;      // 1/s
    double bandDensity = 0.0;   // time and sample average, 1/m^2
    double bandVelocity = 0.0;  // m/s, positive downward
    double hydrodynamicFlowrate = 0.0;  // J = rho V W, 1/s
    int failed = 0;
    SampleTime time;            // the samples' own wall time, summed
};
PointSummary summarize(const std::vector<SampleResult>& samples, double neckWidth);

// Samples needed for a standard error `target`, from the scatter seen so far
// (the error falls as 1/sqrt(samples)).
int samplesForError(const MeanError& m, double target);

}  // namespace hopperlab
