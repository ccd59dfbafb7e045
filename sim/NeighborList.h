#pragma once
#include <cstdint>
#include <vector>

#include "Boundary.h"
#include "CellBins.h"
#include "Particles.h"

namespace hopperlab {

// Candidate disc-disc pairs within (r_i + r_j + skin), sorted by (first,
// second) with first < second, each with its tangential spring xi. Sorting
// makes the force loop walk memory in order and lets a rebuild carry every
// spring over by merging the old and new lists.
struct PairContacts {
    std::vector<int> first, second;
    std::vector<double> xi;
    int size() const { return int(first.size()); }
};

// Candidate disc-feature contacts of one feature type (segments, corners or
// the obstacle). shiftY is the y-image of the disc that sees the feature.
struct FeatureContacts {
    std::vector<int> particle, feature;
    std::vector<double> shiftY;
    std::vector<double> xi;
    int size() const { return int(particle.size()); }
    void clear() {
        particle.clear();
        feature.clear();
        shiftY.clear();
        xi.clear();
    }
};

// The minimum image of a y-difference in a box of period Ly.
inline double minimumImage(double dy, double periodY) {
    if (dy > 0.5 * periodY) return dy - periodY;
    if (dy < -0.5 * periodY) return dy + periodY;
    return dy;
}

// Verlet list with skin, built through a cell list (cells at least one
// cutoff wide, periodic in y), so a rebuild costs O(N) and a step between
// rebuilds only walks the candidates. Rebuilt when some disc has moved more
// than half the skin since the last build, which guarantees no contact is
// missed in between.
class NeighborList {
public:
    NeighborList(double boxWidth, double periodY, double skin);

    bool needsRebuild(const Particles& p) const;
    // Rebuilds all candidate lists, keeping the spring of every contact that
    // persists (keepHistory false: frictionless scenes store none).
    void rebuild(const Particles& p, const Boundary& boundary, bool keepHistory);
    // The discs were renumbered (old disc i is now newIndex[i]): relabels
    // every stored contact and its spring, re-sorted, so the next rebuild
    // carries the springs over as usual. Call rebuild() right after.
    void renumber(const std::vector<int>& newIndex);
    // Side of the cells the pair search uses (one cutoff or more).
    double cellSize(const Particles& p) const;

    PairContacts pairs;
    FeatureContacts segments, corners, obstacle;
    long long rebuilds() const { return rebuilds_; }
    double skin() const { return skin_; }

private:
    void buildPairs(const Particles& p, std::vector<std::uint64_t>& keys);
    void buildFeatures(const Particles& p, const Boundary& boundary);

    double boxWidth_, periodY_, skin_;
    std::vector<double> xAtBuild_, yAtBuild_;
    CellBins cells_;
    long long rebuilds_ = 0;
};

// All pairs within (r_i + r_j + extra) by brute force, as sorted keys
// first * N + second: the reference the cell list is tested against.
std::vector<std::uint64_t> bruteForcePairs(const Particles& p, double periodY, double extra);

}  // namespace hopperlab
