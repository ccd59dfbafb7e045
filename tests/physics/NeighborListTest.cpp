#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/Hopper.h"
#include "sim/NeighborList.h"
#include "sim/Random.h"

namespace hopperlab {
namespace {

std::vector<std::uint64_t> keysOf(const PairContacts& pairs, int n) {
    std::vector<std::uint64_t> keys;
    for (int k = 0; k < pairs.size(); ++k)
        keys.push_back(std::uint64_t(pairs.first[k]) * n + std::uint64_t(pairs.second[k]));
    return keys;
}

// Random discs over the whole box, many of them near x = 0, x = Lx and across
// the periodic edge y = 0 / Ly, and of mixed sizes.
Particles randomDiscs(int n, double Lx, double Ly, std::uint64_t seed) {
    Random rng(seed);
    Particles p;
    for (int i = 0; i < n; ++i) {
        double y = rng.uniform(0.0, Ly);
        if (i % 5 == 0) y = rng.uniform() < 0.5 ? rng.uniform(0.0, 0.3) : Ly - rng.uniform(1e-9, 0.3);
        p.add(rng.uniform(0.0, Lx), y, rng.uniform(0.1, 0.2), 7.89);
    }
    return p;
}

// All pairs within r_i + r_j + extra, minimum image in y, by brute force
// written here: the cell list's own fallback (bruteForcePairs) is not the
// reference, since SmallPeriodFallsBackToBruteForce runs exactly that.
std::vector<std::uint64_t> referencePairs(const Particles& p, double periodY, double extra) {
    std::vector<std::uint64_t> keys;
    const int n = p.size();
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            double dy = std::fabs(p.y[i] - p.y[j]);
            dy = std::min(dy, periodY - dy);
            const double dx = p.x[i] - p.x[j], reach = p.radius[i] + p.radius[j] + extra;
            if (dx * dx + dy * dy < reach * reach) keys.push_back(std::uint64_t(i) * n + std::uint64_t(j));
        }
    return keys;  // in (i, j) order, as the list sorts them
}

TEST(NeighborList, CellListFindsExactlyTheBruteForcePairs) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const Particles p = randomDiscs(800, 12.0, 32.0, seed);
        NeighborList list(12.0, 32.0, 0.06);
        list.rebuild(p, Boundary{}, true);
        EXPECT_EQ(keysOf(list.pairs, p.size()), referencePairs(p, 32.0, 0.06));
        EXPECT_EQ(bruteForcePairs(p, 32.0, 0.06), referencePairs(p, 32.0, 0.06));
        EXPECT_GT(list.pairs.size(), 100);
    }
}

// Wall candidates, by brute force: every disc in its three y-images against
// every feature, with no pruning.
std::vector<std::uint64_t> bruteForceFeatures(const Particles& p, const Boundary& b, double Ly, double skin,
                                              int kind) {
    std::vector<std::uint64_t> keys;
    const double shifts[3] = {0.0, Ly, -Ly};
    for (int i = 0; i < p.size(); ++i)
        for (int s = 0; s < 3; ++s) {
            const Vec2 c{p.x[i], p.y[i] + shifts[s]};
            const double reach = p.radius[i] + skin;
            auto key = [&](int f) { return (std::uint64_t(i) * 3 + s) * 1024 + f; };
            if (kind == 0)
                for (int f = 0; f < int(b.segments.size()); ++f)
                    if (norm(c - projectOnSegment(c, b.segments[f]).closest) < reach) keys.push_back(key(f));
            if (kind == 1)
                for (int f = 0; f < int(b.corners.size()); ++f)
                    if (norm(c - b.corners[f].point) < reach) keys.push_back(key(f));
            if (kind == 2 && norm(c - b.obstacle->centre) < reach + b.obstacle->radius) keys.push_back(key(0));
        }
    return keys;
}

std::vector<std::uint64_t> keysOf(const FeatureContacts& c, double Ly) {
    std::vector<std::uint64_t> keys;
    for (int k = 0; k < c.size(); ++k) {
        const int s = c.shiftY[k] == 0.0 ? 0 : (c.shiftY[k] == Ly ? 1 : 2);
        keys.push_back((std::uint64_t(c.particle[k]) * 3 + s) * 1024 + c.feature[k]);
    }
    return keys;
}

// The rebuild skips y-images that are out of reach of every feature's
// y-range; it must still find every wall, corner and obstacle candidate,
// including the side walls seen across the periodic edge.
TEST(NeighborList, WallCandidatesAreExactlyTheBruteForceOnes) {
    HopperDef def;
    def.obstacle = ObstacleDef{};
    const Hopper hopper(def);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const Particles p = randomDiscs(3000, def.boxWidth, def.boxHeight, seed);
        NeighborList list(def.boxWidth, def.boxHeight, 0.06);
        list.rebuild(p, hopper.boundary(), true);
        EXPECT_EQ(keysOf(list.segments, def.boxHeight),
                  bruteForceFeatures(p, hopper.boundary(), def.boxHeight, 0.06, 0));
        EXPECT_EQ(keysOf(list.corners, def.boxHeight),
                  bruteForceFeatures(p, hopper.boundary(), def.boxHeight, 0.06, 1));
        EXPECT_EQ(keysOf(list.obstacle, def.boxHeight),
                  bruteForceFeatures(p, hopper.boundary(), def.boxHeight, 0.06, 2));
        EXPECT_GT(list.segments.size(), 100);
    }
}

TEST(NeighborList, SmallPeriodFallsBackToBruteForce) {
    const Particles p = randomDiscs(50, 3.0, 0.9, 7);
    NeighborList list(3.0, 0.9, 0.06);
    list.rebuild(p, Boundary{}, true);
    EXPECT_EQ(keysOf(list.pairs, p.size()), referencePairs(p, 0.9, 0.06));
    EXPECT_GT(list.pairs.size(), 10);
}

TEST(NeighborList, RebuildCarriesTheSpringOfPersistingPairs) {
    Particles p;
    p.add(1.0, 1.0, 0.15, 1.0);
    p.add(1.29, 1.0, 0.15, 1.0);
    p.add(5.0, 5.0, 0.15, 1.0);
    p.add(5.29, 5.0, 0.15, 1.0);
    NeighborList list(12.0, 32.0, 0.06);
    list.rebuild(p, Boundary{}, true);
    ASSERT_EQ(list.pairs.size(), 2);
    list.pairs.xi = {0.25, -0.5};
    p.x[3] = 9.0;  // the second pair comes apart
    list.rebuild(p, Boundary{}, true);
    ASSERT_EQ(list.pairs.size(), 1);
    EXPECT_EQ(list.pairs.first[0], 0);
    EXPECT_DOUBLE_EQ(list.pairs.xi[0], 0.25);
}

TEST(NeighborList, FrictionlessListsKeepNoHistory) {
    const Particles p = randomDiscs(200, 12.0, 32.0, 3);
    NeighborList list(12.0, 32.0, 0.06);
    list.rebuild(p, Boundary{}, false);
    EXPECT_GT(list.pairs.size(), 0);
    EXPECT_TRUE(list.pairs.xi.empty());
}

}  // namespace
}  // namespace hopperlab
