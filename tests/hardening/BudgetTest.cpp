// A run's cost is known before it starts: `check` states memory and time,
// and `run` will not start one beyond the budget unless told --yes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "Launch.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

const char* kTiny = R"(
name: budget
scene:
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
)";
// [P, S, K] = [2001, 1000, 10^6] band doubles: tens of TiB.
const char* kHuge = R"(
name: too-big
run: {samples: 1000, band: {snapshots: 1000000}}
sweep: {parameter: hopper.angle, from: 20, to: 40, step: 0.01}
)";

class Budget : public ::testing::Test {
protected:
    void SetUp() override {
        out = dir / "out";
    }
    std::string write(const char* text) {
        const std::string path = (dir / "experiment.yaml").string();
        std::ofstream(path) << text;
        return path;
    }
    ScratchFolder dir{"budget"};
    fs::path out;
};

TEST_F(Budget, CheckStatesMemoryAndTimeAndTheBudget) {
    const Outcome o = runHopperlab({"check", write(kTiny)});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    for (const char* s : {"estimated cost: at least", "estimated memory: about", "band snapshots",
                          "([P, S, K] = [1, 2, 20])", "available:", "estimated disk: about", "free at out/budget: ",
                          "budget: 24 h", "within"})
        EXPECT_NE(o.out.find(s), std::string::npos) << s << "\n" << o.out;
    const Outcome huge = runHopperlab({"check", write(kHuge)});
    ASSERT_EQ(huge.exitCode, 0) << huge.err;
    EXPECT_NE(huge.out.find("TiB"), std::string::npos) << huge.out;
    EXPECT_NE(huge.out.find("exceeded (time, memory, disk); 'hopperlab run' needs --yes"), std::string::npos) << huge.out;
}

TEST_F(Budget, CheckProbeMeasuresTheCostOnFullSamplesAndJudgesTheBudgetByIt) {
    const Outcome o = runHopperlab({"check", write(kTiny), "--probe", "3", "--jobs", "1", "--budget", "1e-9"});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    // One point, so one probe however many are asked for; it ran the whole 2.5 s sample.
    for (const char* s : {"probing: sample 0 of 1 point(s), 2.5 s each, on 1 thread(s)", "probe point",
                          "measured cost: ", "ns per particle-step", "core-hours", "the probes took",
                          "exceeded (time); 'hopperlab run' needs --yes"})
        EXPECT_NE(o.out.find(s), std::string::npos) << s << "\n" << o.out;
    EXPECT_NE(runHopperlab({"check", write(kTiny), "--probe", "0"}).exitCode, 0);  // K >= 1
}

TEST_F(Budget, ARunLongerThanTheBudgetDoesNotStartWithoutYes) {
    const Outcome o = runHopperlab({"run", write(kTiny), "--out", out.string(), "--budget", "1e-6"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_EQ(o.err.rfind("error: this run is estimated to take at least ", 0), 0u) << o.err;
    EXPECT_NE(o.err.find("more than the budget of 0.0036 s (--budget, HOPPERLAB_BUDGET_HOURS); not started. "
                         "Pass --yes to start it anyway"),
              std::string::npos)
        << o.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(Budget, TheEnvironmentSetsTheBudgetAndIsValidated) {
    Launch tight;
    tight.env = {{"HOPPERLAB_BUDGET_HOURS", "1e-6"}};
    const Outcome o = runHopperlab({"run", write(kTiny), "--out", out.string()}, tight);
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("not started"), std::string::npos) << o.err;
    Launch malformed;
    malformed.env = {{"HOPPERLAB_BUDGET_HOURS", "a day"}};
    const Outcome bad = runHopperlab({"run", write(kTiny), "--out", out.string()}, malformed);
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_EQ(bad.err, "error: environment: HOPPERLAB_BUDGET_HOURS: expected a positive number of hours, got 'a day'\n");
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(Budget, YesStartsARunBeyondTheBudget) {
    const Outcome o = runHopperlab({"run", write(kTiny), "--out", out.string(), "--budget", "1e-6", "--yes", "--quiet"});
    EXPECT_EQ(o.exitCode, 0) << o.err;
    EXPECT_TRUE(fs::exists(out / "results.h5"));
}

TEST_F(Budget, ARunNeedingMoreMemoryThanThereIsDoesNotStart) {
    const Outcome o = runHopperlab({"run", write(kHuge), "--out", out.string(), "--budget", "1e6"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_EQ(o.err.rfind("error: this run needs about ", 0), 0u) << o.err;
    EXPECT_NE(o.err.find("TiB of memory (band snapshots"), std::string::npos) << o.err;
    // Its results file would not fit the disk either.
    EXPECT_NE(o.err.find("available, and needs about "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(" of disk (results and journal "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("; not started. Pass --yes"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(out));
}

// Drawing counts: 251 frames of 8000 x 14000 px take 2-3 min to draw and
// write (4.7-6.2 ns per pixel measured from run to run on the 2-core
// development machine), several times the 36 s of budget, while the
// simulation takes seconds. A budget of 3 min was within the spread of the
// draw speed, and the gate let the run start one time in two.
const char* kManyLargeFrames = R"(
name: many-frames
scene:
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
outputs:
  snapshots: {every: 0.01, size: [8000, 14000]}
)";

TEST_F(Budget, DrawingTheFramesCountsInTheTimeAndARunWhoseFiguresTakeTooLongDoesNotStart) {
    const std::string file = write(kManyLargeFrames);
    const Outcome check = runHopperlab({"check", file, "--budget", "0.01"});
    ASSERT_EQ(check.exitCode, 0) << check.err;
    for (const char* s : {"figures: 251 frame(s) and panel(s), 0 plot file(s), up to 8000 x 14000 px, 2.81e+04 megapixels",
                          "drawing and writing them takes about", "of PNG (measured on ", " ns per pixel",
                          "B per pixel)", "exceeded (time"})
        EXPECT_NE(check.out.find(s), std::string::npos) << s << "\n" << check.out;
    const Outcome o = runHopperlab({"run", file, "--out", out.string(), "--budget", "0.01"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_EQ(o.err.rfind("error: this run is estimated to take at least ", 0), 0u) << o.err;
    for (const char* s : {"drawing 251 figure(s) of up to 8000 x 14000 px", "more than the budget of 36 s",
                          "not started. Pass --yes to start it anyway", "draw fewer or smaller figures"})
        EXPECT_NE(o.err.find(s), std::string::npos) << s << "\n" << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_FALSE(fs::exists(out));
}

// 10^6 frames of 16384 x 16384 px: terabytes of PNG, more than any disk here.
const char* kFramesBeyondTheDisk = R"(
name: beyond-the-disk
scene:
  particles: {count: 120}
run: {duration: 99, warmup: 1, samples: 10, seed: 5, band: {snapshots: 20}}
outputs:
  snapshots: {every: 0.001, samples: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], size: [16384, 16384]}
)";

TEST_F(Budget, ARunWhosePngsDoNotFitTheFreeDiskOfItsOutputFolderDoesNotStart) {
    const std::string file = write(kFramesBeyondTheDisk);
    const Outcome check = runHopperlab({"check", file, "--out", out.string()});
    ASSERT_EQ(check.exitCode, 0) << check.err;
    EXPECT_NE(check.out.find("figures: 990010 frame(s)"), std::string::npos) << check.out;
    EXPECT_NE(check.out.find("free at " + out.string() + ": "), std::string::npos) << check.out;
    EXPECT_NE(check.out.find("disk); 'hopperlab run' needs --yes"), std::string::npos) << check.out;
    const Outcome o = runHopperlab({"run", file, "--out", out.string(), "--budget", "1e6"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find(" of disk (990010 PNG figure(s) "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(" free at " + out.string() + "; not started."), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(Budget, ASmallRunStartsWithoutCalibrating) {
    // Within the default budget even at kSlowestRate: no estimate is printed.
    const Outcome o = runHopperlab({"run", write(kTiny), "--out", out.string(), "--quiet"});
    EXPECT_EQ(o.exitCode, 0) << o.err;
    EXPECT_EQ(o.err.find("estimated"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace hopperlab::testing
