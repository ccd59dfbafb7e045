#pragma once
#include <cstdint>
#include <vector>

namespace hopperlab {

// A continuous piecewise-linear ("multilinear") function with fitted
// breakpoints: y = a + b x + sum_k c_k max(0, x - beta_k). For fixed
// breakpoints this is linear least squares (Eigen); the breakpoints are
// found by a grid search over the data range followed by golden-section
// refinement of each in turn. Each zone keeps at least two data points.
//
// Each breakpoint's standard error comes from the profile of the residual
// sum of squares: with the other breakpoints held and the linear terms
// refitted, the half-width of the interval where the (weighted) RSS rises
// by T above its minimum, T = max(1, chi^2 / dof) with weights 1/sigma^2
// (the chi^2 rule, widened when the fit is worse than the errors say),
// T = RSS / dof with equal weights (sigma estimated from the scatter). It
// treats the points as independent. Where the interval meets the end of
// the data or a zone of two points, that side stops there, and the
// breakpoint is not resolved: the data do not bound it on that side (a
// break at the edge of the data, or a curve with no break in it).
struct PiecewiseLinearFit {
    bool ok = false;
    std::vector<double> breakpoints;  // ascending
    std::vector<double> breakpointErrors;  // one per breakpoint; NaN with no degree of freedom left, 0 for exact data
    // One per breakpoint: the RSS rose by T on both sides within the data
    // (true for exact data, false with no degree of freedom left).
    std::vector<bool> breakpointResolved;
    std::vector<double> slopes;       // one per zone (breakpoints + 1)
    double intercept = 0.0;           // a
    double residualSumOfSquares = 0.0;
    int points = 0;                   // data points used
    double at(double x) const;
};

// weights: empty for equal weights, else 1/sigma^2 per point.
PiecewiseLinearFit fitPiecewiseLinear(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::vector<double>& weights, int breakpoints);

// The maximum of a curve sampled at x with per-sample values (sample s of
// point i at values[i][s], NaN for a failed sample): a parabola through the
// best mean and its neighbours gives the location; a bootstrap over samples
// (resampled with replacement within each point, `resamples` times) gives
// its standard deviation. `interior` is false when the best mean sits at an
// end of the range (the optimum may lie outside it).
struct PeakEstimate {
    bool ok = false;
    bool interior = false;
    double location = 0.0, locationError = 0.0;
    double value = 0.0, valueError = 0.0;  // the parabola's maximum and its bootstrap spread
};
PeakEstimate estimatePeak(const std::vector<double>& x, const std::vector<std::vector<double>>& values,
                          int resamples = 400, std::uint64_t seed = 1);

}  // namespace hopperlab
