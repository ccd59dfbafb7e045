#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "execution/Runner.h"
#include "execution/SampleJournal.h"
#include "TinyExperiment.h"
#include "ScratchFolder.h"

namespace hopperlab {
namespace {

namespace fs = std::filesystem;

class Journal : public ::testing::Test {
protected:
    void SetUp() override {
        path = (dir / "results.h5.journal").string();
    }
    testing::ScratchFolder dir{"journal"};
    std::string path;
};

SampleResult someSample(double q) {
    SampleResult s;
    s.flowrate = q;
    s.refills = 42;
    s.bandDensity = {5.0, 10.0, 0.0};
    s.bandVelocity = {6.5, NAN, 7.25};
    s.refillsAtSecond = {0, 3, 9};
    s.wallSeconds = 1.5;
    s.steps = 1000;
    s.dt = 1.25e-5;
    return s;
}

bool sameBits(const SampleResult& a, const SampleResult& b) {
    return serializeSample(a) == serializeSample(b);
}

TEST_F(Journal, RecordsComeBackBitForBitOnResume) {
    {
        SampleJournal j(path, "experiment A", false);
        j.record(0, 1, someSample(91.25));
        SampleResult failed;
        failed.failed = true;
        failed.failure = "overlap at t = 3 s";
        j.record(1, 0, failed);
    }
    SampleJournal j(path, "experiment A", true);
    EXPECT_EQ(j.restoredCount(), 2u);
    SampleResult s;
    ASSERT_TRUE(j.restore(0, 1, s));
    EXPECT_TRUE(sameBits(s, someSample(91.25)));
    ASSERT_TRUE(j.restore(1, 0, s));
    EXPECT_TRUE(s.failed);
    EXPECT_EQ(s.failure, "overlap at t = 3 s");
    EXPECT_FALSE(j.restore(0, 0, s));
}

TEST_F(Journal, ATornLastRecordIsDropped) {
    {
        SampleJournal j(path, "experiment A", false);
        j.record(0, 0, someSample(1));
        j.record(0, 1, someSample(2));
    }
    fs::resize_file(path, fs::file_size(path) - 5);  // killed mid-write
    SampleJournal j(path, "experiment A", true);
    EXPECT_EQ(j.restoredCount(), 1u);
    j.record(0, 1, someSample(2));  // appended after the whole records
    SampleJournal again(path, "experiment A", true);
    EXPECT_EQ(again.restoredCount(), 2u);
}

TEST_F(Journal, AJournalOfAnotherExperimentIsRefused) {
    { SampleJournal j(path, "experiment A", false); }
    EXPECT_THROW(SampleJournal(path, "experiment B", true), std::runtime_error);
    SampleJournal fresh(path, "experiment B", false);  // without resume: starts again
    EXPECT_EQ(fresh.restoredCount(), 0u);
}

TEST_F(Journal, RunnerRecomputesOnlyWhatIsMissing) {
    const Experiment e = testing::tinyExperiment();
    const ExperimentResult whole = runExperiment(e, {.jobs = 2, .progress = false});
    {
        SampleJournal j(path, "tiny", false);
        j.record(0, 0, whole.points[0].samples[0]);
        j.record(1, 2, whole.points[1].samples[2]);
    }
    SampleJournal j(path, "tiny", true);
    int computed = 0;
    RunOptions options{.jobs = 2, .progress = false};
    options.restore = [&](int p, int s, SampleResult& out) { return j.restore(p, s, out); };
    options.onSampleDone = [&](int p, int s, const SampleResult& r) {
        ++computed;
        j.record(p, s, r);
    };
    const ExperimentResult resumed = runExperiment(e, options);
    EXPECT_EQ(computed, 4);
    for (int p = 0; p < 2; ++p)
        for (int s = 0; s < 3; ++s) {
            SampleResult a = whole.points[p].samples[s], b = resumed.points[p].samples[s];
            a.wallSeconds = b.wallSeconds = 0.0;  // the only thing allowed to differ
            EXPECT_TRUE(sameBits(a, b)) << p << " " << s;
        }
    SampleJournal after(path, "tiny", true);
    EXPECT_EQ(after.restoredCount(), 6u);
}

}  // namespace
}  // namespace hopperlab
