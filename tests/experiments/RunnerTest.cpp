#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "execution/Runner.h"
#include "figures/Report.h"
#include "results/Statistics.h"
#include "TinyExperiment.h"

namespace hopperlab {
namespace {

TEST(Runner, ResultsAreIdenticalForEveryThreadCount) {
    const Experiment e = testing::tinyExperiment();
    const ExperimentResult one = runExperiment(e, {.jobs = 1, .progress = false});
    const ExperimentResult two = runExperiment(e, {.jobs = 2, .progress = false});
    const ExperimentResult three = runExperiment(e, {.jobs = 3, .progress = false});
    for (int k = 0; k < 2; ++k)
        for (int s = 0; s < 3; ++s) {
            const SampleResult& a = one.points[k].samples[s];
            EXPECT_FALSE(a.failed) << a.failure;
            for (const ExperimentResult* other : {&two, &three}) {
                const SampleResult& b = other->points[k].samples[s];
                EXPECT_EQ(a.refills, b.refills);
                EXPECT_EQ(a.flowrate, b.flowrate);
                EXPECT_EQ(a.bandDensity, b.bandDensity);
                // NaN != NaN, so compare the velocities bit for bit.
                ASSERT_EQ(a.bandVelocity.size(), b.bandVelocity.size());
                for (std::size_t j = 0; j < a.bandVelocity.size(); ++j)
                    EXPECT_TRUE(a.bandVelocity[j] == b.bandVelocity[j] ||
                                (std::isnan(a.bandVelocity[j]) && std::isnan(b.bandVelocity[j])));
            }
        }
}

TEST(Runner, SamplesDifferAndFlowHappens) {
    const ExperimentResult r = runExperiment(testing::tinyExperiment(), {.jobs = 2, .progress = false});
    const PointResult& open = r.points[0];
    EXPECT_EQ(open.samples[0].bandDensity.size(), 20u);
    EXPECT_NE(open.samples[0].bandDensity, open.samples[1].bandDensity);
    const PointSummary s = summarize(open.samples, 2.0);
    EXPECT_GT(s.flowrate.mean, 0.0);
    EXPECT_EQ(s.flowrate.count, 3);
    EXPECT_TRUE(std::isfinite(s.flowrate.stderror));
    EXPECT_NEAR(r.points[1].aperture, 1.3660254, 1e-6);
}

TEST(Statistics, StandardErrorIsSigmaOverRootS) {
    const MeanError m = meanAndError({1.0, 2.0, 3.0, 4.0, NAN});
    EXPECT_EQ(m.count, 4);
    EXPECT_DOUBLE_EQ(m.mean, 2.5);
    EXPECT_NEAR(m.stderror, std::sqrt(5.0 / 3.0) / 2.0, 1e-15);
    EXPECT_EQ(samplesForError(m, m.stderror / 2.0), 16);
}

// Flowrates 10, 12, 14 have a standard error of 2/sqrt(3): an error of 1 takes
// exactly 3 * 4/3 = 4 samples, not the 5 a rounding residue above 4 would ask.
TEST(Statistics, SamplesForAnExactlyReachableErrorAreNotRoundedUp) {
    const MeanError m = meanAndError({10.0, 12.0, 14.0});
    EXPECT_EQ(samplesForError(m, 1.0), 4);
    EXPECT_EQ(samplesForError(m, 1.01), 4);
    EXPECT_EQ(samplesForError(m, 0.99), 5);
}

// A sample read back without timing (NaN) counts in neither the total nor
// the per-sample time.
TEST(Statistics, SampleTimeSkipsUntimedSamples) {
    const SampleTime t = sampleTime({2.0, NAN, 4.0});
    EXPECT_EQ(t.timed, 2);
    EXPECT_DOUBLE_EQ(t.seconds, 6.0);
    EXPECT_DOUBLE_EQ(t.perSample(), 3.0);
    EXPECT_DOUBLE_EQ(sampleTime({NAN}).perSample(), 0.0);
}

// A point's summary times its samples the same way, failed ones included
// (they cost time too), and points add up to the run's sample time.
TEST(Statistics, PointSummaryTimesItsSamples) {
    SampleResult timed, untimed, failed;
    timed.wallSeconds = 2.0;
    untimed.wallSeconds = NAN;
    failed.failed = true;
    failed.wallSeconds = 1.0;
    const PointSummary s = summarize({timed, untimed, failed}, 2.0);
    EXPECT_EQ(s.time.timed, 2);
    EXPECT_DOUBLE_EQ(s.time.seconds, 3.0);
    SampleTime run = sampleTime({4.0});
    run += s.time;
    EXPECT_EQ(run.timed, 3);
    EXPECT_DOUBLE_EQ(run.perSample(), 7.0 / 3.0);
}

// The terminal's table ends with the samples' cost and, from the worst
// point's scatter, how many samples a standard error of 1 and 0.5 would take.
TEST(Report, TheSummaryTableCountsTheSamplesATighterErrorTakes) {
    const Experiment e = testing::tinyExperiment();
    ExperimentResult r;
    r.wallSeconds = 3.0;
    r.jobs = 2;
    for (const std::vector<double>& flowrates : {std::vector<double>{10, 12, 15}, std::vector<double>{10, 10.5, 11}}) {
        PointResult p;
        p.label = "point";
        p.aperture = 2.0;
        for (double q : flowrates) {
            SampleResult s;
            s.flowrate = q;
            s.wallSeconds = 1.0;
            p.samples.push_back(s);
        }
        r.points.push_back(p);
    }
    char* text = nullptr;
    std::size_t size = 0;
    std::FILE* out = open_memstream(&text, &size);
    ASSERT_NE(out, nullptr);
    printSummaryTable(out, e, r);
    std::fclose(out);
    const std::string printed(text, size);
    std::free(text);
    // Worst standard error 1.453 (10, 12, 15): 3 * (1.453 / 1)^2 = 6.33 -> 7 samples, 3 * (1.453 / 0.5)^2 = 25.3
    // -> 26; each takes 1 s on each of the 2 points.
    EXPECT_NE(printed.find("cost: 3.0 s wall on 2 thread(s), 6.0 s of sample time (1.00 s per"), std::string::npos)
        << printed;
    EXPECT_NE(printed.find("for a standard error of 1.0/s at every point: ~7 samples per point (~14 s of sample time)"),
              std::string::npos)
        << printed;
    EXPECT_NE(printed.find("for a standard error of 0.5/s at every point: ~26 samples per point (~52 s of sample time)"),
              std::string::npos)
        << printed;
}

}  // namespace
}  // namespace hopperlab
