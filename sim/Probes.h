#pragma once
#include <vector>

#include "Hopper.h"
#include "Particles.h"
#include "SceneDef.h"

namespace hopperlab {

// One look at the velocity-density band at the neck (sim/README.md, "Measurements"): the
// rectangle |y - y0| <= halfHeight, |x - Lx/2| <= W/2.
struct BandSnapshot {
    double density = 0.0;   // particle centres inside / band area, 1/m^2
    // Mean downward velocity of those particles, -<v_y> (m/s), positive for
    // flow through the neck; NaN when the band is empty.
    double velocity = 0.0;
};

BandSnapshot observeBand(const Particles& p, const Hopper& hopper, const BandDef& band);

// The steps at which the band is observed: `count` evenly spaced times at the
// middle of equal slices of the measured window [warmup, duration].
std::vector<long long> bandSnapshotSteps(const RunDef& run, double dt);

// The simulated time of band snapshot k: warmup + (k + 1/2) window / K,
// the K snapshots spread evenly over the measured window.
double bandSnapshotTime(const RunDef& run, int k);

}  // namespace hopperlab
