#include "studies/Optimize.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hopperlab {

int minimumBudget(int samplesPerPoint) { return 5 * samplesPerPoint; }

OptimizePlan planOptimize(const OptimizeSettings& s) {
    if (!std::isfinite(s.lo) || !std::isfinite(s.hi) || !(s.lo < s.hi))
        throw std::invalid_argument("the range must be LO:HI with LO < HI");
    if (s.samplesPerPoint < 2)
        throw std::invalid_argument("at least 2 samples per point are needed for a standard error");
    if (s.budget < minimumBudget(s.samplesPerPoint)) {
        std::ostringstream msg;
        msg << "a budget of " << s.budget << " samples is too small for " << s.samplesPerPoint
            << " samples per point: at least " << minimumBudget(s.samplesPerPoint)
            << " (a three-point grid and the final comparison with no obstacle)";
        throw std::invalid_argument(msg.str());
    }
    if (!(s.resolution >= 0.0) || !std::isfinite(s.resolution))
        throw std::invalid_argument("the resolution must be a finite number >= 0");
    OptimizePlan p;
    const int S = s.samplesPerPoint, B = s.budget;
    p.resolution = s.resolution > 0.0 ? s.resolution : (s.hi - s.lo) / 40.0;
    p.reserve = std::max(2 * S, int(std::ceil(0.3 * B)));
    int grid = std::clamp((B - p.reserve) / (2 * S), 3, 9);
    // No finer than the resolution, and within what the reserve leaves.
    grid = std::min(grid, std::max(3, int(std::floor((s.hi - s.lo) / p.resolution + 1e-9)) + 1));
    grid = std::min(grid, std::max(3, (B - p.reserve) / S));
    if (grid * S > B - p.reserve) p.reserve = B - grid * S;  // >= 2 S since B >= 5 S
    p.gridPoints = grid;
    p.gridSpacing = (s.hi - s.lo) / (grid - 1);
    return p;
}

Verdict compareWithNoObstacle(const MeanError& best, const MeanError& none, double threshold) {
    Verdict v;
    if (!std::isfinite(best.mean) || !std::isfinite(none.mean)) return v;
    v.difference = best.mean - none.mean;
    const double a = std::isfinite(best.stderror) ? best.stderror : 0.0;
    const double b = std::isfinite(none.stderror) ? none.stderror : 0.0;
    v.combinedError = std::hypot(a, b);
    v.sigmas = v.combinedError > 0.0 ? v.difference / v.combinedError : (v.difference > 0 ? INFINITY : -INFINITY);
    if (v.difference == 0.0 && v.combinedError == 0.0) v.sigmas = 0.0;
    v.beats = v.difference > threshold * v.combinedError;
    return v;
}

namespace {

class Search {
public:
    Search(const OptimizeSettings& s, const Evaluator& evaluate,
           const std::function<void(const OptimizeResult&, const std::string&)>& onRound)
        : s_(s), evaluate_(evaluate), onRound_(onRound) {
        r_.plan = planOptimize(s);
        r_.budget = s.budget;
    }

    OptimizeResult run() {
        const int S = s_.samplesPerPoint;
        const OptimizePlan& plan = r_.plan;
        const double res = plan.resolution, tol = 1e-9 * (s_.hi - s_.lo);

        // 1. The coarse grid.
        std::vector<std::pair<int, int>> batch;
        for (int i = 0; i < plan.gridPoints; ++i) {
            const double v = i + 1 == plan.gridPoints ? s_.hi : s_.lo + (s_.hi - s_.lo) * i / (plan.gridPoints - 1);
            batch.push_back({add(v, "grid"), S});
        }
        runBatch(batch, "grid");

        // 2. Zoom in on the best mean, halving the spacing.
        double h = plan.gridSpacing;
        while (h / 2 >= res * (1 - 1e-9)) {
            const double b = r_.points[bestIndex()].value.value();
            h /= 2;
            std::vector<double> candidates;
            for (double v : {b - h, b + h})
                if (v >= s_.lo - tol && v <= s_.hi + tol && near(v, 0.5 * h) < 0)
                    candidates.push_back(std::clamp(v, s_.lo, s_.hi));
            if (candidates.empty()) continue;
            if (remaining() - S * int(candidates.size()) < plan.reserve) break;
            batch.clear();
            const std::string stage = "refine " + std::to_string(r_.refinements + 1);
            for (double v : candidates) batch.push_back({add(v, stage), S});
            ++r_.refinements;
            runBatch(batch, stage);
        }

        // 3. More samples for the best point and its neighbours.
        while (true) {
            const std::vector<int> order = sortedObstaclePoints();
            const int best = bestIndex();
            const auto at = std::find(order.begin(), order.end(), best) - order.begin();
            batch.clear();
            for (auto k = std::max<std::ptrdiff_t>(0, at - 1); k <= std::min<std::ptrdiff_t>(order.size() - 1, at + 1); ++k)
                batch.push_back({order[k], S});
            if (remaining() - S * int(batch.size()) < plan.reserve) break;
            ++r_.sharpenings;
            runBatch(batch, "sharpen " + std::to_string(r_.sharpenings));
        }

        // 4. The fitted optimum against no obstacle, with what is left.
        fitPeak();
        double xc = r_.points[bestIndex()].value.value();
        if (r_.peak.ok && r_.peak.interior) {
            xc = s_.lo + std::round((r_.peak.location - s_.lo) / res) * res;
            xc = std::clamp(xc, s_.lo, s_.hi);
        }
        int c = near(xc, 0.5 * res);
        if (c < 0)
            c = add(xc, "confirm");
        else
            r_.points[c].stage += ", confirm";
        r_.best = c;
        r_.reference = int(r_.points.size());
        r_.points.push_back({0, std::nullopt, "reference", {}});
        // Fresh samples for both: the ones that chose the best point are
        // biased upward (the best of several noisy means), these are not.
        r_.confirmFrom = int(r_.points[c].flowrates.size());
        const int M = remaining() / 2;
        batch = {{c, M}, {r_.reference, M}};
        // The final numbers are known before onRound sees this round.
        runBatch(batch, "", false);
        fitPeak();
        const std::vector<double>& q = r_.points[c].flowrates;
        r_.bestFlowrate = meanAndError(std::vector<double>(q.begin() + r_.confirmFrom, q.end()));
        r_.referenceFlowrate = r_.points[r_.reference].flowrate();
        r_.verdict = compareWithNoObstacle(r_.bestFlowrate, r_.referenceFlowrate);
        if (onRound_) onRound_(r_, "confirm");
        return r_;
    }

private:
    int remaining() const { return s_.budget - r_.samplesUsed; }

    int add(double value, const std::string& stage) {
        r_.points.push_back({nextPoint_++, value, stage, {}});
        return int(r_.points.size()) - 1;
    }

    // An obstacle point within `distance` of v, or -1.
    int near(double v, double distance) const {
        for (std::size_t k = 0; k < r_.points.size(); ++k)
            if (r_.points[k].value && std::fabs(*r_.points[k].value - v) < distance) return int(k);
        return -1;
    }

    std::vector<int> sortedObstaclePoints() const {
        std::vector<int> order;
        for (std::size_t k = 0; k < r_.points.size(); ++k)
            if (r_.points[k].value && !r_.points[k].flowrates.empty()) order.push_back(int(k));
        std::sort(order.begin(), order.end(),
                  [&](int a, int b) { return *r_.points[a].value < *r_.points[b].value; });
        return order;
    }

    // The obstacle point with the highest mean (the first evaluated on a tie;
    // the first point when every sample failed).
    int bestIndex() const {
        int best = -1;
        double bestMean = -INFINITY;
        for (std::size_t k = 0; k < r_.points.size(); ++k) {
            if (!r_.points[k].value || r_.points[k].flowrates.empty()) continue;
            const double m = r_.points[k].flowrate().mean;
            if (best < 0 || (std::isfinite(m) && m > bestMean)) {
                if (std::isfinite(m)) bestMean = m;
                best = int(k);
            }
        }
        return best;
    }

    void fitPeak() {
        std::vector<double> x;
        std::vector<std::vector<double>> values;
        for (int k : sortedObstaclePoints()) {
            x.push_back(*r_.points[k].value);
            values.push_back(r_.points[k].flowrates);
        }
        r_.peak = estimatePeak(x, values, 400, s_.bootstrapSeed);
        const double margin = 0.5 * r_.plan.resolution;
        r_.interior = r_.peak.ok && r_.peak.interior && r_.peak.location > s_.lo + margin &&
                      r_.peak.location < s_.hi - margin;
    }

    void runBatch(const std::vector<std::pair<int, int>>& batch, const std::string& stage, bool report = true) {
        std::vector<EvaluationRequest> requests;
        int total = 0;
        for (const auto& [k, count] : batch) {
            if (count <= 0) continue;
            const EvaluatedPoint& p = r_.points[k];
            requests.push_back({p.point, p.value, int(p.flowrates.size()), count});
            total += count;
        }
        if (total > remaining()) throw std::logic_error("optimize: a round would exceed the budget");
        if (requests.empty()) return;
        const std::vector<std::vector<double>> out = evaluate_(requests);
        if (out.size() != requests.size()) throw std::logic_error("optimize: the evaluator returned the wrong count");
        std::size_t i = 0;
        for (const auto& [k, count] : batch) {
            if (count <= 0) continue;
            if (int(out[i].size()) != count)
                throw std::logic_error("optimize: the evaluator returned the wrong number of samples");
            r_.points[k].flowrates.insert(r_.points[k].flowrates.end(), out[i].begin(), out[i].end());
            ++i;
        }
        r_.samplesUsed += total;
        if (report && onRound_) onRound_(r_, stage);
    }

    const OptimizeSettings& s_;
    const Evaluator& evaluate_;
    const std::function<void(const OptimizeResult&, const std::string&)>& onRound_;
    OptimizeResult r_;
    int nextPoint_ = 1;  // 0 is the reference
};

}  // namespace

OptimizeResult optimize(const OptimizeSettings& settings, const Evaluator& evaluate,
                        const std::function<void(const OptimizeResult&, const std::string&)>& onRound) {
    return Search(settings, evaluate, onRound).run();
}

}  // namespace hopperlab
