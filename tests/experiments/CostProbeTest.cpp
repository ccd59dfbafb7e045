#include <gtest/gtest.h>

#include <set>

#include "execution/CostEstimate.h"
#include "sim/Random.h"
#include "sim/Sample.h"
#include "TinyExperiment.h"

namespace hopperlab {
namespace {

TEST(CostProbe, PointsAreDistinctAndSpreadOverTheSweep) {
    const std::vector<int> p = probePoints(259, 14);
    ASSERT_EQ(p.size(), 14u);
    EXPECT_EQ(std::set<int>(p.begin(), p.end()).size(), p.size());
    for (std::size_t k = 1; k < p.size(); ++k) EXPECT_GT(p[k], p[k - 1]);
    EXPECT_LT(p.front(), 259 / 14);
    EXPECT_GE(p.back(), 259 - 259 / 14);
    // An outer axis of 5 values x 12 inner points: each value gets 2 probes.
    const std::vector<int> q = probePoints(60, 10);
    for (int outer = 0; outer < 5; ++outer) {
        int inBlock = 0;
        for (int k : q) inBlock += k / 12 == outer;
        EXPECT_EQ(inBlock, 2) << "outer value " << outer;
    }
    EXPECT_EQ(probePoints(3, 10), (std::vector<int>{0, 1, 2}));  // never more probes than points
}

TEST(CostProbe, RunsSampleZeroOfEachProbedPointAndScalesItsCost) {
    const Experiment e = testing::tinyExperiment();
    const ProbeEstimate est = probeCost(e, 2, 2);
    ASSERT_EQ(est.probes.size(), 2u);
    double wall = 0.0, steps = 0.0;
    for (const ProbeSample& p : est.probes) {
        ASSERT_TRUE(p.failure.empty()) << p.failure;
        EXPECT_GT(p.wallSeconds, 0.0);
        // The very sample `run` computes first at that point: same seed, same flowrate.
        const SampleResult r = runSample(e.sceneAt(p.point), e.run, sampleSeed(e.run.seed, p.point, 0));
        EXPECT_EQ(p.flowrate, r.flowrate);
        EXPECT_EQ(p.particleSteps, double(r.steps) * e.sceneAt(p.point).particles.count);
        wall += p.wallSeconds;
        steps += p.particleSteps;
    }
    EXPECT_NEAR(est.nsPerParticleStep, 1e9 * wall / steps, 1e-12 * est.nsPerParticleStep);
    const double whole = totalParticleSteps(e) * wall / steps;
    EXPECT_NEAR(est.coreSeconds, whole, 1e-12 * whole);
    EXPECT_GE(est.nsError, 0.0);
    EXPECT_GE(est.wallSeconds, 0.0);
}

}  // namespace
}  // namespace hopperlab
