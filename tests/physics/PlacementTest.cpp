#include <gtest/gtest.h>

#include <cmath>

#include "sim/Placement.h"

namespace hopperlab {
namespace {

void expectNoOverlapAndInside(const Particles& p, const Hopper& h) {
    for (int i = 0; i < p.size(); ++i) {
        ASSERT_TRUE(h.inside({p.x[i], p.y[i]}, p.radius[i])) << "disc " << i;
        for (int j = i + 1; j < p.size(); ++j) {
            double dy = std::fabs(p.y[i] - p.y[j]);
            dy = std::min(dy, h.def().boxHeight - dy);
            ASSERT_GE(std::hypot(p.x[i] - p.x[j], dy), p.radius[i] + p.radius[j]) << i << " " << j;
        }
    }
}

TEST(Placement, DefaultCountStartsAboveTheNeckWithoutOverlap) {
    const Hopper h{HopperDef{}};
    const Particles p = placeParticles(h, ParticleDef{}, 1);
    ASSERT_EQ(p.size(), 414);
    expectNoOverlapAndInside(p, h);
    for (int i = 0; i < p.size(); ++i) EXPECT_GE(p.y[i], 16.0);
}

TEST(Placement, DenseCountContinuesIntoTheBottomOfTheBox) {
    const Hopper h{HopperDef{}};
    ParticleDef def;
    def.count = 2185;
    const Particles p = placeParticles(h, def, 1);
    expectNoOverlapAndInside(p, h);
    int below = 0;
    for (int i = 0; i < p.size(); ++i) below += p.y[i] < 16.0;
    EXPECT_GT(below, 0);
}

TEST(Placement, SeedPicksDifferentPositions) {
    const Hopper h{HopperDef{}};
    EXPECT_NE(placeParticles(h, ParticleDef{}, 1).x, placeParticles(h, ParticleDef{}, 2).x);
    EXPECT_EQ(placeParticles(h, ParticleDef{}, 3).x, placeParticles(h, ParticleDef{}, 3).x);
}

TEST(Placement, TooManyIsRejectedWithTheCapacity) {
    const Hopper h{HopperDef{}};
    ParticleDef def;
    def.count = placementCapacity(h, def) + 1;
    try {
        placeParticles(h, def, 1);
        FAIL() << "expected a rejection";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("at most " + std::to_string(def.count - 1)), std::string::npos);
    }
}

TEST(Placement, PolydisperseDiscsKeepTheirDensity) {
    const Hopper h{HopperDef{}};
    ParticleDef def;
    def.polydispersity = 0.2;
    const Particles p = placeParticles(h, def, 5);
    expectNoOverlapAndInside(p, h);
    for (int i = 0; i < p.size(); ++i) {
        EXPECT_NEAR(p.radius[i], 0.1585, 0.2 * 0.1585 + 1e-12);
        EXPECT_NEAR(p.mass[i] / (p.radius[i] * p.radius[i]), 7.89 / (0.1585 * 0.1585), 1e-9);
    }
}

}  // namespace
}  // namespace hopperlab
