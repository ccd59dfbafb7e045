#pragma once
// Results made up by hand for the tiny experiment (TinyExperiment.h), with a
// failed sample (its message holds a comma and quotes) and empty-band
// snapshots (NaN velocity): the oracle of the results-file round trip and
// of the CSV export, no simulation involved.
#include <cmath>

#include "sim/Hopper.h"
#include "execution/Runner.h"
#include "sim/TimeStep.h"

namespace hopperlab::testing {

constexpr int kP = 2, kS = 3, kK = 20;

inline double flowrateOf(int k, int j) { return 10.0 + 5.0 * k + 1.5 * j + 0.125 * j * j; }
inline double densityOf(int k, int j, int b) { return 1.0 + 0.25 * b + k + 0.5 * j; }
inline double velocityOf(int k, int j, int b) { return b % 7 == 3 ? NAN : 0.5 + 0.125 * b - j - 0.25 * k; }
inline long long refillsOf(int k, int j, int b) { return 3 * b + 7 * k + j; }
inline bool failedSample(int k, int j) { return k == 1 && j == 1; }

inline ExperimentResult madeUpResult(const Experiment& e) {
    ExperimentResult r;
    r.jobs = 2;
    r.wallSeconds = 12.5;
    for (int k = 0; k < kP; ++k) {
        PointResult p;
        p.scene = e.sceneAt(k);
        p.label = e.pointLabel(k);
        p.aperture = Hopper(p.scene.hopper).aperture();
        p.clearAperture = Hopper(p.scene.hopper).clearAperture();
        p.dt = resolveTimeStep(p.scene, e.run);
        for (int j = 0; j < kS; ++j) {
            SampleResult s;
            s.wallSeconds = 1.0 + j;
            if (failedSample(k, j)) {
                s.failed = true;
                s.failure = "overlap, \"deep\", at t = 2 s";
            } else {
                s.flowrate = flowrateOf(k, j);
                for (int b = 0; b < kK; ++b) {
                    s.bandDensity.push_back(densityOf(k, j, b));
                    s.bandVelocity.push_back(velocityOf(k, j, b));
                    s.refillsAtSnapshot.push_back(refillsOf(k, j, b));
                }
            }
            p.samples.push_back(s);
        }
        r.points.push_back(p);
    }
    return r;
}

}  // namespace hopperlab::testing
