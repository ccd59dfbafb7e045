#include "SpatialOrder.h"

#include <algorithm>

namespace hopperlab {

std::vector<int> cellOrder(const Particles& p, double boxWidth, double periodY, double cell) {
    const int n = p.size();
    const int nx = std::max(1, int(boxWidth / cell));
    const int ny = std::max(1, int(periodY / cell));
    const double cellW = boxWidth / nx, cellH = periodY / ny;
    std::vector<int> cellOf(n), start(nx * ny + 1, 0);
    for (int i = 0; i < n; ++i) {
        const int cx = std::clamp(int(p.x[i] / cellW), 0, nx - 1);
        const int cy = std::clamp(int(p.y[i] / cellH), 0, ny - 1);
        cellOf[i] = cy * nx + cx;
        ++start[cellOf[i] + 1];
    }
    for (int c = 0; c < nx * ny; ++c) start[c + 1] += start[c];
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[start[cellOf[i]]++] = i;
    return order;
}

std::vector<int> inverseOrder(const std::vector<int>& order) {
    std::vector<int> inverse(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) inverse[order[k]] = int(k);
    return inverse;
}

void Particles::permute(const std::vector<int>& order) {
    for (std::vector<double>* a : {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &mass, &invMass,
                                   &invInertia})
        applyOrder(*a, order);
    applyOrder(id, order);
}

}  // namespace hopperlab
