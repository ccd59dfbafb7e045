#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sim/Hopper.h"
#include "sim/Sample.h"
#include "sim/SpatialOrder.h"
#include "sim/TimeStep.h"

namespace hopperlab {
namespace {

// The default scene after 6 s (a heap with springs loaded on many contacts),
// rebuilt as two worlds that differ only in renumbering: one never sorts,
// one sorts the discs in cell order at every neighbour rebuild, with a skin
// so thin that rebuilds come every few steps.
struct TwoWorlds {
    World plain, sorted;
};

TwoWorlds settledPair() {
    const SceneDef scene;
    const Hopper hopper(scene.hopper);
    const double dt = resolveTimeStep(scene, RunDef{});
    World settled = makeWorld(scene, hopper, dt, 5);
    settled.run(stepsFor(6.0, dt));
    WorldDef def = settled.def();
    def.skinOverRadius = 0.05;
    def.sortMinParticles = 0;
    WorldDef plainDef = def, sortedDef = def;
    plainDef.sortEveryRebuilds = 0;
    sortedDef.sortEveryRebuilds = 1;
    return {World(plainDef, settled.boundary(), settled.particles()),
            World(sortedDef, settled.boundary(), settled.particles())};
}

// Where disc `id` sits in `p` now.
std::vector<int> slotOfId(const Particles& p) {
    std::vector<int> slot(p.size());
    for (int k = 0; k < p.size(); ++k) slot[p.id[k]] = k;
    return slot;
}

TEST(SpatialOrder, CellOrderIsAPermutationSortedByCell) {
    Particles p;
    for (int i = 0; i < 500; ++i) p.add(std::fmod(i * 7.31, 12.0), std::fmod(i * 3.77, 32.0), 0.15, 1.0);
    const double cell = 0.5;
    const std::vector<int> order = cellOrder(p, 12.0, 32.0, cell);
    std::vector<int> sortedOrder = order;
    std::sort(sortedOrder.begin(), sortedOrder.end());
    std::vector<int> identity(p.size());
    std::iota(identity.begin(), identity.end(), 0);
    EXPECT_EQ(sortedOrder, identity);
    const int nx = int(12.0 / cell);
    auto cellOf = [&](int i) { return int(p.y[i] / cell) * nx + int(p.x[i] / cell); };
    for (std::size_t k = 1; k < order.size(); ++k) {
        ASSERT_LE(cellOf(order[k - 1]), cellOf(order[k])) << k;
        // stable: discs of one cell keep their order
        if (cellOf(order[k - 1]) == cellOf(order[k])) {
            EXPECT_LT(order[k - 1], order[k]);
        }
    }
    const std::vector<int> inverse = inverseOrder(order);
    for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(inverse[order[k]], int(k));

    Particles q = p;
    q.permute(order);
    for (int k = 0; k < q.size(); ++k) {
        EXPECT_EQ(q.id[k], order[k]);
        EXPECT_EQ(q.x[k], p.x[order[k]]);
        EXPECT_EQ(q.y[k], p.y[order[k]]);
    }
}

// Renumbering changes only the order in which forces are summed: after 800
// steps (about 55 rebuilds, each with a renumbering and the springs carried
// across it) every disc is where the unsorted world has it, to rounding,
// and the energy in the tangential springs is the same. A spring lost or
// given to the wrong pair at a renumbering would move discs by far more.
TEST(SpatialOrder, SortedWorldFollowsTheSameTrajectory) {
    TwoWorlds w = settledPair();
    const long long rebuilds0 = w.sorted.neighbors().rebuilds();
    for (int s = 0; s < 800; ++s) {
        w.plain.step();
        w.sorted.step();
    }
    EXPECT_GT(w.sorted.neighbors().rebuilds() - rebuilds0, 40);
    const Particles& a = w.plain.particles();
    const Particles& b = w.sorted.particles();
    ASSERT_EQ(a.size(), b.size());
    const std::vector<int> slot = slotOfId(b);
    int moved = 0;  // discs the renumbering really moved
    for (int id = 0; id < a.size(); ++id) {
        const int k = slot[id];
        moved += k != id;
        EXPECT_NEAR(a.x[id], b.x[k], 1e-9) << "disc " << id;
        EXPECT_NEAR(a.y[id], b.y[k], 1e-9) << "disc " << id;
        EXPECT_NEAR(a.vx[id], b.vx[k], 1e-6) << "disc " << id;
        EXPECT_NEAR(a.omega[id], b.omega[k], 1e-4) << "disc " << id;
    }
    EXPECT_GT(moved, a.size() / 2);
    EXPECT_EQ(w.plain.refills(), w.sorted.refills());
    const double e = w.plain.contactEnergy();
    EXPECT_GT(e, 0.0);
    EXPECT_NEAR(w.sorted.contactEnergy(), e, 1e-6 * e);
    EXPECT_NEAR(w.sorted.potentialEnergy(), w.plain.potentialEnergy(), 1e-9 * std::fabs(w.plain.potentialEnergy()));
}

// The same with Gear's integrator, whose higher derivatives are renumbered too.
TEST(SpatialOrder, SortedGearWorldFollowsTheSameTrajectory) {
    const SceneDef scene;
    const Hopper hopper(scene.hopper);
    const double dt = resolveTimeStep(scene, RunDef{});
    World settled = makeWorld(scene, hopper, dt, 5);
    settled.run(stepsFor(6.0, dt));
    WorldDef def = settled.def();
    def.integrator = Integrator::Gear5;
    def.skinOverRadius = 0.05;
    def.sortMinParticles = 0;
    WorldDef plainDef = def, sortedDef = def;
    plainDef.sortEveryRebuilds = 0;
    sortedDef.sortEveryRebuilds = 1;
    World plain(plainDef, settled.boundary(), settled.particles());
    World sorted(sortedDef, settled.boundary(), settled.particles());
    for (int s = 0; s < 400; ++s) {
        plain.step();
        sorted.step();
    }
    const std::vector<int> slot = slotOfId(sorted.particles());
    for (int id = 0; id < plain.particles().size(); ++id) {
        EXPECT_NEAR(plain.particles().x[id], sorted.particles().x[slot[id]], 1e-9) << "disc " << id;
        EXPECT_NEAR(plain.particles().vy[id], sorted.particles().vy[slot[id]], 1e-6) << "disc " << id;
    }
}

}  // namespace
}  // namespace hopperlab
