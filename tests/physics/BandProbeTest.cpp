#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/Hopper.h"
#include "sim/Probes.h"
#include "sim/Random.h"
#include "sim/Sample.h"

// The velocity-density band at the neck (Probes.h) from hand-placed discs,
// and the counted flowrate Q against the hydrodynamic J = rho V W of a
// steady default run.
namespace hopperlab {
namespace {

// Default hopper: neck at y0 = 16 m, centre x = 6 m, W = 2 m; band half
// height 0.05 m, so the band is [5, 7] x [15.95, 16.05], area 0.2 m^2.
constexpr double kIn = 1e-9;  // "just inside" / "just outside" an edge, m

Particles handBuiltBand() {
    Particles p;
    auto disc = [&](double x, double y, double vy) {
        p.add(x, y, 0.1585, 7.89);
        p.vy.back() = vy;
        p.vx.back() = 100.0;  // the band measures v_y only
    };
    // Inside: the centre, and just inside each of the four edges.
    disc(6.0, 16.0, -1.0);
    disc(7.0 - kIn, 16.0, -2.0);
    disc(5.0 + kIn, 16.05 - kIn, -3.0);
    disc(6.0, 15.95 + kIn, 0.5);  // moving up
    disc(5.5, 16.0 + 0.04, -4.5);
    // Just outside each edge, with velocities that would show if counted.
    disc(7.0 + kIn, 16.0, -50.0);
    disc(5.0 - kIn, 16.0, -50.0);
    disc(6.0, 16.05 + kIn, -50.0);
    disc(6.0, 15.95 - kIn, 50.0);
    // Far away: above the neck and through the periodic edge.
    disc(6.0, 30.0, -70.0);
    disc(6.0, 0.01, -70.0);
    return p;
}

TEST(BandProbe, HandBuiltDiscsGiveTheDensityAndDownwardMeanVelocity) {
    const Hopper hopper{HopperDef{}};
    const BandSnapshot b = observeBand(handBuiltBand(), hopper, BandDef{});
    // Five centres inside 0.2 m^2.
    EXPECT_DOUBLE_EQ(b.density, 5.0 / 0.2);
    // -<v_y> = -(-1 - 2 - 3 + 0.5 - 4.5) / 5 = 2: positive for flow down through the neck.
    EXPECT_DOUBLE_EQ(b.velocity, 2.0);
}

TEST(BandProbe, UpwardFlowIsNegativeAndTheBandHeightScalesTheArea) {
    const Hopper hopper{HopperDef{}};
    Particles p;
    p.add(6.0, 16.0, 0.1585, 7.89);
    p.add(6.5, 16.09, 0.1585, 7.89);  // inside only the taller band
    p.vy = {0.5, 1.5};
    BandDef tall;
    tall.halfHeight = 0.1;
    const BandSnapshot thin = observeBand(p, hopper, BandDef{}), wide = observeBand(p, hopper, tall);
    EXPECT_DOUBLE_EQ(thin.density, 1.0 / 0.2);
    EXPECT_DOUBLE_EQ(thin.velocity, -0.5);
    EXPECT_DOUBLE_EQ(wide.density, 2.0 / 0.4);
    EXPECT_DOUBLE_EQ(wide.velocity, -1.0);
}

TEST(BandProbe, EmptyBandHasZeroDensityAndNoVelocity) {
    const Hopper hopper{HopperDef{}};
    Particles p;
    p.add(6.0, 16.2, 0.1585, 7.89);
    p.vy[0] = -3.0;
    const BandSnapshot b = observeBand(p, hopper, BandDef{});
    EXPECT_EQ(b.density, 0.0);
    EXPECT_TRUE(std::isnan(b.velocity));
    EXPECT_TRUE(std::isnan(observeBand(Particles{}, hopper, BandDef{}).velocity));
}

// A steady default run (414 discs, default obstacle): the counted flowrate
// Q (refills per second) against the hydrodynamic J = rho V W.
//
// Definition: J = <rho> <V> W, the product of the time averages (rho over
// every snapshot, V over the snapshots where the band is not empty), as
// Statistics.cpp computes it. That is the published J = rho V W, built
// from the two fields the study reports separately (the velocity-density
// relation is fitted to <V> against <rho>); the mean of rho V per snapshot,
// sum(v) / area, is the flux itself and differs from it by the covariance
// of rho and V and by the empty snapshots (V undefined there, rho V = 0).
// Both are computed here; the test holds the definition used.
//
// Tolerance: the statistical errors of both, measured in the run as batch
// means over its ten whole seconds [4 s, 14 s]: Q per second from the
// refill counts, J per second from that second's 80 snapshots. Asserted:
// |J - Q| within 3 combined standard errors, and the combined error below
// 6% of Q so the check has the power to see a J off by 20%. Measured (seed
// 1): Q = 88.8, J = 86.25 (<rho V> W = 86.84, 105 of 800 snapshots empty);
// the test prints its errors.
TEST(BandProbe, SteadyDefaultRunCountedAndHydrodynamicFlowratesAgree) {
    const SceneDef scene;
    RunDef run;
    run.duration = 14.0;
    run.warmup = 4.0;
    const SampleResult r = runSample(scene, run, sampleSeed(1, 0, 0));
    ASSERT_FALSE(r.failed) << r.failure;
    ASSERT_EQ(int(r.bandDensity.size()), run.band.snapshots);
    ASSERT_GE(r.refillsAtSecond.size(), 14u);
    const double W = scene.hopper.neckWidth;
    const int blocks = 10, per = run.band.snapshots / blocks;  // one second each
    auto hydrodynamic = [&](int from, int to, double* flux) {
        double rhoSum = 0.0, vSum = 0.0, fluxSum = 0.0;
        int vCount = 0;
        for (int k = from; k < to; ++k) {
            rhoSum += r.bandDensity[k];
            if (std::isfinite(r.bandVelocity[k])) {
                vSum += r.bandVelocity[k];
                ++vCount;
                fluxSum += r.bandDensity[k] * r.bandVelocity[k];
            }
        }
        if (flux) *flux = fluxSum / (to - from) * W;
        return (rhoSum / (to - from)) * (vSum / vCount) * W;
    };
    double flux = 0.0;
    const double J = hydrodynamic(0, run.band.snapshots, &flux);
    auto standardError = [](const std::vector<double>& v) {
        double m = 0.0, ss = 0.0;
        for (double x : v) m += x / v.size();
        for (double x : v) ss += (x - m) * (x - m);
        return std::sqrt(ss / (v.size() - 1) / v.size());
    };
    std::vector<double> qBlocks, jBlocks;
    for (int b = 0; b < blocks; ++b) {
        qBlocks.push_back(double(r.refillsAtSecond[4 + b] - r.refillsAtSecond[3 + b]));  // second 4+b .. 5+b
        jBlocks.push_back(hydrodynamic(b * per, (b + 1) * per, nullptr));
    }
    const double seQ = standardError(qBlocks), seJ = standardError(jBlocks), se = std::hypot(seQ, seJ);
    std::printf("Q %.2f +- %.2f 1/s, J = <rho><V>W %.2f +- %.2f, <rho V>W %.2f\n", r.flowrate, seQ, J, seJ, flux);
    EXPECT_GT(r.flowrate, 10.0);
    EXPECT_LT(se, 0.06 * r.flowrate);
    EXPECT_NEAR(J, r.flowrate, 3.0 * se);
    EXPECT_NEAR(flux, r.flowrate, 3.0 * se);
}

}  // namespace
}  // namespace hopperlab
