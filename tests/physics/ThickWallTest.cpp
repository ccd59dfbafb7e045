#include <gtest/gtest.h>

#include <cmath>

#include "sim/ContactLaw.h"
#include "sim/Hopper.h"
#include "sim/Placement.h"
#include "TestWorlds.h"
#include "sim/TimeStep.h"

// Walls with a thickness r_w (HopperDef::wallThickness): every wall is the
// capsule of radius r_w around its core segment and every convex corner is
// rounded with the same radius (sim/README.md, "Geometry").
namespace hopperlab {
namespace {

constexpr double kRadius = 0.1585, kMass = 7.89;
constexpr double kThick = 0.1585;  // r_w = d/2, the reading the fidelity study tests

double defaultDt() { return RunDef{}.dtFraction * sceneCollisionTime(SceneDef{}); }

// One horizontal wall y = 1 of radius rw, from x = -5 to 5, in a tall box.
Boundary floorOf(double rw) {
    Boundary b;
    b.segments.push_back({{-5.0, 1.0}, {5.0, 1.0}, rw});
    return b;
}

// Under gravity the disc settles with its centre r + r_w above the core
// line, less the static compression m g / kn of the spring.
TEST(ThickWall, DiscRestsAtRadiusPlusThickness) {
    for (double rw : {0.0, 0.05, kThick, 0.4}) {
        SCOPED_TRACE(rw);
        WorldDef def = testing::quietWorldDef(defaultDt());
        def.gravityY = -10.0;
        Particles p;
        p.add(0.0, 1.0 + kRadius + rw + 0.01, kRadius, kMass);
        World w(def, floorOf(rw), p);
        w.run(stepsFor(1.0, def.dt));  // the bounce dies out in ~0.01 s (gamma_n = 800/s)
        const double expected = 1.0 + kRadius + rw - kMass * 10.0 / def.contact.kn;
        EXPECT_NEAR(w.particles().y[0], expected, 1e-9);
        EXPECT_NEAR(w.particles().vy[0], 0.0, 1e-9);
    }
}

// Dropped head-on on the wall without gravity: the rebound speed ratio is
// the flat-wall restitution (m_eff = m) whatever the thickness, and the
// motion of the thick wall is the thin wall's moved by r_w.
TEST(ThickWall, HeadOnRestitutionEqualsTheThinWalls) {
    auto bounce = [](double rw) {
        WorldDef def = testing::quietWorldDef(defaultDt());
        Particles p;
        p.add(0.0, 1.0 + kRadius + rw + 0.01, kRadius, kMass);
        p.vy[0] = -2.0;
        World w(def, floorOf(rw), p);
        w.run(stepsFor(0.03, def.dt));
        return w.particles().vy[0] / 2.0;
    };
    const double thin = bounce(0.0);
    EXPECT_NEAR(thin, restitution(ContactDef{}, kMass), 0.01 * thin);
    for (double rw : {0.05, kThick, 0.4}) {
        SCOPED_TRACE(rw);
        // Only the rounding of the start height differs: 1e-9 relative.
        EXPECT_NEAR(bounce(rw), thin, 1e-9 * thin);
    }
}

struct CornerThrow {
    double normalRatio;       // rebound / approach speed along the line to the corner
    double closestApproach;   // min distance from the centre to the corner's core point
    double maxEnergy, energyIn;
    double speedOut;
};

// A disc thrown at the left neck edge (5, 16) of a hopper with thick walls,
// from direction approachDeg (0: from the right), aimed at the corner.
CornerThrow throwAtThickCorner(double approachDeg, double friction, double speed, double startDistance) {
    HopperDef h;
    h.obstacle.reset();
    h.wallThickness = kThick;
    const Hopper hopper(h);
    WorldDef def;
    def.boxWidth = h.boxWidth;
    def.periodY = h.boxHeight;
    def.gravityY = 0.0;
    def.contact.friction = friction;
    def.dt = defaultDt();
    const double a = approachDeg * M_PI / 180.0;
    const Vec2 corner{5.0, 16.0}, dir{std::cos(a), std::sin(a)};
    Particles p;
    const Vec2 start = corner + startDistance * dir;
    p.add(start.x, start.y, kRadius, kMass);
    p.vx[0] = -speed * dir.x;
    p.vy[0] = -speed * dir.y;
    World w(def, hopper.boundary(), p);
    CornerThrow t{0, 1e9, 0, w.kineticEnergy(), 0};
    const long long steps = stepsFor(2.0 * startDistance / speed + 0.05, def.dt);
    for (long long s = 0; s < steps; ++s) {
        w.step();
        const Particles& q = w.particles();
        t.closestApproach = std::min(t.closestApproach, norm(Vec2{q.x[0], q.y[0]} - corner));
        t.maxEnergy = std::max(t.maxEnergy, w.kineticEnergy() + w.contactEnergy());
    }
    const Particles& q = w.particles();
    t.normalRatio = (q.vx[0] * dir.x + q.vy[0] * dir.y) / speed;
    t.speedOut = std::hypot(q.vx[0], q.vy[0]);
    return t;
}

// Head-on at the rounded corner the normal is the line of approach: the
// flat-wall restitution, and the centre stops r + r_w from the core point
// (less the overlap, under 1% of r at 2 m/s).
TEST(ThickWall, RoundedCornerBouncesWithFlatWallRestitution) {
    const double expected = restitution(ContactDef{}, kMass);
    for (double angle : {0.0, 15.0, -20.0, 29.0}) {
        SCOPED_TRACE(angle);
        const CornerThrow t = throwAtThickCorner(angle, 0.2, 2.0, kRadius + kThick + 0.02);
        EXPECT_NEAR(t.normalRatio, expected, 0.01 * expected);
        EXPECT_GT(t.closestApproach, kRadius + kThick - 0.02 * kRadius);
    }
}

// From every direction inside the hopper, 1 m away at 4 m/s: the disc never
// reaches into the wall beyond 10% of its radius and never gains energy.
TEST(ThickWall, RoundedCornerNeverGainsEnergy) {
    HopperDef h;
    h.obstacle.reset();
    h.wallThickness = kThick;
    const Hopper hopper(h);
    int thrown = 0;
    for (double angle = -85.0; angle <= 85.0; angle += 5.0) {
        const double a = angle * M_PI / 180.0;
        if (!hopper.inside({5.0 + std::cos(a), 16.0 + std::sin(a)}, kRadius + 0.01)) continue;
        ++thrown;
        for (double friction : {0.0, 0.2, 1.0}) {
            SCOPED_TRACE(::testing::Message() << "angle " << angle << " mu " << friction);
            const CornerThrow t = throwAtThickCorner(angle, friction, 4.0, 1.0);
            EXPECT_GT(t.closestApproach, kThick + 0.9 * kRadius);
            EXPECT_LE(t.maxEnergy, t.energyIn * (1.0 + 1e-9));
            EXPECT_LT(t.speedOut, 4.0);
        }
    }
    EXPECT_GE(thrown, 20);
}

// Around the left neck edge (5, 16), whose walls leave it at 120 and -120
// deg (30 deg from the vertical), a disc centred r + r_w - delta from the
// core point feels exactly one wall contact at every angle: within the
// corner's wedge (|angle| <= 30 deg) the rounded corner, with overlap delta
// exactly; beyond it one wall, whose core line is nearer than the corner, so
// the overlap is larger. The segment and corner regions meet without a gap
// or a double contact.
TEST(ThickWall, OneContactAroundTheNeckCorner) {
    HopperDef h;
    h.obstacle.reset();
    h.wallThickness = kThick;
    const Hopper hopper(h);
    const Vec2 corner{5.0, 16.0};
    const double delta = 1e-3;
    for (double angle = -59.0; angle <= 59.0; angle += 2.0) {
        SCOPED_TRACE(angle);
        const double a = angle * M_PI / 180.0;
        const Vec2 c = corner + (kRadius + kThick - delta) * Vec2{std::cos(a), std::sin(a)};
        Particles p;
        p.add(c.x, c.y, kRadius, kMass);
        WorldDef def;
        def.gravityY = 0.0;
        World w(def, hopper.boundary(), p);
        EXPECT_EQ(w.census().touchingWalls, 1);
        const double overlap = w.maxOverlapFraction() * kRadius;
        if (std::fabs(angle) <= 30.0)
            EXPECT_NEAR(overlap, delta, 1e-12);
        else
            EXPECT_GT(overlap, delta);
    }
}

// The side wall runs through the periodic edge y = Ly; a disc just above
// y = 0 meets it through its image, r + r_w from the core line x = 0.
TEST(ThickWall, SideWallAcrossThePeriodicEdge) {
    HopperDef h;
    h.obstacle.reset();
    h.wallThickness = kThick;
    const Hopper hopper(h);
    for (double y : {0.02, h.boxHeight - 0.02}) {
        SCOPED_TRACE(y);
        Particles p;
        p.add(kRadius + kThick - 1e-3, y, kRadius, kMass);
        WorldDef def;
        def.gravityY = 0.0;
        World w(def, hopper.boundary(), p);
        EXPECT_EQ(w.census().touchingWalls, 1);
        EXPECT_NEAR(w.maxOverlapFraction() * kRadius, 1e-3, 1e-12);
        EXPECT_GT(w.particles().fx[0], 0.0);
    }
}

// The nominal aperture is measured to the core lines, the clear one to the
// surface; thin walls make them one.
TEST(ThickWall, NominalAndClearApertures) {
    HopperDef thin, thick;
    thick.wallThickness = kThick;
    const Hopper a(thin), b(thick);
    EXPECT_DOUBLE_EQ(b.aperture(), a.aperture());
    EXPECT_DOUBLE_EQ(b.clearAperture(), a.aperture() - kThick);
    EXPECT_DOUBLE_EQ(a.clearAperture(), a.aperture());
    thin.obstacle.reset();
    thick.obstacle.reset();
    EXPECT_DOUBLE_EQ(Hopper(thick).aperture(), 2.0);
    EXPECT_DOUBLE_EQ(Hopper(thick).clearAperture(), 2.0 - 2.0 * kThick);
}

// Placement keeps every disc clear of the thick walls: no initial overlap,
// and every centre is r + r_w from every core line.
TEST(ThickWall, PlacementKeepsDiscsOutOfTheWalls) {
    SceneDef scene;
    scene.hopper.wallThickness = kThick;
    const Hopper hopper(scene.hopper);
    const Particles p = placeParticles(hopper, scene.particles, 7);
    ASSERT_EQ(p.size(), scene.particles.count);
    for (int i = 0; i < p.size(); ++i)
        for (double shift : {0.0, scene.hopper.boxHeight, -scene.hopper.boxHeight})
            ASSERT_GE(distanceToWalls({p.x[i], p.y[i] + shift}, hopper.boundary()), p.radius[i]) << i;
    WorldDef def;
    def.boxWidth = scene.hopper.boxWidth;
    def.periodY = scene.hopper.boxHeight;
    World w(def, hopper.boundary(), p);
    EXPECT_EQ(w.maxOverlapFraction(), 0.0);
}

}  // namespace
}  // namespace hopperlab
