#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/BinaryCollision.h"
#include "sim/ContactLaw.h"
#include "TestWorlds.h"

// Orders of accuracy on a smooth problem: a disc resting on a wall under
// gravity, pushed below its equilibrium overlap and let go. It never leaves
// the wall (amplitude half the equilibrium overlap), the contact is
// undamped and frictionless, so the force is a linear spring that never
// switches: y(t) = y_eq - A cos(w t), w = sqrt(kn / m), exactly.
namespace hopperlab {
namespace {

constexpr double kRadius = 0.1585, kMass = 7.89, kKn = 1e4, kGravity = 10.0;

struct Errors {
    double position = 0.0, velocity = 0.0;  // largest |error| over the run, m and m/s
};

Errors springErrors(Integrator integrator, int stepsPerPeriod) {
    const double w = std::sqrt(kKn / kMass), period = 2.0 * M_PI / w;
    WorldDef def = testing::quietWorldDef(period / stepsPerPeriod);
    def.gravityY = -kGravity;
    def.contact.kn = kKn;
    def.contact.gammaN = 0.0;
    def.contact.gammaT = 0.0;
    def.contact.friction = 0.0;
    def.integrator = integrator;
    Boundary wall;
    wall.segments = {{{0.0, 1.0}, {10.0, 1.0}}};
    const double equilibrium = kMass * kGravity / kKn;  // overlap at rest, 7.9 mm
    const double amplitude = 0.5 * equilibrium;
    const double yEq = 1.0 + kRadius - equilibrium;
    Particles p;
    p.add(5.0, yEq - amplitude, kRadius, kMass);
    World world(def, wall, p);
    Errors e;
    for (int s = 1; s <= 2 * stepsPerPeriod; ++s) {  // two periods
        world.step();
        const double t = world.time();
        const double y = yEq - amplitude * std::cos(w * t), v = amplitude * w * std::sin(w * t);
        e.position = std::max(e.position, std::fabs(world.particles().y[0] - y));
        e.velocity = std::max(e.velocity, std::fabs(world.particles().vy[0] - v));
    }
    return e;
}

// Least-squares slope of log(error) against log(dt).
double slope(const std::vector<int>& stepsPerPeriod, const std::vector<double>& errors) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const int n = int(errors.size());
    for (int k = 0; k < n; ++k) {
        const double x = std::log(1.0 / stepsPerPeriod[k]), y = std::log(errors[k]);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

struct Orders {
    double position, velocity;
};

Orders measuredOrders(Integrator integrator, const std::vector<int>& stepsPerPeriod) {
    std::vector<double> ep, ev;
    for (int n : stepsPerPeriod) {
        const Errors e = springErrors(integrator, n);
        ep.push_back(e.position);
        ev.push_back(e.velocity);
    }
    return {slope(stepsPerPeriod, ep), slope(stepsPerPeriod, ev)};
}

// Measured slopes over 25-200 steps per period: Verlet 2.00 (position,
// errors 1.2e-4 ... 1.8e-6 m) and 2.00 (velocity).
TEST(IntegratorOrder, VelocityVerletIsSecondOrder) {
    const Orders o = measuredOrders(Integrator::VelocityVerlet, {25, 50, 100, 200});
    EXPECT_NEAR(o.position, 2.0, 0.3);
    EXPECT_NEAR(o.velocity, 2.0, 0.3);
}

// Gear, position: measured slope 5.07 (errors 1.5e-6 ... 4.0e-11 m), asserted
// at least 5 - 0.3, the fifth order GearIntegrator.h promises (the corrector
// with the 4-value coefficients 1/6, 5/6, 1/3, 0 gives 4.0 here, which a
// bound of 4 - 0.3 would let through). Velocity: measured 3.2, tending to 3.0 (ratios 12.2,
// 8.0, 8.0 per halving): the start r3 = r4 = 0 (GearIntegrator.h) misses
// the fourth derivative w^4 A at t = 0, a velocity error of O(dt^3) in the
// first step that the undamped oscillator keeps; asserted at least 3 - 0.3.
TEST(IntegratorOrder, GearIsFifthOrderInPosition) {
    const Orders o = measuredOrders(Integrator::Gear5, {25, 50, 100, 200});
    EXPECT_GE(o.position, 5.0 - 0.3);
    EXPECT_GE(o.velocity, 3.0 - 0.3);
}

}  // namespace
}  // namespace hopperlab
