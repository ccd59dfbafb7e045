#include <gtest/gtest.h>

#include "TestWorlds.h"

namespace hopperlab {
namespace {

// Velocity Verlet integrates a constant force exactly: y(t) = y0 - g t^2 / 2
// up to rounding.
TEST(FreeFall, MatchesHalfGTSquared) {
    WorldDef def = testing::quietWorldDef(1e-4);
    def.gravityY = -10.0;
    Particles p;
    p.add(5.0, 90.0, 0.1585, 7.89);
    World w(def, Boundary{}, p);
    w.run(10000);  // 1 s
    const double t = w.time();
    EXPECT_NEAR(w.particles().y[0], 90.0 - 0.5 * 10.0 * t * t, 1e-9);
    EXPECT_NEAR(w.particles().vy[0], -10.0 * t, 1e-9);
    EXPECT_DOUBLE_EQ(w.particles().x[0], 5.0);
}

}  // namespace
}  // namespace hopperlab
