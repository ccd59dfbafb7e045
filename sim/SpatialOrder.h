#pragma once
#include <vector>

#include "Particles.h"

namespace hopperlab {

// Disc indices sorted by cell (row-major cells of side `cell`, rows along y):
// after renumbering in this order, the discs of one cell are consecutive in
// memory and the discs of the row above are about one row of cells away,
// so a contact's second disc is usually already in cache. Within a cell the
// old order is kept (a stable counting sort), so sorting twice changes nothing.
// Measured: at N = 20,000 a pair loop over discs in random order misses
// cache on nearly every j (experiments/compare/README.md, "Scaling").
std::vector<int> cellOrder(const Particles& p, double boxWidth, double periodY, double cell);

// out[k] = in[order[k]]: one per-disc array renumbered.
template <class T>
void applyOrder(std::vector<T>& values, const std::vector<int>& order) {
    std::vector<T> renumbered(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) renumbered[k] = values[order[k]];
    values.swap(renumbered);
}

// The inverse permutation: newIndex[order[k]] = k.
std::vector<int> inverseOrder(const std::vector<int>& order);

}  // namespace hopperlab
