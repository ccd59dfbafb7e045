#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/BinaryCollision.h"
#include "sim/ContactLaw.h"
#include "sim/Placement.h"
#include "sim/TimeStep.h"

// Polydisperse placement (diameters uniform in d (1 +- p), mass with area)
// and the time step it implies (the lightest pair sets t_c).
namespace hopperlab {
namespace {

constexpr double kR0 = 0.1585, kM0 = 7.89;

// 1800 discs (near the capacity, 1813, of the default hopper for the
// largest disc) with p = 0.2, so radii in [0.1268, 0.1902].
TEST(Polydispersity, RadiiSpanTheRangeWithTheMeanRadius) {
    const Hopper hopper{HopperDef{}};
    ParticleDef def;
    def.count = 1800;
    def.polydispersity = 0.2;
    const Particles p = placeParticles(hopper, def, 11);
    ASSERT_EQ(p.size(), 1800);
    const double lo = kR0 * 0.8, hi = kR0 * 1.2;
    const auto [minIt, maxIt] = std::minmax_element(p.radius.begin(), p.radius.end());
    double sum = 0.0, ss = 0.0;
    for (double r : p.radius) sum += r;
    const double mean = sum / p.size();
    for (double r : p.radius) ss += (r - mean) * (r - mean);
    const double sd = std::sqrt(ss / (p.size() - 1));
    std::printf("radius min %.5f max %.5f mean %.5f sd %.5f\n", *minIt, *maxIt, mean, sd);
    // Inside the range, and reaching within 10/N of its width of both ends
    // (for uniform draws the chance of missing an end by more is e^-10).
    EXPECT_GE(*minIt, lo - 1e-15);
    EXPECT_LE(*maxIt, hi + 1e-15);
    EXPECT_LT(*minIt, lo + (hi - lo) * 10.0 / p.size());
    EXPECT_GT(*maxIt, hi - (hi - lo) * 10.0 / p.size());
    // Uniform: mean r0 with standard error (hi - lo) / sqrt(12 N) = 4.3e-4 m,
    // asserted at 4 of them; standard deviation (hi - lo) / sqrt(12) = 0.0183 m
    // within 5% (its own standard error is about 1.5% here).
    const double se = (hi - lo) / std::sqrt(12.0 * p.size());
    EXPECT_NEAR(mean, kR0, 4.0 * se);
    EXPECT_NEAR(sd, (hi - lo) / std::sqrt(12.0), 0.05 * (hi - lo) / std::sqrt(12.0));
}

TEST(Polydispersity, MassScalesWithAreaAndInertiaWithMassAndRadius) {
    const Hopper hopper{HopperDef{}};
    ParticleDef def;
    def.polydispersity = 0.3;
    const Particles p = placeParticles(hopper, def, 4);
    const double density = kM0 / (M_PI * kR0 * kR0);  // kg per m^2 of the mean disc
    double lightest = INFINITY;
    for (int i = 0; i < p.size(); ++i) {
        EXPECT_NEAR(p.mass[i], density * M_PI * p.radius[i] * p.radius[i], 1e-12 * p.mass[i]) << i;
        EXPECT_NEAR(p.invMass[i] * p.mass[i], 1.0, 1e-15);
        EXPECT_NEAR(p.invInertia[i], 2.0 / (p.mass[i] * p.radius[i] * p.radius[i]), 1e-12 * p.invInertia[i]);
        lightest = std::min(lightest, p.mass[i]);
    }
    // Every placed disc is at least as heavy as the time step assumes.
    EXPECT_GE(lightest, kM0 * 0.7 * 0.7 * (1.0 - 1e-12));
    EXPECT_LT(lightest, kM0 * 0.75 * 0.75);  // and the light end is used
}

// t_c of the pair of two lightest discs, m_eff = m (1 - p)^2 / 2, by hand:
// pi / sqrt(kn / m_eff - gamma_n^2 / 4).
TEST(Polydispersity, TimeStepComesFromTheLightestPair) {
    SceneDef scene;
    scene.particles.polydispersity = 0.25;
    const double meff = 0.5 * kM0 * 0.75 * 0.75;
    const double tc = M_PI / std::sqrt(1e8 / meff - 0.25 * 800.0 * 800.0);
    EXPECT_NEAR(sceneCollisionTime(scene), tc, 1e-12 * tc);
    RunDef run;
    EXPECT_NEAR(resolveTimeStep(scene, run), 0.02 * tc, 1e-12 * tc);
    EXPECT_NEAR(largestStableTimeStep(scene), tc / 5.0, 1e-12 * tc);
    // 0.75^2 lighter: t_c shorter by about 0.75 (exactly, without damping).
    EXPECT_LT(sceneCollisionTime(scene), 0.76 * sceneCollisionTime(SceneDef{}));
    // The simulated collision of two of the lightest discs lasts that long:
    // measured relative error -2.0e-3 at dt = t_c / 50 (the contact
    // switching on and off between steps), asserted at 5e-3.
    const BinaryCollisionResult c = simulateBinaryCollision(scene.contact, 0.75 * kR0, 0.75 * 0.75 * kM0,
                                                            resolveTimeStep(scene, run));
    EXPECT_NEAR(c.contactTime, tc, 5e-3 * tc);
}

}  // namespace
}  // namespace hopperlab
