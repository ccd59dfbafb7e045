#include "Fits.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "Random.h"

namespace hopperlab {

namespace {

struct Data {
    std::vector<double> x, y, w;
};

// Least squares for fixed breakpoints; returns the weighted RSS and fills fit.
double solve(const Data& d, const std::vector<double>& beta, PiecewiseLinearFit* fit) {
    const int n = int(d.x.size()), k = int(beta.size());
    // Each zone needs two points, or the fit is not determined by the data.
    for (int z = 0; z <= k; ++z) {
        const double lo = z == 0 ? -INFINITY : beta[z - 1], hi = z == k ? INFINITY : beta[z];
        int inside = 0;
        for (double xi : d.x) inside += xi > lo && xi <= hi;
        if (inside < 2) return INFINITY;
    }
    Eigen::MatrixXd A(n, k + 2);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) {
        const double sw = std::sqrt(d.w[i]);
        A(i, 0) = sw;
        A(i, 1) = sw * d.x[i];
        for (int j = 0; j < k; ++j) A(i, 2 + j) = sw * std::max(0.0, d.x[i] - beta[j]);
        b(i) = sw * d.y[i];
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
    const double rss = (A * c - b).squaredNorm();
    if (fit) {
        fit->ok = true;
        fit->breakpoints = beta;
        fit->intercept = c(0);
        fit->slopes.assign(1, c(1));
        for (int j = 0; j < k; ++j) fit->slopes.push_back(fit->slopes.back() + c(2 + j));
        fit->residualSumOfSquares = rss;
    }
    return rss;
}

}  // namespace

double PiecewiseLinearFit::at(double x) const {
    double y = intercept + slopes.front() * x;
    for (std::size_t j = 0; j < breakpoints.size(); ++j)
        y += (slopes[j + 1] - slopes[j]) * std::max(0.0, x - breakpoints[j]);
    return y;
}

PiecewiseLinearFit fitPiecewiseLinear(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::vector<double>& weights, int breakpoints) {
    Data d;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double w = weights.empty() ? 1.0 : weights[i];
        if (std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(w) && w > 0) {
            d.x.push_back(x[i]);
            d.y.push_back(y[i]);
            d.w.push_back(w);
        }
    }
    PiecewiseLinearFit best;
    if (int(d.x.size()) < 2 * (breakpoints + 1)) return best;
    const auto [lo, hi] = std::minmax_element(d.x.begin(), d.x.end());
    const double xmin = *lo, xmax = *hi;
    // Grid search: 60 candidates per breakpoint, ordered tuples only.
    const int grid = breakpoints == 1 ? 200 : 60;
    std::vector<double> candidates;
    for (int g = 1; g < grid; ++g) candidates.push_back(xmin + (xmax - xmin) * g / grid);
    std::vector<double> beta(breakpoints), bestBeta;
    double bestRss = INFINITY;
    std::vector<int> index(breakpoints);
    std::iota(index.begin(), index.end(), 0);
    while (true) {
        for (int j = 0; j < breakpoints; ++j) beta[j] = candidates[index[j]];
        const double rss = solve(d, beta, nullptr);
        if (rss < bestRss) bestRss = rss, bestBeta = beta;
        int j = breakpoints - 1;  // next ordered tuple of distinct indices
        while (j >= 0 && index[j] == int(candidates.size()) - breakpoints + j) --j;
        if (j < 0) break;
        ++index[j];
        for (int m = j + 1; m < breakpoints; ++m) index[m] = index[m - 1] + 1;
    }
    if (!std::isfinite(bestRss)) return best;
    // Golden-section refinement of each breakpoint between its neighbours.
    const double step = (xmax - xmin) / grid, phi = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int round = 0; round < 4; ++round)
        for (int j = 0; j < breakpoints; ++j) {
            double a = std::max(j ? bestBeta[j - 1] : xmin, bestBeta[j] - step);
            double b = std::min(j + 1 < breakpoints ? bestBeta[j + 1] : xmax, bestBeta[j] + step);
            auto rssAt = [&](double v) {
                std::vector<double> t = bestBeta;
                t[j] = v;
                return solve(d, t, nullptr);
            };
            for (int it = 0; it < 40; ++it) {
                const double c = b - phi * (b - a), e = a + phi * (b - a);
                if (rssAt(c) < rssAt(e)) b = e; else a = c;
            }
            const double v = 0.5 * (a + b);
            if (rssAt(v) < bestRss) {
                bestBeta[j] = v;
                bestRss = rssAt(v);
            }
        }
    solve(d, bestBeta, &best);
    return best;
}

namespace {

// Vertex of the parabola through the best mean and up to two neighbours on
// each side (least squares when more than three points).
bool parabolaPeak(const std::vector<double>& x, const std::vector<double>& mean, double& location, double& value,
                  bool& interior) {
    int best = -1;
    for (int i = 0; i < int(x.size()); ++i)
        if (std::isfinite(mean[i]) && (best < 0 || mean[i] > mean[best])) best = i;
    if (best < 0) return false;
    interior = best > 0 && best + 1 < int(x.size());
    const int from = std::max(0, best - 2), to = std::min(int(x.size()) - 1, best + 2);
    std::vector<int> use;
    for (int i = from; i <= to; ++i)
        if (std::isfinite(mean[i])) use.push_back(i);
    if (!interior || use.size() < 3) {
        location = x[best];
        value = mean[best];
        return true;
    }
    Eigen::MatrixXd A(use.size(), 3);
    Eigen::VectorXd b(use.size());
    const double x0 = x[best];
    for (std::size_t r = 0; r < use.size(); ++r) {
        const double u = x[use[r]] - x0;
        A(r, 0) = 1.0;
        A(r, 1) = u;
        A(r, 2) = u * u;
        b(r) = mean[use[r]];
    }
    const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
    if (!(c(2) < 0.0)) {  // not curved downward: fall back to the best point
        location = x0;
        value = mean[best];
        return true;
    }
    const double u = std::clamp(-c(1) / (2.0 * c(2)), x[from] - x0, x[to] - x0);
    location = x0 + u;
    value = c(0) + c(1) * u + c(2) * u * u;
    return true;
}

std::vector<double> means(const std::vector<std::vector<double>>& values) {
    std::vector<double> m;
    for (const auto& v : values) {
        double s = 0;
        int n = 0;
        for (double q : v)
            if (std::isfinite(q)) s += q, ++n;
        m.push_back(n ? s / n : NAN);
    }
    return m;
}

}  // namespace

PeakEstimate estimatePeak(const std::vector<double>& x, const std::vector<std::vector<double>>& values,
                          int resamples, std::uint64_t seed) {
    PeakEstimate p;
    if (!parabolaPeak(x, means(values), p.location, p.value, p.interior)) return p;
    p.ok = true;
    Random rng(seed);
    double sl = 0, sl2 = 0, sv = 0, sv2 = 0;
    int n = 0;
    for (int r = 0; r < resamples; ++r) {
        std::vector<std::vector<double>> drawn(values.size());
        for (std::size_t i = 0; i < values.size(); ++i)
            for (std::size_t s = 0; s < values[i].size(); ++s)
                drawn[i].push_back(values[i][rng.below(values[i].size())]);
        double l, v;
        bool in;
        if (!parabolaPeak(x, means(drawn), l, v, in)) continue;
        sl += l, sl2 += l * l, sv += v, sv2 += v * v, ++n;
    }
    if (n > 1) {
        p.locationError = std::sqrt(std::max(0.0, (sl2 - sl * sl / n) / (n - 1)));
        p.valueError = std::sqrt(std::max(0.0, (sv2 - sv * sv / n) / (n - 1)));
    }
    return p;
}

}  // namespace hopperlab
