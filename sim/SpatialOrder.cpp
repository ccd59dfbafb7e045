#include "SpatialOrder.h"

#include <utility>

#include "CellBins.h"

namespace hopperlab {

std::vector<int> cellOrder(const Particles& p, double boxWidth, double periodY, double cell) {
    CellBins bins;
    bins.bin(p, boxWidth, periodY, cell);
    return std::move(bins.members);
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
