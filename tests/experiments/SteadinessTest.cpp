#include <gtest/gtest.h>

#include <cmath>

#include "sim/Probes.h"
#include "sim/Random.h"
#include "sim/Sample.h"
#include "results/Steadiness.h"
#include "TinyExperiment.h"

// The discharge curve N(t) and the steadiness check built on it.
namespace hopperlab {
namespace {

// Stored results of one point with S samples whose curves rise at `first`
// discs/s over the window's first half and `second` over its second, plus
// per-sample noise of +-`noise` discs on each count.
StoredResults curves(int samples, double first, double second, double noise, int K = 10) {
    StoredResults r;
    r.experiment = testing::tinyExperiment();
    r.points = 1;
    r.samples = samples;
    r.snapshots = K;
    r.failed.assign(std::size_t(samples), 0);
    for (int k = 0; k < K; ++k) r.snapshotTimes.push_back(bandSnapshotTime(r.experiment.run, k));
    const double tm = r.snapshotTimes[std::size_t(K / 2)];
    Random rng(11);
    for (int s = 0; s < samples; ++s)
        for (int k = 0; k < K; ++k) {
            const double t = r.snapshotTimes[std::size_t(k)];
            const double n = 100 + (t < tm ? first * t : first * tm + second * (t - tm)) + rng.uniform(-noise, noise);
            r.refillsAtSnapshot.push_back((long long)std::llround(n));
        }
    return r;
}

TEST(Steadiness, ASteadyFlowDoesNotDrift) {
    const std::vector<SteadinessCheck> c = checkSteadiness(curves(8, 50, 50, 3));
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].samples, 8);
    EXPECT_TRUE(c[0].tested());
    EXPECT_FALSE(c[0].drifts()) << c[0].difference << " +- " << c[0].stderror;
    EXPECT_NEAR(c[0].firstHalf, 50, 10);
}

TEST(Steadiness, AFlowStillSpeedingUpDrifts) {
    const std::vector<SteadinessCheck> c = checkSteadiness(curves(8, 40, 60, 3));
    ASSERT_EQ(c.size(), 1u);
    EXPECT_TRUE(c[0].drifts()) << c[0].difference << " +- " << c[0].stderror;
    EXPECT_NEAR(c[0].difference, 20, 8);
    EXPECT_LT(c[0].firstHalf, c[0].secondHalf);
}

TEST(Steadiness, FailedSamplesAndMissingCurvesAreLeftOutAndOneSampleIsNotTested) {
    StoredResults r = curves(3, 40, 60, 3);
    r.failed[0] = 1;
    r.refillsAtSnapshot[std::size_t(1 * r.snapshots + 4)] = -1;  // sample 1 lost one count
    const SteadinessCheck c = checkSteadiness(r)[0];
    EXPECT_EQ(c.samples, 1);
    EXPECT_FALSE(c.tested());
    EXPECT_FALSE(c.drifts());
    r.refillsAtSnapshot.clear();  // a file without curves
    EXPECT_TRUE(checkSteadiness(r).empty());
}

// A real sample's curve: one count per band snapshot, never falling, and its
// slope over the snapshots is the sample's flowrate to within the counts of
// the half slices at the window's ends (the snapshots sit mid-slice).
TEST(Steadiness, TheDischargeCurveOfASampleRisesAtItsFlowrate) {
    const Experiment e = testing::tinyExperiment();
    RunDef run = e.run;
    run.duration = 6;
    const SampleResult s = runSample(e.sceneAt(0), run, sampleSeed(5, 0, 0));
    ASSERT_FALSE(s.failed) << s.failure;
    ASSERT_EQ(s.refillsAtSnapshot.size(), std::size_t(run.band.snapshots));
    for (std::size_t k = 1; k < s.refillsAtSnapshot.size(); ++k)
        EXPECT_GE(s.refillsAtSnapshot[k], s.refillsAtSnapshot[k - 1]) << k;
    const int K = run.band.snapshots;
    const double span = bandSnapshotTime(run, K - 1) - bandSnapshotTime(run, 0);
    const double slice = (run.duration - run.warmup) / K;
    const double counted = double(s.refillsAtSnapshot.back() - s.refillsAtSnapshot.front());
    EXPECT_GT(s.refills, 20);
    EXPECT_NEAR(counted, s.flowrate * span, s.flowrate * slice + 3) << s.refills;
}

}  // namespace
}  // namespace hopperlab
