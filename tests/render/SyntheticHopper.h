#pragma once
// Synthetic scenes and plot data for the renderer's tests and benchmark:
// the default hourglass of sim/README.md, "Geometry" (12 m x 32 m box, 2 m neck at
// y = 16 m, walls at 30 degrees) holding a hexagonal heap of discs of radius
// 0.1585 m above the neck, a falling jet below it, and a made-up speed field.
// No simulation is involved, so the pictures are fixed.

#include <string>

#include "render/RenderApi.h"

namespace hopperlab::render::testing {

struct SyntheticScene {
    int particles = 414;
    double obstacleDiameter = 2.0;  // 0: no obstacle
    double obstacleHeight = 3.0;    // above the neck
    double time = 20.0;
    std::string caption;
};

SnapshotFrame syntheticHopperFrame(const SyntheticScene& scene);

// Flowrate against obstacle diameter for two hopper angles, with standard
// errors and each angle's no-obstacle flowrate as a reference line.
PlotSpec flowrateVersusDiameterPlot();

// One dot per band snapshot (V against rho), time averages as open circles,
// a bilinear fit and its breakpoint.
PlotSpec velocityDensityScatterPlot();

// Log-log: flowrate error |Q - Q_ref| against wall time per sample for two
// integrators, with error bars (the smallest reach below zero), the
// reference's standard error as a reference line and the production cost as
// a vertical marker.
PlotSpec errorVersusCostLogLogPlot();

// Semi-log (y): fraction of runs still flowing against time for two
// apertures, counts out of 10^4 runs with Poisson error bars (single counts
// reach zero, empty bins are zero and skipped), exponential fits (straight
// lines) and the one-run resolution as a reference line.
PlotSpec survivalSemiLogPlot();

}  // namespace hopperlab::render::testing
