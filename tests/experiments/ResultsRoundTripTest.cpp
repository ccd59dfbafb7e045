#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/Hopper.h"
#include "sim/Random.h"
#include "experiment/ExperimentLoader.h"
#include "figures/RunReport.h"
#include "results/Analysis.h"
#include "results/ResultsFile.h"
#include "results/Statistics.h"
#include "sim/TimeStep.h"
#include "MadeUpResults.h"
#include "TinyExperiment.h"
#include "ScratchFolder.h"

// readResults(writeResults(x)) against x field by field, with every number
// made up here (no simulation) and every derived number (means, standard
// errors, J) computed here by hand, NaNs included.
namespace hopperlab {
namespace {

namespace fs = std::filesystem;
using namespace testing;

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

TEST(ResultsRoundTrip, EveryStoredFieldIsWhatWasWrittenNaNsIncluded) {
    const testing::ScratchFolder dir("roundtrip");
    const Experiment e = testing::tinyExperiment();
    ASSERT_EQ(e.pointCount(), kP);
    ASSERT_EQ(e.run.samples, kS);
    ASSERT_EQ(e.run.band.snapshots, kK);
    const std::string path = (dir / "results.h5").string();
    writeResults(path, e, madeUpResult(e));
    const StoredResults r = readResults(path);

    EXPECT_EQ(r.experiment.name, "tiny");
    EXPECT_EQ(r.points, kP);
    EXPECT_EQ(r.samples, kS);
    EXPECT_EQ(r.snapshots, kK);
    ASSERT_EQ(r.flowrateSamples.size(), std::size_t(kP * kS));
    ASSERT_EQ(r.bandDensity.size(), std::size_t(kP * kS * kK));
    ASSERT_EQ(r.bandVelocity.size(), std::size_t(kP * kS * kK));
    ASSERT_EQ(r.flowrateMean.size(), std::size_t(kP));
    // Aperture: the neck width (2 m) without the obstacle; with D = 2 m at
    // H = 3 m in the 30-degree hopper, 1.3660254 m (HopperGeometryTest).
    EXPECT_NEAR(r.apertureOverD[0], 2.0 / 0.317, 1e-12);
    EXPECT_NEAR(r.apertureOverD[1], 1.3660254 / 0.317, 1e-6);
    ASSERT_EQ(r.aperture.size(), std::size_t(kP));
    EXPECT_NEAR(r.aperture[0], 2.0, 1e-12);
    EXPECT_NEAR(r.aperture[1], 1.3660254, 1e-6);
    EXPECT_EQ(r.clearAperture, r.aperture);  // thin walls
    // The band snapshots' times: the middle of K equal slices of [warmup, duration].
    ASSERT_EQ(r.snapshotTimes.size(), std::size_t(kK));
    for (int b = 0; b < kK; ++b) EXPECT_NEAR(r.snapshotTimes[std::size_t(b)], 1.0 + (b + 0.5) * 1.5 / kK, 1e-12);
    ASSERT_EQ(r.refillsAtSnapshot.size(), std::size_t(kP * kS * kK));
    // Which samples failed, why, and every seed.
    ASSERT_EQ(r.failed.size(), std::size_t(kP * kS));
    ASSERT_EQ(r.failure.size(), std::size_t(kP * kS));
    ASSERT_EQ(r.seeds.size(), std::size_t(kP * kS));
    for (int k = 0; k < kP; ++k)
        for (int j = 0; j < kS; ++j) {
            const std::size_t at = std::size_t(k * kS + j);
            EXPECT_EQ(r.failed[at], failedSample(k, j) ? 1 : 0) << at;
            EXPECT_EQ(r.failure[at], failedSample(k, j) ? "overlap, \"deep\", at t = 2 s" : "") << at;
            EXPECT_EQ(r.seeds[at], sampleSeed(5, std::uint64_t(k), std::uint64_t(j))) << at;
            for (int b = 0; b < kK; ++b)
                EXPECT_EQ(r.refillsAtSnapshot[at * kK + std::size_t(b)], failedSample(k, j) ? -1 : refillsOf(k, j, b));
        }
    for (int k = 0; k < kP; ++k) {
        std::vector<double> q;
        double rhoSum = 0.0, vSum = 0.0;
        int rhoCount = 0, vCount = 0;
        for (int j = 0; j < kS; ++j) {
            const bool failed = failedSample(k, j);
            EXPECT_TRUE(same(r.flowrateSamples[k * kS + j], failed ? NAN : flowrateOf(k, j))) << k << " " << j;
            if (!failed) q.push_back(flowrateOf(k, j));
            for (int b = 0; b < kK; ++b) {
                const std::size_t at = std::size_t((k * kS + j) * kK + b);
                EXPECT_TRUE(same(r.bandDensity[at], failed ? NAN : densityOf(k, j, b))) << at;
                EXPECT_TRUE(same(r.bandVelocity[at], failed ? NAN : velocityOf(k, j, b))) << at;
                if (failed) continue;
                rhoSum += densityOf(k, j, b);
                ++rhoCount;
                if (!std::isnan(velocityOf(k, j, b))) {
                    vSum += velocityOf(k, j, b);
                    ++vCount;
                }
            }
        }
        double mean = 0.0, ss = 0.0;
        for (double v : q) mean += v / q.size();
        for (double v : q) ss += (v - mean) * (v - mean);
        const double stderror = std::sqrt(ss / (q.size() - 1) / q.size());
        EXPECT_NEAR(r.flowrateMean[k], mean, 1e-12 * mean) << k;
        EXPECT_NEAR(r.flowrateStderr[k], stderror, 1e-12 * stderror) << k;
        const double rho = rhoSum / rhoCount, v = vSum / vCount;
        EXPECT_NEAR(r.bandDensityMean[k], rho, 1e-12 * rho) << k;
        EXPECT_NEAR(r.bandVelocityMean[k], v, 1e-12 * std::fabs(v)) << k;
        EXPECT_NEAR(r.hydrodynamicFlowrate[k], rho * v * 2.0, 1e-12 * std::fabs(rho * v * 2.0)) << k;
    }
}

// `run` draws its figures and writes report.md from the results it holds
// in memory (storedResultsOf), `plot` from the file: the two must agree
// in every field, bit for bit, or `plot` would redraw something else.
TEST(ResultsRoundTrip, TheFileReadBackIsTheRunsInMemoryResultsBitForBit) {
    const testing::ScratchFolder dir("inmemory");
    const Experiment e = testing::tinyExperiment();
    const ExperimentResult result = madeUpResult(e);
    const std::string path = (dir / "results.h5").string();
    writeResults(path, e, result);
    const StoredResults file = readResults(path);
    const StoredResults memory = storedResultsOf(e, result);

    EXPECT_EQ(resolvedYaml(file.experiment), resolvedYaml(memory.experiment));
    EXPECT_EQ(file.points, memory.points);
    EXPECT_EQ(file.samples, memory.samples);
    EXPECT_EQ(file.snapshots, memory.snapshots);
    auto expectSameDoubles = [](const std::vector<double>& a, const std::vector<double>& b, const char* what) {
        ASSERT_EQ(a.size(), b.size()) << what;
        for (std::size_t i = 0; i < a.size(); ++i)
            EXPECT_TRUE(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))) << what << "[" << i << "]";
    };
    expectSameDoubles(file.flowrateMean, memory.flowrateMean, "flowrateMean");
    expectSameDoubles(file.flowrateStderr, memory.flowrateStderr, "flowrateStderr");
    expectSameDoubles(file.flowrateSamples, memory.flowrateSamples, "flowrateSamples");
    expectSameDoubles(file.aperture, memory.aperture, "aperture");
    expectSameDoubles(file.clearAperture, memory.clearAperture, "clearAperture");
    expectSameDoubles(file.apertureOverD, memory.apertureOverD, "apertureOverD");
    expectSameDoubles(file.bandDensity, memory.bandDensity, "bandDensity");
    expectSameDoubles(file.bandVelocity, memory.bandVelocity, "bandVelocity");
    expectSameDoubles(file.bandDensityMean, memory.bandDensityMean, "bandDensityMean");
    expectSameDoubles(file.bandVelocityMean, memory.bandVelocityMean, "bandVelocityMean");
    expectSameDoubles(file.hydrodynamicFlowrate, memory.hydrodynamicFlowrate, "hydrodynamicFlowrate");
    expectSameDoubles(file.snapshotTimes, memory.snapshotTimes, "snapshotTimes");
    EXPECT_EQ(file.failed, memory.failed);
    EXPECT_EQ(file.failure, memory.failure);
    EXPECT_EQ(file.seeds, memory.seeds);
    EXPECT_EQ(file.refillsAtSnapshot, memory.refillsAtSnapshot);
    // The cost report.md shows: the made-up run's 12.5 s on 2 threads, and each sample's own time.
    EXPECT_EQ(file.wallSeconds, 12.5);
    EXPECT_EQ(memory.wallSeconds, 12.5);
    EXPECT_EQ(file.jobs, 2);
    EXPECT_EQ(memory.jobs, 2);
    expectSameDoubles(file.sampleWallSeconds, memory.sampleWallSeconds, "sampleWallSeconds");
    ASSERT_EQ(memory.sampleWallSeconds.size(), std::size_t(kP * kS));
    EXPECT_EQ(memory.sampleWallSeconds[1], 2.0);
    // Failed samples and a NaN band velocity are in the made-up data, so the NaN paths are compared too.
    EXPECT_NE(std::count(memory.failed.begin(), memory.failed.end(), 1), 0);
}

// report.md shows what the run cost, as results.h5 holds it: the wall time
// on its threads and the samples' own time (1 + j s for sample j here).
TEST(ResultsRoundTrip, TheReportShowsWhatTheRunCost) {
    const testing::ScratchFolder dir("cost");
    const Experiment e = testing::tinyExperiment();
    const std::string path = (dir / "results.h5").string();
    writeResults(path, e, madeUpResult(e));
    writeRunReport(readResults(path), {}, dir.string());
    std::ifstream in(dir / "report.md");
    std::stringstream text;
    text << in.rdbuf();
    double sampleSeconds = 0.0;
    for (int j = 0; j < kS; ++j) sampleSeconds += kP * (1.0 + j);
    char expected[200];
    std::snprintf(expected, sizeof expected, "12.5 s of wall time on 2 thread(s)");
    EXPECT_NE(text.str().find("## Cost"), std::string::npos) << text.str();
    EXPECT_NE(text.str().find(expected), std::string::npos) << text.str();
    std::snprintf(expected, sizeof expected, "%.1f s of sample time on one thread in all, %.2f s per %g s sample",
                  sampleSeconds, sampleSeconds / (kP * kS), e.run.duration);
    EXPECT_NE(text.str().find(expected), std::string::npos) << text.str();
}

// The tiny experiment scans one obstacle (D = 2 m): one value locates no
// optimum, so report.md says so instead of calling the lone point an
// "optimum at the edge" with no error, and the empty-band snapshots of the
// made-up data (every 7th from the 4th, NaN velocity) are counted.
TEST(ResultsRoundTrip, TheReportNamesNoOptimumForOneValueScanned) {
    const testing::ScratchFolder dir("one_value");
    const Experiment e = testing::tinyExperiment();
    const std::string path = (dir / "results.h5").string();
    writeResults(path, e, madeUpResult(e));
    const StoredResults r = readResults(path);
    const std::vector<OptimumSummary> optima = summarizeOptima(r);
    ASSERT_EQ(optima.size(), 1u);
    EXPECT_EQ(optima[0].points, 1);
    EXPECT_TRUE(std::isnan(optima[0].best));
    EXPECT_TRUE(std::isnan(optima[0].location));
    writeRunReport(r, {}, dir.string());
    std::ifstream in(dir / "report.md");
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("- (one value scanned)"), std::string::npos) << text.str();
    EXPECT_EQ(text.str().find("(edge)"), std::string::npos) << text.str();
    // Snapshots b = 3, 10, 17 of each of the 5 samples that ran (2 points x
    // 3 samples, one failed): 15 of 100 found the band empty.
    EXPECT_NE(text.str().find("Of 100 band snapshots, 15 found no disc in the band"), std::string::npos)
        << text.str();
}

// J = <rho> <V> W: the product of the time (and sample) averages, rho over
// every snapshot and V over the snapshots with discs in the band, not the
// mean of rho V per snapshot. The band's two fields are reported and
// fitted separately (velocity against density), and J = rho V W is the
// relation between those reported means; the mean of rho V would be the
// flux itself, sum(v) / area, and differs by the covariance of rho and V
// (BandProbeTest compares both with the counted Q).
TEST(HydrodynamicFlowrate, IsTheProductOfTheMeanDensityAndMeanVelocity) {
    SampleResult a, b, failed;
    a.bandDensity = {10.0, 0.0};
    a.bandVelocity = {1.0, NAN};  // empty band: no velocity
    b.bandDensity = {20.0, 30.0};
    b.bandVelocity = {2.0, 4.0};
    failed.failed = true;
    failed.bandDensity = {1000.0};
    failed.bandVelocity = {1000.0};
    const PointSummary s = summarize({a, b, failed}, 2.0);
    EXPECT_EQ(s.bandDensity, 15.0);          // (10 + 0 + 20 + 30) / 4
    EXPECT_EQ(s.bandVelocity, 7.0 / 3.0);    // (1 + 2 + 4) / 3
    EXPECT_EQ(s.hydrodynamicFlowrate, 15.0 * (7.0 / 3.0) * 2.0);  // 70; the mean of rho V W would be 85
    EXPECT_EQ(s.failed, 1);
    const PointSummary empty = summarize({failed}, 2.0);
    EXPECT_TRUE(std::isnan(empty.hydrodynamicFlowrate));
}

}  // namespace
}  // namespace hopperlab
