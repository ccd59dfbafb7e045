#include "CellBins.h"

#include <algorithm>

namespace hopperlab {

void CellBins::bin(const Particles& p, double boxWidth, double periodY, double cell) {
    const int n = p.size();
    nx = std::max(1, int(boxWidth / cell));
    ny = std::max(1, int(periodY / cell));
    const double cellW = boxWidth / nx, cellH = periodY / ny;
    start.assign(nx * ny + 1, 0);
    members.resize(n);
    cellOf.resize(n);
    for (int i = 0; i < n; ++i) {
        const int cx = std::clamp(int(p.x[i] / cellW), 0, nx - 1);
        const int cy = std::clamp(int(p.y[i] / cellH), 0, ny - 1);
        cellOf[i] = cy * nx + cx;
        ++start[cellOf[i] + 1];
    }
    for (int c = 0; c < nx * ny; ++c) start[c + 1] += start[c];
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i) members[fill[cellOf[i]]++] = i;
}

}  // namespace hopperlab
