#pragma once
// The band's snapshots averaged over short windows of each sample.
//
// One snapshot counts the discs in a band of area A, so its density takes
// only the values n / A (0, 5, 10, ... per m^2 for A = 0.2 m^2): a cloud of
// snapshots is a few vertical stripes and a fit across them is decided by
// how the stripes happen to fall. Averaged over about a second, the density
// varies continuously, the scatter is that of the flow rather than of the
// counting, and consecutive windows are nearly independent (a disc crosses
// the band in a few hundredths of a second).

#include <cstddef>
#include <vector>

#include "results/StoredResults.h"

namespace hopperlab {

// The length of window the velocity-density analysis and figure use.
inline constexpr double kBandWindowSeconds = 1.0;

struct BandWindow {
    int point = 0, sample = 0;
    double density = 0.0;   // 1/m^2: mean over the window's snapshots, empty ones (0) included
    double velocity = 0.0;  // m/s: mean over its snapshots with a disc in the band, as the time averages are
};

struct BandWindows {
    int snapshotsPerWindow = 0;  // consecutive snapshots per window (about seconds / spacing)
    double seconds = 0.0;        // the window's length: snapshotsPerWindow times the spacing
    std::vector<BandWindow> windows;
    std::size_t snapshots = 0;       // every snapshot taken (a failed sample's missing ones not counted)
    std::size_t emptySnapshots = 0;  // of them, with no disc in the band (density 0, no velocity)
};

// Windows of whole runs of `seconds` of consecutive snapshots per point and
// sample; a sample's last, shorter run is left out, as is any window with a
// missing snapshot (a failed sample) or no disc in it at all.
BandWindows bandWindows(const StoredResults& results, double seconds = kBandWindowSeconds);

}  // namespace hopperlab
