#pragma once
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "results/BandWindows.h"
#include "results/Fits.h"
#include "results/LocalPeaks.h"
#include "results/Statistics.h"
#include "results/Steadiness.h"
#include "results/StoredResults.h"

namespace hopperlab {

// What a run's numbers say, computed from the stored results alone by
// analyzeResults(): report.md, the plots and /analysis in results.h5 all
// take it from there, so the three never disagree.

// Points that share the values of every axis not excluded: one curve of a
// plot, one row of the analysis.
struct PointGroup {
    std::string label;      // "θ = 30°"; "" when nothing is left to tell groups apart
    std::string reference;  // the label without "D varied" parts: for its no-obstacle line
    std::vector<int> points;
};
// With `x` given, the axis of x is left out of the label and a point joins
// only when its own axis or union member sets x, or when it has no obstacle
// and x is an obstacle dimension (its reference line): along a union, the
// points of the other members are not on an x curve. A union whose
// parameters are all excluded labels its points "D varied" and the like.
std::vector<PointGroup> groupPoints(const Experiment& e, const std::set<std::string>& excluded,
                                    const std::string& x = "");

// Mean and standard error over samples of each sample's time average of a
// band quantity ([P, S, K] data).
MeanError bandAverage(const StoredResults& r, const std::vector<double>& data, int point);

// The best flowrate over one obstacle dimension (D or H) for one group of
// points (all other swept values shared), beside the flowrate without an
// obstacle; the best is the maximum of a parabola through the best mean
// and its neighbours, its errors the spread over bootstrap resamples of
// the samples (estimatePeak), and A/d is taken there.
constexpr int kOptimumResamples = 400;
struct OptimumSummary {
    std::string group;        // "θ = 30°"
    std::string parameter;    // "obstacle.diameter"
    std::string held;         // the other obstacle dimension there, "H = 3 m" ("" when it varies)
    // Per swept parameter (ResultsAnalysis::parameters): the value every
    // point of the curve shares; NaN for the optimised one or one that varies.
    std::vector<double> shared;
    int points = 0;           // obstacle points on the curve
    double noObstacle = NAN, noObstacleError = NAN;  // 1/s
    double best = NAN, bestError = NAN;              // 1/s, the fitted peak
    double location = NAN, locationError = NAN;      // m
    double apertureOverD = NAN, apertureOverDError = NAN;
    bool interior = false;    // false: the best value sits at an end of the range
    // Does the best obstacle beat no obstacle by more than the combined error?
    bool beatsNoObstacle() const;
    // Every local maximum of the curve's means (findLocalPeaks), ascending in x.
    std::vector<LocalPeak> localPeaks;
    // Does this peak's flowrate beat no obstacle by more than the combined
    // standard error sqrt(se_peak^2 + se_none^2)?
    bool peakBeatsNoObstacle(const LocalPeak& peak) const;
};

// Continuous three-zone linear fits with fitted breakpoints of the band's
// V and rho against one swept parameter, one per group (the band plot's
// curves), weighted by 1/stderr^2 of the point means.
constexpr int kBandBreakpoints = 2;
struct ZoneFit {
    std::string group;
    std::vector<double> shared;  // as in OptimumSummary
    PiecewiseLinearFit fit;      // ok == false with too few points
};
struct ZoneAnalysis {
    std::string parameter;       // x
    // One per group of groupPoints(e, {x}, x) that has a point to fit, in that order.
    std::vector<ZoneFit> velocity, density;
};

// The bilinear V(rho) over the points' time averages of the band (one per
// scene, weighted by 1 / stderr^2 of V), as the published Fig. 4(d) traces
// V(rho) along a scan over D; its breakpoint is the critical density. It
// needs kVelocityDensityMinPoints points with band data (fit.ok is false
// with fewer). Within one scene the windowed averages (BandWindows.h) show
// the flow's fluctuations around its point, which the figure draws; pooled
// over scenes whose mean V differs they would fit the difference between
// the scenes, not a V(rho).
constexpr int kVelocityDensityMinPoints = 4;
struct VelocityDensityFit {
    PiecewiseLinearFit fit;
    int points = 0;                             // time averages fitted
    BandWindows windows;                        // the cloud the figure draws, and the snapshots behind it
    double densityMin = 0.0, densityMax = 0.0;  // the range of rho fitted over
};

struct ResultsAnalysis {
    std::vector<std::string> parameters;  // every swept parameter: the columns of each `shared`
    std::vector<OptimumSummary> optima;   // per obstacle dimension swept, per group
    // Against every swept obstacle dimension and the x of each band plot;
    // empty without band snapshots.
    std::vector<ZoneAnalysis> zones;
    VelocityDensityFit velocityDensity;   // fit.ok == false without band data
    std::vector<SteadinessCheck> steadiness;  // per point; empty without discharge curves
    const ZoneAnalysis* zonesAgainst(const std::string& parameter) const;
};

ResultsAnalysis analyzeResults(const StoredResults& results);

// The points none of whose samples gave a flowrate (every sample failed):
// the plots and report.md say so rather than draw or fit them.
std::vector<int> pointsWithoutValidSample(const StoredResults& results);
// "no valid sample at 2 of 3 points" ("" when every point has one).
std::string noValidSampleNote(const StoredResults& results);

// Parts of it, for callers that need one.
std::vector<OptimumSummary> summarizeOptima(const StoredResults& results);
VelocityDensityFit fitVelocityDensity(const StoredResults& results);

}  // namespace hopperlab
