#include "results/Steadiness.h"

#include "results/Statistics.h"

namespace hopperlab {

std::vector<SteadinessCheck> checkSteadiness(const StoredResults& r) {
    std::vector<SteadinessCheck> checks;
    const std::size_t S = std::size_t(r.samples), K = std::size_t(r.snapshots);
    if (r.refillsAtSnapshot.size() != std::size_t(r.points) * S * K || r.snapshotTimes.size() != K || K < 3)
        return checks;
    // The halves meet at the middle snapshot; each half's flowrate is the
    // slope of N(t) between its end snapshots.
    const std::size_t mid = K / 2;
    const double t0 = r.snapshotTimes[0], tm = r.snapshotTimes[mid], t1 = r.snapshotTimes[K - 1];
    for (int p = 0; p < r.points; ++p) {
        std::vector<double> first, second, difference;
        for (std::size_t s = 0; s < S; ++s) {
            const std::size_t at = std::size_t(p) * S + s;
            if (r.failed[at]) continue;
            const long long* n = r.refillsAtSnapshot.data() + at * K;
            bool whole = true;
            for (std::size_t k = 0; k < K; ++k) whole = whole && n[k] >= 0;
            if (!whole) continue;
            first.push_back(double(n[mid] - n[0]) / (tm - t0));
            second.push_back(double(n[K - 1] - n[mid]) / (t1 - tm));
            difference.push_back(second.back() - first.back());
        }
        SteadinessCheck c;
        c.point = p;
        c.samples = int(difference.size());
        if (c.samples > 0) {
            c.firstHalf = meanAndError(first).mean;
            c.secondHalf = meanAndError(second).mean;
            const MeanError d = meanAndError(difference);
            c.difference = d.mean;
            c.stderror = d.stderror;
        }
        checks.push_back(c);
    }
    return checks;
}

}  // namespace hopperlab
