#include <gtest/gtest.h>

#include <cmath>

#include "sim/Hopper.h"

namespace hopperlab {
namespace {

TEST(HopperGeometry, DefaultApertureIsTheGapToTheUpperWall) {
    const Hopper h{HopperDef{}};
    // Obstacle centre (6, 19), radius 1; the upper-left wall passes (5, 16) at
    // 30 deg from the vertical: distance = 1 cos 30 + 3 sin 30 = 2.366.
    EXPECT_NEAR(h.aperture(), std::cos(M_PI / 6) + 3 * std::sin(M_PI / 6) - 1.0, 1e-12);
}

TEST(HopperGeometry, NoObstacleApertureIsTheNeckWidth) {
    HopperDef def;
    def.obstacle.reset();
    EXPECT_DOUBLE_EQ(Hopper(def).aperture(), 2.0);
}

TEST(HopperGeometry, InteriorFollowsTheHourglass) {
    const Hopper h{HopperDef{}};
    EXPECT_TRUE(h.inside({6.0, 16.0}));
    EXPECT_TRUE(h.inside({5.01, 16.0}));
    EXPECT_FALSE(h.inside({4.99, 16.0}));
    EXPECT_TRUE(h.inside({0.5, 30.0}));   // above the hopper: the full box width
    EXPECT_TRUE(h.inside({0.5, 2.0}));    // below the lower hopper
    EXPECT_FALSE(h.inside({6.0, 19.0}));  // inside the obstacle
    EXPECT_TRUE(h.insideObstacle({6.0, 19.5}));
    const double y = 20.0, half = 1.0 + 4.0 * std::tan(M_PI / 6);
    EXPECT_TRUE(h.inside({6.0 - half + 1e-9, y}));
    EXPECT_FALSE(h.inside({6.0 - half - 1e-9, y}));
}

TEST(HopperGeometry, SideWallsRunThroughThePeriodicEdgeAsOneSegment) {
    const Hopper h{HopperDef{}};
    const Boundary& b = h.boundary();
    EXPECT_EQ(b.segments.size(), 6u);  // per side: upper, lower, side wall
    EXPECT_EQ(b.corners.size(), 2u);   // the two neck edges
    const double rise = 5.0 / std::tan(M_PI / 6);
    bool found = false;
    for (const WallSegment& s : b.segments)
        if (s.a.x == 0.0 && s.b.x == 0.0) {
            EXPECT_NEAR(s.a.y, 16.0 + rise, 1e-12);
            EXPECT_NEAR(s.b.y, 16.0 - rise + 32.0, 1e-12);
            found = true;
        }
    EXPECT_TRUE(found);
}

TEST(HopperGeometry, SteepHopperWallsMeetTheirImagesAtTheEdge) {
    HopperDef def;
    def.angleDeg = 5.0;
    def.obstacle.reset();
    const Hopper h(def);
    EXPECT_EQ(h.boundary().segments.size(), 4u);  // no side wall is reached
    EXPECT_NEAR(h.halfWidthAt(0.0), 1.0 + 16.0 * std::tan(5.0 * M_PI / 180), 1e-12);
    EXPECT_NEAR(h.halfWidthAt(32.0 - 1e-12), h.halfWidthAt(0.0), 1e-9);
}

}  // namespace
}  // namespace hopperlab
