#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/Hopper.h"
#include "sim/Sample.h"
#include "sim/TimeStep.h"

namespace hopperlab {
namespace {

Particles permuted(const Particles& p, const std::vector<int>& order) {
    Particles q;
    for (int i : order) {
        q.add(p.x[i], p.y[i], p.radius[i], p.mass[i]);
        q.vx.back() = p.vx[i];
        q.vy.back() = p.vy[i];
        q.omega.back() = p.omega[i];
    }
    return q;
}

// The default scene after 8 s of flow (a heap with many contacts, discs on
// the walls and the obstacle): the forces on each disc do not depend on the
// order in which the discs are numbered.
TEST(ForceSymmetry, ReversingParticleOrderGivesTheSameForces) {
    const SceneDef scene;
    const Hopper hopper(scene.hopper);
    const double dt = resolveTimeStep(scene, RunDef{});
    World w = makeWorld(scene, hopper, dt, 11);
    w.run(stepsFor(8.0, dt));
    const Particles& p = w.particles();
    const int n = p.size();
    std::vector<int> identity(n), reversed(n);
    for (int i = 0; i < n; ++i) identity[i] = i, reversed[i] = n - 1 - i;
    WorldDef def = w.def();
    const World a(def, w.boundary(), permuted(p, identity));
    const World b(def, w.boundary(), permuted(p, reversed));
    double scale = 0.0;
    for (int i = 0; i < n; ++i) scale = std::max(scale, std::fabs(a.particles().fy[i]));
    int touching = 0;
    for (int i = 0; i < n; ++i) {
        const int j = n - 1 - i;
        EXPECT_NEAR(a.particles().fx[i], b.particles().fx[j], 1e-12 * scale);
        EXPECT_NEAR(a.particles().fy[i], b.particles().fy[j], 1e-12 * scale);
        EXPECT_NEAR(a.particles().torque[i], b.particles().torque[j], 1e-12 * scale);
        if (std::fabs(a.particles().fy[i] - p.mass[i] * def.gravityY) > 1e-9) ++touching;
    }
    // With refill: keep most discs are in free flight; the heap above the
    // neck and the discs on the walls are the contacts checked here.
    EXPECT_GT(touching, 15) << touching;  // 26 with the engine of this commit
}

}  // namespace
}  // namespace hopperlab
