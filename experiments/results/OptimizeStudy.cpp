#include "results/OptimizeStudy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/Hopper.h"
#include "results/NumberText.h"

namespace hopperlab {

namespace {

// "D = 2.14 +- 0.08 m" (the fitted optimum), with where it was confirmed
// when that differs; "D = 1 m, at the end of the searched range".
std::string locationText(const OptimizeStudy& st, const OptimizeResult& r) {
    const double x = *r.points[r.best].value;
    if (!r.interior) return st.symbol() + " = " + shortNumber(x) + " m, at the end of the searched range";
    std::string s = st.symbol() + " = " + numberText(r.peak.location, "%.3g");
    if (std::isfinite(r.peak.locationError)) s += " +- " + numberText(r.peak.locationError, "%.2g");
    s += " m";
    if (std::fabs(r.peak.location - x) >= 0.5 * r.plan.resolution) s += ", confirmed at " + shortNumber(x) + " m";
    return s;
}

}  // namespace

SceneDef OptimizeStudy::sceneAt(const SweepValue& v) const {
    SceneDef s = experiment.scene;
    if (!v)
        s.hopper.obstacle.reset();
    else
        parameter->set(s, *v);
    return s;
}

double OptimizeStudy::apertureOverD(const SweepValue& v) const {
    return Hopper(sceneAt(v).hopper).aperture() / experiment.scene.particles.diameter;
}

std::string OptimizeStudy::fixedCaption() const {
    const ObstacleDef& o = *experiment.scene.hopper.obstacle;
    return over == "diameter" ? "H = " + shortNumber(o.height) + " m" : "D = " + shortNumber(o.diameter) + " m";
}

std::string verdictLine(const OptimizeStudy& st, const OptimizeResult& r) {
    const Verdict& v = r.verdict;
    char tail[160];
    std::snprintf(tail, sizeof tail, "%.2f +- %.2f 1/s (%.1f combined standard errors)", v.difference,
                  v.combinedError, v.sigmas);
    if (!std::isfinite(v.difference))
        return "no verdict: every sample of the best obstacle or of no obstacle failed";
    if (v.beats) return "the best obstacle (" + locationText(st, r) + ") beats no obstacle by " + tail;
    return "the best obstacle (" + locationText(st, r) +
           ") does not beat no obstacle by more than two combined standard errors: it differs by " + tail;
}

std::vector<int> tableOrder(const OptimizeResult& r) {
    std::vector<int> order;
    for (std::size_t k = 0; k < r.points.size(); ++k) order.push_back(int(k));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const SweepValue &x = r.points[a].value, &y = r.points[b].value;
        if (!x || !y) return !x && y;
        return *x < *y;
    });
    return order;
}

}  // namespace hopperlab
