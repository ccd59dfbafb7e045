#include "Probes.h"

#include <cmath>

#include "TimeStep.h"

namespace hopperlab {

BandSnapshot observeBand(const Particles& p, const Hopper& hopper, const BandDef& band) {
    const double y0 = hopper.neckHeight(), cx = hopper.centreX();
    const double halfWidth = 0.5 * hopper.def().neckWidth;
    int inside = 0;
    double sumVy = 0.0;
    for (int i = 0; i < p.size(); ++i) {
        if (std::fabs(p.y[i] - y0) <= band.halfHeight && std::fabs(p.x[i] - cx) <= halfWidth) {
            ++inside;
            sumVy += p.vy[i];
        }
    }
    const double area = 2.0 * band.halfHeight * hopper.def().neckWidth;
    return {inside / area, inside > 0 ? -sumVy / inside : NAN};
}

double bandSnapshotTime(const RunDef& run, int k) {
    return run.warmup + (k + 0.5) * (run.duration - run.warmup) / run.band.snapshots;
}

std::vector<long long> bandSnapshotSteps(const RunDef& run, double dt) {
    std::vector<long long> steps;
    for (int k = 0; k < run.band.snapshots; ++k) steps.push_back(stepsFor(bandSnapshotTime(run, k), dt));
    return steps;
}

}  // namespace hopperlab
