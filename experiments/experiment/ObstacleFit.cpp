#include "experiment/ObstacleFit.h"

#include <cmath>

#include "experiment/Validation.h"

namespace hopperlab {

bool obstacleFits(SceneDef scene, const SceneParameter& parameter, double v, std::string* why) {
    if (!(v > 0.0)) {
        if (why) *why = "must be positive";
        return false;
    }
    parameter.set(scene, v);
    const ObstacleProblem::Kind problem = obstacleProblem(scene).kind;
    if (why && problem == ObstacleProblem::Kind::PastTop) *why = "reaches past the top of the box";
    if (why && problem == ObstacleProblem::Kind::OverlapsWall) *why = "overlaps a hopper wall";
    return problem == ObstacleProblem::Kind::None;
}

std::optional<std::pair<double, double>> fittingRange(const SceneDef& scene, const SceneParameter& p, double lo,
                                                      double hi) {
    constexpr int kScan = 400;
    int bestFrom = -1, bestLen = 0;
    for (int i = 0, from = -1; i <= kScan + 1; ++i) {
        const bool ok = i <= kScan && obstacleFits(scene, p, lo + (hi - lo) * i / kScan);
        if (ok && from < 0) from = i;
        if (!ok && from >= 0) {
            if (i - from > bestLen) bestFrom = from, bestLen = i - from;
            from = -1;
        }
    }
    if (bestLen == 0) return std::nullopt;
    auto edge = [&](double in, double out) {  // in fits, out does not
        for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (in + out);
            (obstacleFits(scene, p, mid) ? in : out) = mid;
        }
        return in;
    };
    const int last = bestFrom + bestLen - 1;
    double a = bestFrom == 0 ? lo : lo + (hi - lo) * bestFrom / kScan;
    double b = last == kScan ? hi : lo + (hi - lo) * last / kScan;
    if (bestFrom > 0) a = edge(a, lo + (hi - lo) * (bestFrom - 1) / kScan);
    if (last < kScan) b = edge(b, lo + (hi - lo) * (last + 1) / kScan);
    // A narrowed end on a whole millimetre inside the limit.
    if (bestFrom > 0)
        for (a = std::ceil(a * 1000.0) / 1000.0; !obstacleFits(scene, p, a) && a < b;) a += 0.001;
    if (last < kScan)
        for (b = std::floor(b * 1000.0) / 1000.0; !obstacleFits(scene, p, b) && b > a;) b -= 0.001;
    if (!(a < b)) return std::nullopt;
    return std::make_pair(a, b);
}

}  // namespace hopperlab
