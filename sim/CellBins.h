#pragma once
#include <vector>

#include "Particles.h"

namespace hopperlab {

// The discs sorted into row-major cells of side at least `cell` (rows along
// y, periodic box of width boxWidth and period periodY): the discs of cell c
// are members[start[c]] ... members[start[c + 1] - 1], in index order (a
// stable counting sort, O(N)). The cell list of the neighbour search and
// the renumbering in cell order both read it.
struct CellBins {
    int nx = 1, ny = 1;
    std::vector<int> start, members, cellOf;

    // Re-bins every disc; the vectors keep their storage between calls.
    void bin(const Particles& p, double boxWidth, double periodY, double cell);
};

}  // namespace hopperlab
