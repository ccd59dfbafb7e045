#include <gtest/gtest.h>

#include <cmath>

#include "sim/ContactLaw.h"
#include "sim/Hopper.h"
#include "TestWorlds.h"
#include "sim/TimeStep.h"

namespace hopperlab {
namespace {

constexpr double kRadius = 0.1585, kMass = 7.89;

struct Bounce {
    double speedIn, speedOut;
    double normalIn, normalOut;  // velocity along the line to the corner
    double maxEnergy, energyIn;
    bool stayedInside;
    double closestApproach;      // min distance from the disc centre to the corner
};

// A disc in the default hopper (no obstacle, no gravity) thrown at the left
// neck edge (5, 16), where the upper and lower hopper walls meet, arriving
// from direction `approachDeg` (0: from the right, inside the neck) and
// aimed at the corner point.
Bounce throwAtCorner(double approachDeg, double friction, double speedIn = 2.0,
                     double startDistance = kRadius + 0.02) {
    HopperDef h;
    h.obstacle.reset();
    const Hopper hopper(h);
    SceneDef scene;
    WorldDef def;
    def.boxWidth = h.boxWidth;
    def.periodY = h.boxHeight;
    def.gravityY = 0.0;
    def.contact.friction = friction;
    def.dt = RunDef{}.dtFraction * sceneCollisionTime(scene);
    const double a = approachDeg * M_PI / 180.0;
    const Vec2 corner{5.0, 16.0}, dir{std::cos(a), std::sin(a)};
    Particles p;
    const Vec2 start = corner + startDistance * dir;
    p.add(start.x, start.y, kRadius, kMass);
    p.vx[0] = -speedIn * dir.x;
    p.vy[0] = -speedIn * dir.y;
    World w(def, hopper.boundary(), p);
    Bounce b{speedIn, 0, -speedIn, 0, 0, w.kineticEnergy(), true, 1e9};
    const long long steps = stepsFor(2.0 * startDistance / speedIn + 0.05, def.dt);
    for (long long s = 0; s < steps; ++s) {
        w.step();
        const Particles& q = w.particles();
        const Vec2 c{q.x[0], q.y[0]};
        b.stayedInside = b.stayedInside && hopper.inside(c);
        b.closestApproach = std::min(b.closestApproach, norm(c - corner));
        b.maxEnergy = std::max(b.maxEnergy, w.kineticEnergy() + w.contactEnergy());
    }
    const Particles& q = w.particles();
    b.speedOut = std::hypot(q.vx[0], q.vy[0]);
    b.normalOut = q.vx[0] * dir.x + q.vy[0] * dir.y;
    return b;
}

// Head-on at the corner point: the contact normal is the line of approach,
// so the speed ratio is the restitution of a flat wall (m_eff = m).
TEST(CornerBounce, HeadOnAtNeckEdgeBouncesWithFlatWallRestitution) {
    const double expected = restitution(ContactDef{}, kMass);
    for (double angle : {0.0, 15.0, -20.0, 29.0}) {
        SCOPED_TRACE(angle);
        const Bounce b = throwAtCorner(angle, 0.2);
        EXPECT_NEAR(b.normalOut / -b.normalIn, expected, 0.01 * expected);
        EXPECT_TRUE(b.stayedInside);
    }
}

// Thrown from 1 m away at the corner point from every direction inside the
// hopper (outside the corner's wedge it meets a wall first, near its end),
// the disc never passes through, never comes closer to the corner than 90%
// of its radius at 4 m/s, and never gains energy.
TEST(CornerBounce, NeverPassesThroughAndNeverGainsEnergy) {
    const Hopper hopper{[] { HopperDef h; h.obstacle.reset(); return h; }()};
    int thrown = 0;
    for (double angle = -85.0; angle <= 85.0; angle += 5.0) {
        const double a = angle * M_PI / 180.0;
        if (!hopper.inside({5.0 + std::cos(a), 16.0 + std::sin(a)}, kRadius + 0.01)) continue;
        ++thrown;
        for (double friction : {0.0, 0.2, 1.0}) {
            SCOPED_TRACE(::testing::Message() << "angle " << angle << " mu " << friction);
            const Bounce b = throwAtCorner(angle, friction, 4.0, 1.0);
            EXPECT_TRUE(b.stayedInside);
            EXPECT_GT(b.closestApproach, 0.9 * kRadius);
            EXPECT_LE(b.maxEnergy, b.energyIn * (1.0 + 1e-9));
            EXPECT_LT(b.speedOut, b.speedIn);
        }
    }
    EXPECT_GE(thrown, 25);
}

}  // namespace
}  // namespace hopperlab
