#pragma once
#include <cstdint>
#include <vector>

namespace hopperlab {

// Every local maximum of a curve sampled at ascending x with per-sample
// values (sample s of point i at values[i][s], NaN for a failed sample): a
// point whose mean is above the means of both its neighbours. The ends are
// never local peaks, since one side is not measured. The literature calls
// the obstacle's effect a local flowrate peak (experiments/study/README.md,
// "Against the published study"), which the global best misses when the curve rises at
// an end of the scan.
//
// Errors are spreads over bootstrap resamples of the samples within each
// point (the same resampling as estimatePeak), so they carry the noise of
// all three points. A peak chosen from the same samples is biased upward:
// its height is a best of several noisy means. Re-measure it with fresh
// seeds before calling it a gain (experiments/study/README.md, "The verdict factorial").
struct LocalPeak {
    int index = -1;                              // into x
    double x = 0.0;                              // x[index], the peak point's own value
    double location = 0.0, locationError = 0.0;  // vertex of the parabola through the three points
    double value = 0.0, valueError = 0.0;        // the point's mean and its bootstrap spread
    // Height above the higher neighbour's mean, and its bootstrap spread.
    double prominence = 0.0, prominenceError = 0.0;
    // Is it a peak at all: prominence > 2 prominenceError (one-sided 2.3%
    // false-positive rate for a flat curve with normal noise)?
    bool significant() const { return prominence > 2.0 * prominenceError; }
};
std::vector<LocalPeak> findLocalPeaks(const std::vector<double>& x, const std::vector<std::vector<double>>& values,
                                      int resamples = 400, std::uint64_t seed = 1);

}  // namespace hopperlab
