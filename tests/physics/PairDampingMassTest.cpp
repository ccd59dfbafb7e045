#include <gtest/gtest.h>

#include <cmath>

#include "TestWorlds.h"
#include "sim/ContactForces.h"
#include "sim/ContactLaw.h"

// The mass in a disc-disc dashpot against the closed form, on discs of
// unequal mass (issue 40, point 2). For equal discs the particle mass
// (m_i + m_j) / 2 is any one disc's mass and m_eff = m_i m_j / (m_i + m_j)
// is half of it, so the tests of DampingMass.* (equal discs) would pass a
// dashpot that took one disc's mass, or m_i / 2 for m_eff; with m_j = 3 m_i
// every reading gives another number.
namespace hopperlab {
namespace {

// Disc 0 (2 kg) at x = 4.5 and disc 1 (6 kg) at x = 5.5 - 2^-13, radius
// 0.5 each: the centres are 1 - 2^-13 apart (exact in binary, and so is
// its square root), the overlap is 2^-13 m exactly. They close at 2 m/s
// (v0 = +1, v1 = -1). The normal n points from disc 1 to disc 0 (-x), so
// v_n = (v0 - v1) . n = -2 m/s, and the normal force on disc 0 along n is
//   Fn = kn delta - m_damp gamma_n v_n = 1e8 x 2^-13 + 800 x 2 m_damp
//      = 12207.03125 + 1600 m_damp  N,
// with m_damp = m_eff = 2 x 6 / (2 + 6) = 1.5 kg:  Fn = 14607.03125 N,
// or m_damp = (2 + 6) / 2 = 4 kg (particle):       Fn = 18607.03125 N.
// (One disc's mass would give 15407.03125 or 21807.03125, m_i / 2
// 13807.03125.) Disc 0 is pushed along -x, disc 1 as hard along +x.
double pairForceOnDiscZero(DampingMass choice, double& onDiscOne) {
    Particles p;
    p.add(4.5, 50.0, 0.5, 2.0);
    p.add(5.5 - std::ldexp(1.0, -13), 50.0, 0.5, 6.0);
    p.vx = {1.0, -1.0};
    PairContacts pairs;
    pairs.first = {0};
    pairs.second = {1};
    pairs.xi = {0.0};
    ContactDef c;
    c.friction = 0.0;  // the normal force alone
    c.dampingMass = choice;
    addPairForces(p, pairs, HookeHistoryLaw::fromDef(c), 100.0, 1e-6);
    EXPECT_EQ(p.fy[0], 0.0);
    EXPECT_EQ(p.fy[1], 0.0);
    onDiscOne = p.fx[1];
    return p.fx[0];
}

TEST(PairDampingMass, TheDashpotForceOfUnequalDiscsIsTheClosedFormForEachChoice) {
    double one = 0.0;
    EXPECT_DOUBLE_EQ(pairForceOnDiscZero(DampingMass::Effective, one), -14607.03125);
    EXPECT_DOUBLE_EQ(one, 14607.03125);
    EXPECT_DOUBLE_EQ(pairForceOnDiscZero(DampingMass::Particle, one), -18607.03125);
    EXPECT_DOUBLE_EQ(one, 18607.03125);
}

// A head-on collision of a 7.89 kg and a 23.67 kg disc (m_j = 3 m_i,
// radius 0.1585) closing at 2 m/s, stepped with Gear's predictor-corrector
// at t_c / 100. The overlap obeys m_eff x'' = -kn x - m_damp gamma_n x',
// m_eff = 7.89 x 23.67 / 31.56 = 5.9175 kg, so (sim/README.md, "Contact law")
//   t_c = pi / sqrt(kn / m_eff - (gamma_n m_damp / (2 m_eff))^2),
//   e   = exp(-gamma_n (m_damp / m_eff) t_c / 2);
// with kn / m_eff = 16899028 1/s^2 and gamma_n = 800 1/s:
//   m_damp = m_eff:                 t_c = pi / sqrt(16899028 - 400^2)    = 7.6786e-4 s, e = 0.7355
//   m_damp = 15.78 kg (= 8/3 m_eff): t_c = pi / sqrt(16899028 - 1066.7^2) = 7.9132e-4 s, e = 0.4300
// (one disc's mass, 4/3 or 4 m_eff, would give e = 0.66 or 0.27). Momentum
// is conserved (the dashpot pushes both discs alike): the centre of mass
// moves at (7.89 - 23.67) / 31.56 = -0.5 m/s, and with the relative
// velocity 2 m/s reversed and scaled by e the light disc leaves at -0.5 -
// (3/4) 2 e and the heavy one at -0.5 + (1/4) 2 e. Gear's error at this dt
// is some 1e-6 (BinaryCollision.Gear*); asserted at 1e-4.
struct Collision {
    double restitution, contactTime, v0, v1;
};

Collision collide(DampingMass choice, double dt) {
    constexpr double r = 0.1585, m0 = 7.89, m1 = 3 * 7.89;
    WorldDef def = testing::quietWorldDef(dt);
    def.contact.dampingMass = choice;
    def.integrator = Integrator::Gear5;
    Particles p;
    p.add(5.0 - r - 0.01, 50.0, r, m0);
    p.add(5.0 + r + 0.01, 50.0, r, m1);
    p.vx = {1.0, -1.0};
    World w(def, Boundary{}, p);
    auto gap = [&] { return w.particles().x[1] - w.particles().x[0] - 2 * r; };
    double previous = gap(), enter = -1.0, leave = -1.0;
    for (long s = 0; s < 1000000 && leave < 0; ++s) {
        const double t0 = w.time();
        w.step();
        const double g = gap();
        const double crossing = t0 + dt * previous / (previous - g);
        if (previous > 0 && g <= 0) enter = crossing;
        if (previous <= 0 && g > 0) leave = crossing;
        previous = g;
    }
    w.run(100);
    const Particles& q = w.particles();
    return {(q.vx[1] - q.vx[0]) / 2.0, leave - enter, q.vx[0], q.vx[1]};
}

TEST(PairDampingMass, AHeadOnCollisionOfUnequalDiscsHasTheClosedFormRestitutionForEachChoice) {
    const double kn = 1e8, gammaN = 800.0, meff = 7.89 * 23.67 / (7.89 + 23.67);
    for (DampingMass choice : {DampingMass::Effective, DampingMass::Particle}) {
        const double mdamp = choice == DampingMass::Effective ? meff : 0.5 * (7.89 + 23.67);
        SCOPED_TRACE(mdamp);
        const double rate = gammaN * mdamp / meff;
        const double tc = M_PI / std::sqrt(kn / meff - 0.25 * rate * rate);
        const double e = std::exp(-0.5 * rate * tc);
        const Collision c = collide(choice, tc / 100.0);
        EXPECT_NEAR(c.restitution, e, 1e-4 * e);
        EXPECT_NEAR(c.contactTime, tc, 1e-4 * tc);
        EXPECT_NEAR(c.v0, -0.5 - 1.5 * e, 1e-4);
        EXPECT_NEAR(c.v1, -0.5 + 0.5 * e, 1e-4);
        // The numbers the comment above works out, so that the closed form here is the one meant.
        EXPECT_NEAR(e, choice == DampingMass::Effective ? 0.7355 : 0.4300, 1e-4);
    }
}

}  // namespace
}  // namespace hopperlab
