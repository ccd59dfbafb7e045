#include <gtest/gtest.h>

#include <cmath>

#include "sim/BinaryCollision.h"
#include "sim/ContactLaw.h"
#include "TestWorlds.h"
#include "sim/TimeStep.h"

namespace hopperlab {
namespace {

constexpr double kRadius = 0.1585, kMass = 7.89;

// Two default discs meeting at 2 m/s, at a fraction of the pair's t_c.
BinaryCollisionResult collide(const ContactDef& contact, double dtFraction, double impact = 0.0,
                              Integrator integrator = Integrator::VelocityVerlet) {
    const double dt = dtFraction * collisionTime(contact, 0.5 * kMass);
    return simulateBinaryCollision(contact, kRadius, kMass, dt, integrator, impact);
}

// Velocity Verlet at the default dt = t_c / 50, impact at the start of a
// step: measured relative errors -1.8e-3 (restitution) and -2.7e-3 (contact
// time); asserted at 5e-3 and 6e-3. (Over the phase of the impact within a
// step the restitution error ranges from -2.2e-3 to +8.3e-3: Accuracy.h.)
TEST(BinaryCollision, HeadOnRestitutionMatchesAnalytic) {
    const ContactDef c;
    const double expected = restitution(c, 0.5 * kMass);
    const BinaryCollisionResult o = collide(c, RunDef{}.dtFraction);
    EXPECT_NEAR(o.restitution, expected, 5e-3 * expected);
    EXPECT_NEAR(expected, 0.78, 0.01);  // sim/README.md, "Time step": e = 0.78
}

TEST(BinaryCollision, HeadOnContactTimeMatchesAnalytic) {
    const ContactDef c;
    const double expected = collisionTime(c, 0.5 * kMass);
    const BinaryCollisionResult o = collide(c, RunDef{}.dtFraction);
    EXPECT_NEAR(o.contactTime, expected, 6e-3 * expected);
    EXPECT_NEAR(expected, 6.3e-4, 0.1e-4);  // sim/README.md, "Time step": t_c = 6.26e-4 s
}

// Without damping the collision is elastic: kinetic energy after equals
// kinetic energy before to 5e-5 at the default dt = t_c / 50 (measured:
// 1.3e-5; the residue comes from the contact switching on and off between
// steps, not from the spring, and shrinks with dt).
TEST(BinaryCollision, UndampedHeadOnConservesEnergy) {
    ContactDef c;
    c.gammaN = 0.0;
    c.gammaT = 0.0;
    const BinaryCollisionResult o = collide(c, RunDef{}.dtFraction);
    EXPECT_NEAR(o.energyAfter, o.energyBefore, 5e-5 * o.energyBefore);
    const BinaryCollisionResult fine = collide(c, RunDef{}.dtFraction / 4);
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
    const BinaryCollisionResult o = collide(c, RunDef{}.dtFraction, 0.5 * kRadius);
    EXPECT_LT(o.worstEnergyDrift, 1.5e-3 * o.energyBefore);
    EXPECT_LT(collide(c, RunDef{}.dtFraction / 4, 0.5 * kRadius).worstEnergyDrift, o.worstEnergyDrift / 10);
    EXPECT_LE(o.energyAfter, o.energyBefore);
    EXPECT_GT(o.energyAfter, 0.9 * o.energyBefore);
}

// Gear's predictor-corrector resolves the same collision far better at the
// same dt: measured relative errors -5.7e-6 (restitution) and -9.7e-6
// (contact time), within +-1.6e-5 over the impact's phase; asserted at 2e-5
// and 3e-5 (the 1% used before was some 1700 times the error).
TEST(BinaryCollision, GearPredictorCorrectorGivesTheAnalyticCollisionToo) {
    const ContactDef c;
    const BinaryCollisionResult o = collide(c, RunDef{}.dtFraction, 0.0, Integrator::Gear5);
    const double e = restitution(c, 0.5 * kMass), tc = collisionTime(c, 0.5 * kMass);
    EXPECT_NEAR(o.restitution, e, 2e-5 * e);
    EXPECT_NEAR(o.contactTime, tc, 3e-5 * tc);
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
