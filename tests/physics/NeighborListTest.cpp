#include <gtest/gtest.h>

#include <algorithm>

#include "NeighborList.h"
#include "Random.h"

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

TEST(NeighborList, CellListFindsExactlyTheBruteForcePairs) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const Particles p = randomDiscs(800, 12.0, 32.0, seed);
        NeighborList list(12.0, 32.0, 0.06);
        list.rebuild(p, Boundary{}, true);
        EXPECT_EQ(keysOf(list.pairs, p.size()), bruteForcePairs(p, 32.0, 0.06));
        EXPECT_GT(list.pairs.size(), 100);
    }
}

TEST(NeighborList, SmallPeriodFallsBackToBruteForce) {
    const Particles p = randomDiscs(50, 3.0, 0.9, 7);
    NeighborList list(3.0, 0.9, 0.06);
    list.rebuild(p, Boundary{}, true);
    EXPECT_EQ(keysOf(list.pairs, p.size()), bruteForcePairs(p, 0.9, 0.06));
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
