#include <gtest/gtest.h>

#include "TestWorlds.h"

namespace hopperlab {
namespace {

World fallingThroughBottom(RefillMode mode) {
    WorldDef def = testing::quietWorldDef(1e-4);
    def.periodY = 10.0;
    def.refill = mode;
    Particles p;
    p.add(5.0, 0.05, 0.1585, 7.89);
    p.vy[0] = -1.0;
    p.vx[0] = 0.3;
    return World(def, Boundary{}, p);
}

TEST(Refill, CrossingBottomIsCountedOnceAndReentersAtTopWithItsVelocity) {
    World w = fallingThroughBottom(RefillMode::Keep);
    w.run(1000);  // 0.1 s: falls 0.1 m, crossing y = 0 once
    EXPECT_EQ(w.refills(), 1);
    EXPECT_NEAR(w.particles().y[0], 10.0 + 0.05 - 0.1, 1e-9);
    EXPECT_DOUBLE_EQ(w.particles().vy[0], -1.0);
    EXPECT_DOUBLE_EQ(w.particles().vx[0], 0.3);
    w.run(1000);
    EXPECT_EQ(w.refills(), 1);
}

TEST(Refill, RestModeReentersAtRest) {
    World w = fallingThroughBottom(RefillMode::Rest);
    w.run(1000);
    EXPECT_EQ(w.refills(), 1);
    EXPECT_GT(w.particles().y[0], 9.9);
    EXPECT_DOUBLE_EQ(w.particles().vy[0], 0.0);
    EXPECT_DOUBLE_EQ(w.particles().vx[0], 0.0);
}

TEST(Refill, UpwardCrossingOfTheTopCountsMinusOne) {
    WorldDef def = testing::quietWorldDef(1e-4);
    def.periodY = 10.0;
    Particles p;
    p.add(5.0, 9.95, 0.1585, 7.89);
    p.vy[0] = 1.0;
    World w(def, Boundary{}, p);
    w.run(1000);
    EXPECT_EQ(w.refills(), -1);
    EXPECT_NEAR(w.particles().y[0], 0.05, 1e-9);
}

// Discs on either side of the periodic edge touch through the minimum image:
// a disc re-entering at the top never lands unseen on one at the bottom.
TEST(Refill, ContactAcrossThePeriodicEdgeUsesTheMinimumImage) {
    WorldDef def = testing::quietWorldDef(1e-5);
    def.periodY = 10.0;
    Particles p;
    p.add(5.0, 0.1, 0.1585, 7.89);
    p.add(5.0, 9.8, 0.1585, 7.89);  // centres 0.3 m apart through y = 0
    World w(def, Boundary{}, p);
    EXPECT_GT(w.particles().fy[0], 0.0);  // pushed up, away from the image below
    EXPECT_LT(w.particles().fy[1], 0.0);
    EXPECT_DOUBLE_EQ(w.particles().fy[0], -w.particles().fy[1]);
}

}  // namespace
}  // namespace hopperlab
