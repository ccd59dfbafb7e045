#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "sim/Hopper.h"
#include "sim/NeighborList.h"
#include "sim/Random.h"
#include "sim/Sample.h"
#include "sim/TimeStep.h"

// The neighbour list against a brute force written here (not the one in
// NeighborList.h), at a build and along a flowing sample.
namespace hopperlab {
namespace {

// Every pair i < j whose centres, minimum image in y, are closer than
// r_i + r_j + extra.
std::set<std::pair<int, int>> pairsWithin(const Particles& p, double periodY, double extra) {
    std::set<std::pair<int, int>> out;
    for (int i = 0; i < p.size(); ++i)
        for (int j = i + 1; j < p.size(); ++j) {
            double dy = std::fabs(p.y[i] - p.y[j]);
            dy = std::min(dy, periodY - dy);
            const double dx = p.x[i] - p.x[j], reach = p.radius[i] + p.radius[j] + extra;
            if (dx * dx + dy * dy < reach * reach) out.insert({i, j});
        }
    return out;
}

std::set<std::pair<int, int>> listed(const PairContacts& pairs) {
    std::set<std::pair<int, int>> out;
    for (int k = 0; k < pairs.size(); ++k)
        out.insert({std::min(pairs.first[k], pairs.second[k]), std::max(pairs.first[k], pairs.second[k])});
    return out;
}

TEST(NeighborCompleteness, BuildHoldsExactlyThePairsWithinTheSkin) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        Random rng(seed);
        Particles p;
        for (int i = 0; i < 600; ++i) {
            double y = rng.uniform(0.0, 32.0);
            if (i % 4 == 0) y = rng.uniform() < 0.5 ? rng.uniform(0.0, 0.4) : 32.0 - rng.uniform(1e-9, 0.4);
            p.add(rng.uniform(0.0, 12.0), y, rng.uniform(0.12, 0.19), 7.89);
        }
        NeighborList list(12.0, 32.0, 0.06);
        list.rebuild(p, Boundary{}, true);
        const auto want = pairsWithin(p, 32.0, 0.06);
        EXPECT_GT(want.size(), 50u);
        EXPECT_EQ(listed(list.pairs), want) << seed;
        // Sorted by (first, second) with first < second.
        for (int k = 0; k < list.pairs.size(); ++k) {
            EXPECT_LT(list.pairs.first[k], list.pairs.second[k]);
            if (k > 0) {
                EXPECT_LT(std::make_pair(list.pairs.first[k - 1], list.pairs.second[k - 1]),
                          std::make_pair(list.pairs.first[k], list.pairs.second[k]));
            }
        }
    }
}

// A flowing default sample, checked every 20 steps (a collision lasts
// t_c = 50 steps) for 2.5 s (the fall from rest, the pile above the
// obstacle and the flow through the neck): every pair of
// discs that overlaps now is among the candidates. This is what the
// travel bound (World::step skips the per-disc check while the sum of the
// fastest displacements stays under half the skin) and the half-skin
// rebuild rule must guarantee.
void expectNoMissedContact(Integrator integrator, double seconds) {
    const SceneDef scene;
    const Hopper hopper(scene.hopper);
    const double dt = resolveTimeStep(scene, RunDef{});
    World world = makeWorld(scene, hopper, dt, 3, integrator);
    const long long steps = stepsFor(seconds, dt);
    int checks = 0, touching = 0;
    for (long long s = 1; s <= steps; ++s) {
        world.step();
        if (s % 20) continue;
        ++checks;
        const auto overlapping = pairsWithin(world.particles(), scene.hopper.boxHeight, 0.0);
        touching += int(overlapping.size());
        const auto candidates = listed(world.neighbors().pairs);
        for (const auto& pr : overlapping)
            if (!candidates.count(pr)) {
                ADD_FAILURE() << "step " << s << ": discs " << pr.first << " and " << pr.second
                              << " overlap but are not in the neighbour list";
                return;
            }
    }
    // The check saw a piled, flowing sample: measured 20 closed contacts per
    // check on average over the 2.5 s (3 s: 20, most discs still falling
    // in the first second).
    EXPECT_GT(touching, 10 * checks);
    EXPECT_GT(world.neighbors().rebuilds(), 20);
}

TEST(NeighborCompleteness, FlowingSampleNeverMissesAContactVerlet) {
    expectNoMissedContact(Integrator::VelocityVerlet, 2.5);
}

TEST(NeighborCompleteness, FlowingSampleNeverMissesAContactGear) { expectNoMissedContact(Integrator::Gear5, 1.5); }

}  // namespace
}  // namespace hopperlab
