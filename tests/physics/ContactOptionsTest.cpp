#include <gtest/gtest.h>

#include <cmath>

#include "sim/BinaryCollision.h"
#include "sim/ContactLaw.h"
#include "TestWorlds.h"
#include "sim/TimeStep.h"

// The scene options of the contact law that the published text leaves open:
// a separate wall friction and the mass in the dashpot (sim/README.md,
// "Contact law").
namespace hopperlab {
namespace {

constexpr double kRadius = 0.1585, kMass = 7.89;

double defaultDt() { return RunDef{}.dtFraction * sceneCollisionTime(SceneDef{}); }

// A disc resting on the floor y = 0 slides at v0 without spin. While it
// slides, Coulomb friction mu_w m g decelerates it and spins it up; for a
// solid disc (I = m r^2 / 2) slip ends at t_s = v0 / (3 mu_w g), rolling at
// 2 v0 / 3. Halfway through, v = v0 - mu_w g t_s / 2 = 5 v0 / 6 whatever mu_w,
// at a time that depends on mu_w alone: the wall friction, not the discs'.
struct Slide {
    double velocityAt(double t) const {
        WorldDef def = testing::quietWorldDef(defaultDt());
        def.gravityY = -10.0;
        def.contact = contact;
        Boundary floor;
        floor.segments.push_back({{-50.0, 0.0}, {50.0, 0.0}});
        Particles p;
        // At rest on the floor: the spring carries m g.
        p.add(1.0, kRadius - kMass * 10.0 / contact.kn, kRadius, kMass);
        p.vx[0] = v0;
        World w(def, floor, p);
        w.run(stepsFor(t, def.dt));
        return w.particles().vx[0];
    }
    ContactDef contact;
    double v0 = 3.0;
};

TEST(WallFriction, SlidingOnAWallFollowsTheWallFriction) {
    for (double wallMu : {0.1, 0.5, 0.9}) {
        SCOPED_TRACE(wallMu);
        Slide s;
        s.contact.friction = 0.2;
        s.contact.wallFriction = wallMu;
        const double slipEnds = s.v0 / (3.0 * wallMu * 10.0);
        // Halfway: 5 v0 / 6 = 2.5 m/s. The sliding friction settles on mu_w m g
        // within a few collision times of 0.6 ms (the spring loads in
        // mu_w m g / kt / v0 ~ 1e-5 s): 0.2% of v0 covers it.
        EXPECT_NEAR(s.velocityAt(0.5 * slipEnds), 2.5, 0.002 * s.v0);
        // Past slip it rolls at 2 v0 / 3 (rolling has no resistance here).
        EXPECT_NEAR(s.velocityAt(1.5 * slipEnds), 2.0, 0.002 * s.v0);
    }
}

TEST(WallFriction, UnsetFollowsTheParticleFriction) {
    Slide a, b;
    a.contact.friction = 0.4;
    b.contact.friction = 0.4;
    b.contact.wallFriction = 0.4;
    const double t = 0.5 * a.v0 / (3.0 * 0.4 * 10.0);
    EXPECT_EQ(a.velocityAt(t), b.velocityAt(t));
    EXPECT_NEAR(a.velocityAt(t), 2.5, 0.002 * a.v0);
}

// Frictionless discs on a frictional wall: the wall still spins the disc
// (torques are kept when either law has friction).
TEST(WallFriction, FrictionlessDiscsStillFeelAFrictionalWall) {
    Slide s;
    s.contact.friction = 0.0;
    s.contact.wallFriction = 0.5;
    EXPECT_NEAR(s.velocityAt(0.5 * s.v0 / (3.0 * 0.5 * 10.0)), 2.5, 0.002 * s.v0);
}

// The particle damping mass damps a pair of equal discs with m = 2 m_eff:
// the oscillator m_eff x'' = -kn x - m gamma_n x' has twice the damping rate,
// so e = exp(-gamma_n t_c) with t_c = pi / sqrt(kn / m_eff - gamma_n^2).
TEST(DampingMass, ParticleMassDoublesThePairDamping) {
    ContactDef c;
    c.dampingMass = DampingMass::Particle;
    const double meff = 0.5 * kMass;
    const double tc = M_PI / std::sqrt(c.kn / meff - c.gammaN * c.gammaN);
    EXPECT_NEAR(collisionTime(c, meff, kMass), tc, 1e-15);
    EXPECT_NEAR(restitution(c, meff, kMass), std::exp(-c.gammaN * tc), 1e-15);
    // Velocity Verlet's restitution error is first order in dt (the damping
    // force jumps when the contact opens): measured +1.3% at t_c / 50 and
    // +0.3% at t_c / 200 for this damping. The tolerances are about 1.5x that.
    const double e = std::exp(-c.gammaN * tc);
    const BinaryCollisionResult coarse = simulateBinaryCollision(c, kRadius, kMass, 0.02 * tc);
    EXPECT_NEAR(coarse.restitution, e, 0.02 * e);
    EXPECT_NEAR(coarse.contactTime, tc, 0.01 * tc);
    const BinaryCollisionResult r = simulateBinaryCollision(c, kRadius, kMass, 0.005 * tc);
    EXPECT_NEAR(r.restitution, e, 0.005 * e);
    EXPECT_LT(std::fabs(r.restitution - e), 0.5 * std::fabs(coarse.restitution - e));
    // The effective mass gives a much livelier bounce: 0.78 against 0.60.
    EXPECT_GT(restitution(ContactDef{}, meff) - r.restitution, 0.15);
}

// Against a wall m_eff is the disc's mass, so both readings agree.
TEST(DampingMass, WallContactsAreTheSameInBothReadings) {
    auto bounce = [](DampingMass m) {
        WorldDef def = testing::quietWorldDef(defaultDt());
        def.contact.dampingMass = m;
        Boundary floor;
        floor.segments.push_back({{-5.0, 0.0}, {5.0, 0.0}});
        Particles p;
        p.add(0.0, kRadius + 0.01, kRadius, kMass);
        p.vy[0] = -2.0;
        World w(def, floor, p);
        w.run(stepsFor(0.03, def.dt));
        return w.particles().vy[0];
    };
    EXPECT_EQ(bounce(DampingMass::Effective), bounce(DampingMass::Particle));
}

// dt auto follows the stiffest contact: the pair's collision is longer with
// the particle mass, and a disc on a wall (m_eff = m) can be the shorter one.
TEST(DampingMass, TimeStepUsesTheShorterCollision) {
    SceneDef s;
    s.contact.dampingMass = DampingMass::Particle;
    const double m = s.particles.mass;
    const double pair = collisionTime(s.contact, 0.5 * m, m), wall = collisionTime(s.contact, m);
    EXPECT_DOUBLE_EQ(sceneCollisionTime(s), std::min(pair, wall));
    EXPECT_GT(sceneCollisionTime(s), sceneCollisionTime(SceneDef{}));
    // A heavily damped scene where the pair nearly stops oscillating: the
    // wall's collision is then the shorter.
    s.contact.gammaN = 4500.0;
    EXPECT_LT(wall, collisionTime(s.contact, 0.5 * m, m));
    EXPECT_DOUBLE_EQ(sceneCollisionTime(s), collisionTime(s.contact, m));
}

}  // namespace
}  // namespace hopperlab
