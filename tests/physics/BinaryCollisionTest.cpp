#include <gtest/gtest.h>

#include <cmath>

#include "ContactLaw.h"
#include "TestWorlds.h"
#include "TimeStep.h"

namespace hopperlab {
namespace {

using testing::quietWorldDef;

constexpr double kRadius = 0.1585, kMass = 7.89;

struct CollisionOutcome {
    double restitution;   // |relative normal velocity| after / before
    double contactTime;   // s, gap crossings interpolated linearly
    double energyBefore, energyAfter;
    double worstEnergyDrift;  // max |kinetic + spring - initial| during contact
};

// Two equal discs approach head-on along x (or at an offset `impact` in y)
// with relative speed 2 m/s, until they have separated again.
CollisionOutcome collide(const ContactDef& contact, double dtFraction, double impact = 0.0) {
    const double tc = collisionTime(contact, 0.5 * kMass);
    WorldDef def = quietWorldDef(dtFraction * tc);
    def.contact = contact;
    Particles p;
    p.add(5.0 - kRadius - 0.01, 50.0, kRadius, kMass);
    p.add(5.0 + kRadius + 0.01, 50.0 + impact, kRadius, kMass);
    p.vx = {1.0, -1.0};
    World w(def, Boundary{}, p);
    const double e0 = w.kineticEnergy();
    auto gap = [&] {
        const Particles& q = w.particles();
        return std::hypot(q.x[1] - q.x[0], q.y[1] - q.y[0]) - 2 * kRadius;
    };
    double previousGap = gap(), enter = -1, leave = -1, drift = 0;
    for (int s = 0; s < 100000 && leave < 0; ++s) {
        const double t0 = w.time();
        w.step();
        const double g = gap();
        const double crossing = t0 + def.dt * previousGap / (previousGap - g);
        if (previousGap > 0 && g <= 0) enter = crossing;
        if (previousGap <= 0 && g > 0) leave = crossing;
        previousGap = g;
        if (g < 0) drift = std::max(drift, std::fabs(w.kineticEnergy() + w.contactEnergy() - e0));
    }
    w.run(100);  // well apart now
    const Particles& q = w.particles();
    // Head-on only: the relative velocity stays along x.
    const double vRel = std::fabs(q.vx[1] - q.vx[0]);
    return {vRel / 2.0, leave - enter, e0, w.kineticEnergy(), drift};
}

TEST(BinaryCollision, HeadOnRestitutionMatchesAnalyticWithinOnePercent) {
    const ContactDef c;
    const double expected = restitution(c, 0.5 * kMass);
    const CollisionOutcome o = collide(c, RunDef{}.dtFraction);
    EXPECT_NEAR(o.restitution, expected, 0.01 * expected);
    EXPECT_NEAR(expected, 0.78, 0.01);  // SPEC: "restitution about 0.78"
}

TEST(BinaryCollision, HeadOnContactTimeMatchesAnalyticWithinOnePercent) {
    const ContactDef c;
    const double expected = collisionTime(c, 0.5 * kMass);
    const CollisionOutcome o = collide(c, RunDef{}.dtFraction);
    EXPECT_NEAR(o.contactTime, expected, 0.01 * expected);
    EXPECT_NEAR(expected, 6.3e-4, 0.1e-4);  // SPEC: "about 6.3e-4 s"
}

// Without damping the collision is elastic: kinetic energy after equals
// kinetic energy before to 5e-5 at the default dt = t_c / 50 (measured:
// 1.3e-5; the residue comes from the contact switching on and off between
// steps, not from the spring, and shrinks with dt).
TEST(BinaryCollision, UndampedHeadOnConservesEnergy) {
    ContactDef c;
    c.gammaN = 0.0;
    c.gammaT = 0.0;
    const CollisionOutcome o = collide(c, RunDef{}.dtFraction);
    EXPECT_NEAR(o.energyAfter, o.energyBefore, 5e-5 * o.energyBefore);
    const CollisionOutcome fine = collide(c, RunDef{}.dtFraction / 4);
    EXPECT_LT(std::fabs(fine.energyAfter - fine.energyBefore),
              std::fabs(o.energyAfter - o.energyBefore));
}

// An oblique undamped collision with friction high enough that the contact
// never slides: while the discs touch, kinetic (with rotation) plus spring
// energy stays within 1.5e-3 of the start at dt = t_c / 50 (measured 8.9e-4,
// the same as without friction: velocity Verlet's bounded O(dt^2) energy
// oscillation), and four times finer dt cuts it more than tenfold. When the contact opens, the
// tangential spring's energy is dropped with its history, as in LAMMPS, so
// the discs leave with at most the energy they came with.
TEST(BinaryCollision, UndampedObliqueStickingContactConservesEnergyWhileInContact) {
    ContactDef c;
    c.gammaN = 0.0;
    c.gammaT = 0.0;
    c.friction = 10.0;
    const CollisionOutcome o = collide(c, RunDef{}.dtFraction, 0.5 * kRadius);
    EXPECT_LT(o.worstEnergyDrift, 1.5e-3 * o.energyBefore);
    EXPECT_LT(collide(c, RunDef{}.dtFraction / 4, 0.5 * kRadius).worstEnergyDrift, o.worstEnergyDrift / 10);
    EXPECT_LE(o.energyAfter, o.energyBefore);
    EXPECT_GT(o.energyAfter, 0.9 * o.energyBefore);
}

TEST(BinaryCollision, ResolvedTimeStepIsTheDefaultFractionOfCollisionTime) {
    SceneDef scene;
    RunDef run;
    EXPECT_DOUBLE_EQ(resolveTimeStep(scene, run), run.dtFraction * collisionTime(scene.contact, 0.5 * 7.89));
    run.dt = 1e-5;
    EXPECT_DOUBLE_EQ(resolveTimeStep(scene, run), 1e-5);
}

}  // namespace
}  // namespace hopperlab
