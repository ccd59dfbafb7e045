#include "results/Fits.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "sim/Random.h"

namespace hopperlab {

namespace {

// Points sharing an x are pooled into one (weighted mean, summed weight,
// their count): the same least-squares coefficients, and an RSS less by
// the constant `within`, at a fraction of the cost when x takes few values
// (a band density is a count over a fixed area).
struct Data {
    std::vector<double> x, y, w;
    std::vector<int> count;  // data points behind each pooled one
    double within = 0.0;     // weighted sum of squares about the pooled means
    int total = 0;           // data points in all
};

Data pooled(Data raw) {
    raw.total = int(raw.x.size());
    raw.count.assign(raw.x.size(), 1);
    std::vector<std::size_t> order(raw.x.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return raw.x[a] < raw.x[b]; });
    std::size_t distinct = 0;
    for (std::size_t i = 0; i < order.size(); ++i) distinct += i == 0 || raw.x[order[i]] != raw.x[order[i - 1]];
    if (distinct == raw.x.size()) return raw;  // nothing to pool: the data as given
    Data d;
    d.total = raw.total;
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        double sw = 0.0, swy = 0.0;
        for (; j < order.size() && raw.x[order[j]] == raw.x[order[i]]; ++j) {
            sw += raw.w[order[j]];
            swy += raw.w[order[j]] * raw.y[order[j]];
        }
        const double mean = swy / sw;
        for (std::size_t k = i; k < j; ++k) d.within += raw.w[order[k]] * std::pow(raw.y[order[k]] - mean, 2);
        d.x.push_back(raw.x[order[i]]);
        d.y.push_back(mean);
        d.w.push_back(sw);
        d.count.push_back(int(j - i));
        i = j;
    }
    return d;
}

// Least squares for fixed breakpoints; returns the weighted RSS and fills fit.
double solve(const Data& d, const std::vector<double>& beta, PiecewiseLinearFit* fit) {
    const int n = int(d.x.size()), k = int(beta.size());
    // Each zone needs two points, or the fit is not determined by the data.
    for (int z = 0; z <= k; ++z) {
        const double lo = z == 0 ? -INFINITY : beta[z - 1], hi = z == k ? INFINITY : beta[z];
        int inside = 0;
        for (int i = 0; i < n; ++i) inside += d.x[i] > lo && d.x[i] <= hi ? d.count[i] : 0;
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
    const double rss = (A * c - b).squaredNorm() + d.within;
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
    Data raw;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double w = weights.empty() ? 1.0 : weights[i];
        if (std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(w) && w > 0) {
            raw.x.push_back(x[i]);
            raw.y.push_back(y[i]);
            raw.w.push_back(w);
        }
    }
    const Data d = pooled(std::move(raw));
    PiecewiseLinearFit best;
    if (d.total < 2 * (breakpoints + 1)) return best;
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
    best.points = d.total;
    const int dof = d.total - 2 * (breakpoints + 1);
    const double perDof = dof > 0 ? bestRss / dof : NAN;
    const double rise = weights.empty() ? perDof : std::max(1.0, perDof);
    for (int j = 0; j < breakpoints; ++j) {
        if (!(rise > 0.0)) {  // no degree of freedom left (NaN), or the data lie on the fit (0)
            best.breakpointErrors.push_back(std::isnan(rise) ? NAN : 0.0);
            best.breakpointResolved.push_back(rise == 0.0);
            continue;
        }
        auto rssAt = [&](double v) {
            std::vector<double> t = bestBeta;
            t[j] = v;
            return solve(d, t, nullptr);
        };
        // Distance from the breakpoint, towards `limit`, where the RSS reaches
        // bestRss + rise: bracket by doubling, then bisect. `rose` says
        // whether it got there; if not, the side ends at the data's end or
        // where a zone runs out of points, and the data do not bound it.
        auto reach = [&](double limit, bool& rose) {
            rose = false;
            const double span = limit - bestBeta[j];
            if (span == 0.0) return 0.0;
            double inside = 0.0, outside = NAN;
            for (double f = 1.0 / 1024; f <= 1.0; f *= 2.0) {
                const double rss = rssAt(bestBeta[j] + f * span);
                if (!std::isfinite(rss) || rss >= bestRss + rise) {
                    outside = f;
                    break;
                }
                inside = f;
            }
            if (std::isnan(outside)) return std::fabs(span);  // never rises enough: the whole side
            for (int it = 0; it < 30; ++it) {
                const double mid = 0.5 * (inside + outside);
                const double rss = rssAt(bestBeta[j] + mid * span);
                if (std::isfinite(rss) && rss < bestRss + rise)
                    inside = mid;
                else
                    outside = mid;
            }
            // A zone that ran out of points ends the interval where it did.
            rose = std::isfinite(rssAt(bestBeta[j] + outside * span));
            return std::fabs(span) * (rose ? outside : inside);
        };
        const double lo = j ? bestBeta[j - 1] : xmin, hi = j + 1 < breakpoints ? bestBeta[j + 1] : xmax;
        bool roseBelow = false, roseAbove = false;
        const double below = reach(lo, roseBelow), above = reach(hi, roseAbove);
        best.breakpointErrors.push_back(0.5 * (below + above));
        best.breakpointResolved.push_back(roseBelow && roseAbove);
    }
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
