#include "results/LocalPeaks.h"

#include <algorithm>
#include <cmath>

#include "sim/Random.h"

namespace hopperlab {

namespace {

double meanOf(const std::vector<double>& v) {
    double s = 0.0;
    int n = 0;
    for (double q : v)
        if (std::isfinite(q)) s += q, ++n;
    return n ? s / n : NAN;
}

// Vertex of the parabola through (x0, y0), (x1, y1), (x2, y2), clamped to
// [x0, x2]; x1 when the three are collinear.
double vertex(double x0, double y0, double x1, double y1, double x2, double y2) {
    const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
    const double curvature = (d12 - d01) / (x2 - x0);
    if (!(curvature < 0.0)) return x1;
    // y = y1 + d (x - x1) + c (x - x1)^2 with d the slope at x1.
    const double slope = d01 + curvature * (x1 - x0);
    return std::clamp(x1 - slope / (2.0 * curvature), x0, x2);
}

struct Shape {
    double location, value, prominence;
};
Shape shapeAt(const std::vector<double>& x, const std::vector<double>& m, int i) {
    return {vertex(x[i - 1], m[i - 1], x[i], m[i], x[i + 1], m[i + 1]), m[i], m[i] - std::max(m[i - 1], m[i + 1])};
}

double spread(double sum, double sum2, int n) {
    return n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : NAN;
}

}  // namespace

std::vector<LocalPeak> findLocalPeaks(const std::vector<double>& x, const std::vector<std::vector<double>>& values,
                                      int resamples, std::uint64_t seed) {
    std::vector<double> m;
    for (const auto& v : values) m.push_back(meanOf(v));
    std::vector<LocalPeak> peaks;
    for (int i = 1; i + 1 < int(x.size()); ++i) {
        if (!(m[i] > m[i - 1] && m[i] > m[i + 1])) continue;  // NaN neighbours never make a peak
        const Shape s = shapeAt(x, m, i);
        peaks.push_back({i, x[i], s.location, 0.0, s.value, 0.0, s.prominence, 0.0});
    }
    if (peaks.empty()) return peaks;
    Random rng(seed);
    struct Sums {
        double l = 0, l2 = 0, v = 0, v2 = 0, p = 0, p2 = 0;
        int n = 0;
    };
    std::vector<Sums> sums(peaks.size());
    std::vector<double> drawn(values.size());
    for (int r = 0; r < resamples; ++r) {
        // Resample every point, so one draw serves every peak.
        for (std::size_t i = 0; i < values.size(); ++i) {
            double s = 0.0;
            int n = 0;
            for (std::size_t k = 0; k < values[i].size(); ++k) {
                const double q = values[i][rng.below(values[i].size())];
                if (std::isfinite(q)) s += q, ++n;
            }
            drawn[i] = n ? s / n : NAN;
        }
        for (std::size_t k = 0; k < peaks.size(); ++k) {
            const Shape s = shapeAt(x, drawn, peaks[k].index);
            if (!std::isfinite(s.prominence)) continue;
            Sums& t = sums[k];
            t.l += s.location, t.l2 += s.location * s.location;
            t.v += s.value, t.v2 += s.value * s.value;
            t.p += s.prominence, t.p2 += s.prominence * s.prominence;
            ++t.n;
        }
    }
    for (std::size_t k = 0; k < peaks.size(); ++k) {
        peaks[k].locationError = spread(sums[k].l, sums[k].l2, sums[k].n);
        peaks[k].valueError = spread(sums[k].v, sums[k].v2, sums[k].n);
        peaks[k].prominenceError = spread(sums[k].p, sums[k].p2, sums[k].n);
    }
    return peaks;
}

}  // namespace hopperlab
