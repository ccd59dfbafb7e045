#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "Fits.h"
#include "StoredResults.h"

namespace hopperlab {

// The headline numbers a reader sets beside the published study, per group
// of sweep points (all axes but the obstacle's): the flowrate without an
// obstacle; the best flowrate over D (or H) and where it is, with bootstrap
// errors, and the aperture A/d there; the zone breakpoints of the band's V
// and rho; the critical density of the bilinear V(rho).
struct OptimumSummary {
    std::string group;        // "θ = 30°"
    std::string parameter;    // "obstacle.diameter"
    double noObstacle = NAN, noObstacleError = NAN;  // 1/s
    double best = NAN, bestError = NAN;              // 1/s, the fitted peak
    double location = NAN, locationError = NAN;      // m
    double apertureOverD = NAN, apertureOverDError = NAN;
    bool interior = false;    // false: the best value sits at an end of the range
    // Does the best obstacle beat no obstacle by more than the combined error?
    bool beatsNoObstacle() const;
};

std::vector<OptimumSummary> summarizeOptima(const StoredResults& results);

// The bilinear V(rho) over every band snapshot with a velocity (a
// non-empty band); its breakpoint is the critical density. Shared by the
// velocity-density plot and report.md.
struct VelocityDensityFit {
    PiecewiseLinearFit fit;
    std::size_t snapshots = 0;
    double densityMin = 0.0, densityMax = 0.0;  // the range of rho it was fitted over
};
VelocityDensityFit fitVelocityDensity(const StoredResults& results);

// Writes report.md beside the results: the figures (PNG links) and the
// headline numbers. Returns the file name.
std::string writeRunReport(const StoredResults& results, const std::vector<std::string>& figures,
                           const std::string& outDir);

}  // namespace hopperlab
