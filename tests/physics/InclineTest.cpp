#include <gtest/gtest.h>

#include <cmath>

#include "TestWorlds.h"
#include "sim/TimeStep.h"

namespace hopperlab {
namespace {

// A disc on a flat floor with gravity tilted by alpha is a disc on a wall
// inclined at alpha. With mu = 0.2 and I = m r^2 / 2 the theory is:
//  - rotation free, tan(alpha) < 3 mu: rolls without slipping, a = (2/3) g sin(alpha);
//  - rotation free, tan(alpha) > 3 mu: slides while spinning up, a = g (sin(alpha) - mu cos(alpha));
//  - rotation locked (a block), tan(alpha) < mu: stays put (static friction from the spring);
//  - rotation locked, tan(alpha) > mu: slides, a = g (sin(alpha) - mu cos(alpha)).
constexpr double kRadius = 0.1585, kMass = 7.89, kG = 10.0, kMu = 0.2;

struct Incline {
    World world;
    double alpha;
};

Incline makeIncline(double alphaDeg, bool rotationLocked) {
    const double alpha = alphaDeg * M_PI / 180.0;
    SceneDef scene;
    WorldDef def = testing::quietWorldDef(RunDef{}.dtFraction * sceneCollisionTime(scene));
    def.gravityX = kG * std::sin(alpha);
    def.gravityY = -kG * std::cos(alpha);
    def.contact.friction = kMu;
    Boundary floor;
    floor.segments.push_back({{-1000.0, 1.0}, {1000.0, 1.0}});
    Particles p;
    // Start at the equilibrium overlap so the disc does not bounce.
    p.add(5.0, 1.0 + kRadius - kMass * kG * std::cos(alpha) / def.contact.kn, kRadius, kMass);
    if (rotationLocked) p.invInertia[0] = 0.0;
    return {World(def, floor, p), alpha};
}

// Acceleration along the slope from the velocity change over [1 s, 2 s],
// after the tangential spring has settled.
double measuredAcceleration(World& w) {
    w.run(stepsFor(1.0, w.def().dt));
    const double v1 = w.particles().vx[0];
    w.run(stepsFor(1.0, w.def().dt));
    return w.particles().vx[0] - v1;
}

TEST(Incline, FreeDiscRollsWithTwoThirdsGSinAlphaBelowThreeMu) {
    Incline inc = makeIncline(20.0, false);  // tan 20 = 0.36 < 3 mu = 0.6
    const double expected = 2.0 / 3.0 * kG * std::sin(inc.alpha);
    EXPECT_NEAR(measuredAcceleration(inc.world), expected, 0.01 * expected);
    const Particles& p = inc.world.particles();
    EXPECT_NEAR(p.omega[0] * kRadius, -p.vx[0], 0.01 * p.vx[0]);  // no slip
}

TEST(Incline, FreeDiscSlidesWithCoulombAccelerationAboveThreeMu) {
    Incline inc = makeIncline(40.0, false);  // tan 40 = 0.84 > 0.6
    const double expected = kG * (std::sin(inc.alpha) - kMu * std::cos(inc.alpha));
    EXPECT_NEAR(measuredAcceleration(inc.world), expected, 0.01 * expected);
    const Particles& p = inc.world.particles();
    EXPECT_LT(-p.omega[0] * kRadius, 0.99 * p.vx[0]);  // still slipping
}

TEST(Incline, LockedDiscStaysPutBelowMu) {
    Incline inc = makeIncline(8.0, true);  // tan 8 = 0.14 < mu
    const double x0 = inc.world.particles().x[0];
    inc.world.run(stepsFor(2.0, inc.world.def().dt));
    // Creep bounded by the spring's stretch m g sin(alpha) / kt ~ 1e-6 m.
    EXPECT_NEAR(inc.world.particles().x[0], x0, 1e-5);
    EXPECT_NEAR(inc.world.particles().vx[0], 0.0, 1e-5);
}

TEST(Incline, LockedDiscSlidesWithCoulombAccelerationAboveMu) {
    Incline inc = makeIncline(20.0, true);  // tan 20 = 0.36 > mu
    const double expected = kG * (std::sin(inc.alpha) - kMu * std::cos(inc.alpha));
    EXPECT_NEAR(measuredAcceleration(inc.world), expected, 0.01 * expected);
}

}  // namespace
}  // namespace hopperlab
