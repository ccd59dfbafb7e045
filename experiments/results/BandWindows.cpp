#include "results/BandWindows.h"

#include <algorithm>
#include <cmath>

namespace hopperlab {

BandWindows bandWindows(const StoredResults& r, double seconds) {
    BandWindows out;
    if (r.snapshots <= 0 || r.bandDensity.empty()) return out;
    // Snapshots are evenly spaced; one alone makes a window of one.
    const double spacing = r.snapshotTimes.size() >= 2 ? r.snapshotTimes[1] - r.snapshotTimes[0] : 0.0;
    const int n = spacing > 0.0 ? std::max(1, int(std::lround(seconds / spacing))) : 1;
    out.snapshotsPerWindow = n;
    out.seconds = n * spacing;
    for (std::size_t at = 0; at < r.bandDensity.size(); ++at)
        if (std::isfinite(r.bandDensity[at])) {
            ++out.snapshots;
            out.emptySnapshots += !std::isfinite(r.bandVelocity[at]);
        }
    for (int p = 0; p < r.points; ++p)
        for (int s = 0; s < r.samples; ++s)
            for (int first = 0; first + n <= r.snapshots; first += n) {
                double density = 0.0, velocity = 0.0;
                int withDisc = 0;
                bool whole = true;
                for (int k = first; k < first + n; ++k) {
                    const std::size_t at = (std::size_t(p) * r.samples + s) * r.snapshots + k;
                    if (!std::isfinite(r.bandDensity[at])) whole = false;
                    density += r.bandDensity[at];
                    if (std::isfinite(r.bandVelocity[at])) velocity += r.bandVelocity[at], ++withDisc;
                }
                if (!whole || withDisc == 0) continue;
                out.windows.push_back({p, s, density / n, velocity / withDisc});
            }
    return out;
}

}  // namespace hopperlab
