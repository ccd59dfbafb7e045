#include <gtest/gtest.h>

#include <cmath>

#include "sim/ContactLaw.h"
#include "TestWorlds.h"

// The tangential (Cundall-Strack) spring at its Coulomb cap, by hand, and an
// oblique impact of a disc on a flat wall swept from head-on to grazing,
// against the rigid-body solution (the benchmark of Chung & Ooi, Granular
// Matter 13 (2011) 643, test 6, for a disc).
namespace hopperlab {
namespace {

// Numbers that are exact in binary, so every value is compared exactly:
// kt = 8 N/m, mu = 0.5, Fn = 16 N (cap 8 N), dt = 0.25 s, no damping.
HookeHistoryLaw handLaw(double gammaT = 0.0) {
    HookeHistoryLaw law;
    law.kn = 100.0;
    law.kt = 8.0;
    law.mu = 0.5;
    law.gammaT = gammaT;
    law.friction = true;
    return law;
}

TEST(TangentialLaw, BelowTheCapTheSpringIsTheIntegratedSlip) {
    const HookeHistoryLaw law = handLaw();
    double xi = 0.0;
    EXPECT_EQ(law.tangentialForce(16.0, 4.0, 1.0, 0.25, xi), -8.0);  // xi = 1: -kt xi = -8, |8| not above 8
    EXPECT_EQ(xi, 1.0);
}

// Sliding stores the spring at the cap, xi = cap / kt; a reversed slip then
// unloads that spring (not the integrated slip), so the force falls to
// -kt (xi - |v| dt) before it changes sign and caps on the other side.
TEST(TangentialLaw, CappedSpringIsRescaledAndAReversedSlipUnloadsIt) {
    const HookeHistoryLaw law = handLaw();
    double xi = 0.0;
    // Slip +8 m/s for 0.25 s: xi = 2, -kt xi = -16 is capped to -8 and xi = 8 / 8 = 1.
    EXPECT_EQ(law.tangentialForce(16.0, 8.0, 1.0, 0.25, xi), -8.0);
    EXPECT_EQ(xi, 1.0);
    // Reverse at -2 m/s: xi = 1 - 0.5 = 0.5, Ft = -4 (same sign, half the cap).
    // Without the rescale xi would be 1.5 and Ft still -8.
    EXPECT_EQ(law.tangentialForce(16.0, -2.0, 1.0, 0.25, xi), -4.0);
    EXPECT_EQ(xi, 0.5);
    // Faster reverse at -8 m/s: xi = 0.5 - 2 = -1.5, +12 capped to +8, xi = -1.
    EXPECT_EQ(law.tangentialForce(16.0, -8.0, 1.0, 0.25, xi), 8.0);
    EXPECT_EQ(xi, -1.0);
    // Slip stops: the spring holds +8; the normal force halves: capped to +4, xi = -0.5.
    EXPECT_EQ(law.tangentialForce(16.0, 0.0, 1.0, 0.25, xi), 8.0);
    EXPECT_EQ(xi, -1.0);
    EXPECT_EQ(law.tangentialForce(8.0, 0.0, 1.0, 0.25, xi), 4.0);
    EXPECT_EQ(xi, -0.5);
    // The cap uses |Fn| (a damped contact may pull at the end): same as Fn = 8.
    EXPECT_EQ(law.tangentialForce(-8.0, 0.0, 1.0, 0.25, xi), 4.0);
    EXPECT_EQ(xi, -0.5);
}

// With damping the rescale keeps the damping out of the spring:
// xi = -(Ft + m gamma_t v) / kt (LAMMPS gran/hooke/history).
TEST(TangentialLaw, CappedSpringExcludesTheDampingForce) {
    const HookeHistoryLaw law = handLaw(2.0);  // gamma_t = 2 1/s, m_eff = 1 kg
    double xi = 0.0;
    // v = 4: xi = 1, damping 8, Ft = -8 - 8 = -16, capped -8, xi = -(-8 + 8) / 8 = 0.
    EXPECT_EQ(law.tangentialForce(16.0, 4.0, 1.0, 0.25, xi), -8.0);
    EXPECT_EQ(xi, 0.0);
    // v = 2: xi = 0.5, damping 4, Ft = -4 - 4 = -8: exactly at the cap, kept.
    EXPECT_EQ(law.tangentialForce(16.0, 2.0, 1.0, 0.25, xi), -8.0);
    EXPECT_EQ(xi, 0.5);
    // Reverse at v = -2: xi = 0, damping -4, Ft = +4.
    EXPECT_EQ(law.tangentialForce(16.0, -2.0, 1.0, 0.25, xi), 4.0);
    EXPECT_EQ(xi, 0.0);
}

// ---------------------------------------------------------------------------
// Oblique impact on a flat wall.

constexpr double kRadius = 0.1585, kMass = 7.89;

struct Rebound {
    double vx, vy, omega;
};

// A disc at rest in spin arriving at (vx, -vn) on the wall y = 1 (normal +y,
// no gravity), stepped until it has left; velocities after.
Rebound impact(const ContactDef& contact, double vx, double vn, double dtOverTc) {
    const double tc = collisionTime(contact, kMass);  // disc-wall: m_eff = m
    WorldDef def = testing::quietWorldDef(dtOverTc * tc);
    def.contact = contact;
    Boundary wall;
    wall.segments = {{{0.0, 1.0}, {10.0, 1.0}}};
    Particles p;
    p.add(2.0, 1.0 + kRadius + 0.001, kRadius, kMass);
    p.vx[0] = vx;
    p.vy[0] = -vn;
    World w(def, wall, p);
    const long long steps = (long long)((0.001 / vn + 3.0 * tc) / def.dt) + 10;
    w.run(steps);
    const Particles& q = w.particles();
    EXPECT_GT(q.y[0], 1.0 + kRadius) << "still touching the wall";
    return {q.vx[0], q.vy[0], q.omega[0]};
}

// Rigid-body impact of a disc (I = m r^2 / 2) with normal restitution e and
// Coulomb friction mu: gross sliding gives the tangential impulse mu (1 + e)
// m vn; it sticks (the contact point leaves at rest, vx' + r w' = 0) when
// vx < 3 mu (1 + e) vn, and then vx' = 2 vx / 3.
Rebound rigidBody(double vx, double vn, double e, double mu) {
    const double slide = mu * (1.0 + e) * vn;
    if (vx >= 3.0 * slide) return {vx - slide, e * vn, -2.0 * slide / kRadius};
    return {2.0 * vx / 3.0, e * vn, -2.0 * vx / (3.0 * kRadius)};
}

// The tangential spring makes the contact point oscillate at
// w_t = sqrt(kt / m_t), m_t = m / 3 for a disc, while it sticks. With kt
// chosen so that half a tangential period is twice the contact time
// (w_t = w_d / 2), the contact point is back at rest exactly when the disc
// leaves: the spring model then gives the rigid-body sticking answer.
ContactDef matchedContact(double mu, double gammaN) {
    ContactDef c;
    c.gammaN = gammaN;
    c.gammaT = 0.0;
    c.friction = mu;
    const double wd = M_PI / collisionTime(c, kMass);
    c.ktOverKn = kMass * 0.25 * wd * wd / 3.0 / c.kn;
    return c;
}

// Sticking regime: friction high enough that the cap binds only in the last
// instant of the contact (the normal force falls to zero while the spring
// is at its largest), at incidence angles 0 to 60 degrees from the normal.
// Undamped (e = 1): with normal damping the normal force crosses zero before
// the disc leaves (kn delta = m gamma_n v_n), the cap is then zero and the
// spring is reset to zero (as in LAMMPS), so the tangential rebound is not
// the rigid-body one (measured: 3-6% of the speed off at 30-60 degrees).
// Measured at dt = t_c / 200: |vx' - 2 vx / 3| <= 1.31e-3 m/s, |r w' + 2 vx / 3|
// <= 2.62e-3 m/s, |vy' - vn| <= 4.3e-7 m/s, rebound angle within 1.1e-3 rad
// (the contact opening and closing between steps, O(dt)); asserted at 5e-3 m/s
// for the spin, 2.5e-3 m/s for vx, 2e-6 m/s for vy and 2.5e-3 rad.
TEST(ObliqueWallImpact, StickingRegimeGivesTheRigidBodyRollingRebound) {
    const ContactDef c = matchedContact(10.0, 0.0);
    const double e = restitution(c, kMass);
    EXPECT_EQ(e, 1.0);
    for (double angle : {0.0, 10.0, 20.0, 30.0, 45.0, 60.0}) {
        const double a = angle * M_PI / 180.0, vx = 2.0 * std::sin(a), vn = 2.0 * std::cos(a);
        const Rebound got = impact(c, vx, vn, 1.0 / 200.0);
        const Rebound want = rigidBody(vx, vn, e, c.friction);
        EXPECT_NEAR(got.vx, want.vx, 2.5e-3) << angle;
        EXPECT_NEAR(got.vy, want.vy, 2e-6) << angle;
        EXPECT_NEAR(got.omega * kRadius, want.omega * kRadius, 5e-3) << angle;
        EXPECT_NEAR(std::atan2(got.vx, got.vy), std::atan2(want.vx, want.vy), 2.5e-3) << angle;
    }
}

// (Between the regimes, 60-70 degrees here, the spring model sticks and
// then slips back at the end; the rigid-body answer does not apply.)
// Sliding regime: friction 0.2 and incidence past the angle where the
// spring outruns the growing cap from the first step (vx / vn > mu kn / kt
// = 2.4, 68 degrees), so the contact slides throughout and the tangential
// impulse is mu times the normal one, exactly. Undamped, so that Fn >= 0
// throughout (the cap is mu |Fn|, and a damped contact pulls at the end).
// Measured at dt = t_c / 200: every velocity within 9e-8 m/s and r w'
// within 3.6e-8 m/s of the rigid-body values; asserted at 3e-7 m/s.
TEST(ObliqueWallImpact, SlidingRegimeGivesTheCoulombImpulse) {
    const ContactDef c = matchedContact(0.2, 0.0);
    const double e = restitution(c, kMass);
    for (double angle : {70.0, 75.0, 80.0, 85.0, 89.0}) {
        const double a = angle * M_PI / 180.0, vx = 2.0 * std::sin(a), vn = 2.0 * std::cos(a);
        const Rebound got = impact(c, vx, vn, 1.0 / 200.0);
        const Rebound want = rigidBody(vx, vn, e, c.friction);
        EXPECT_NEAR(got.vx, want.vx, 3e-7) << angle;
        EXPECT_NEAR(got.vy, want.vy, 3e-7) << angle;
        EXPECT_NEAR(got.omega * kRadius, want.omega * kRadius, 3e-7) << angle;
        EXPECT_NEAR(std::atan2(got.vx, got.vy), std::atan2(want.vx, want.vy), 3e-7 / vn) << angle;
    }
}

}  // namespace
}  // namespace hopperlab
