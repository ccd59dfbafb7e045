// A run's cost is known before it starts: `check` states memory and time,
// and `run` will not start one beyond the budget unless told --yes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "Launch.h"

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
        dir = fs::temp_directory_path() / ("hopperlab-budget-" + std::to_string(getpid()) + "-" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
        out = dir / "out";
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string write(const char* text) {
        const std::string path = (dir / "experiment.yaml").string();
        std::ofstream(path) << text;
        return path;
    }
    fs::path dir, out;
};

TEST_F(Budget, CheckStatesMemoryAndTimeAndTheBudget) {
    const Outcome o = runHopperlab({"check", write(kTiny)});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    for (const char* s : {"estimated cost: at least", "estimated memory: about", "band snapshots",
                          "([P, S, K] = [1, 2, 20])", "available:", "budget: 24 h", "within"})
        EXPECT_NE(o.out.find(s), std::string::npos) << s << "\n" << o.out;
    const Outcome huge = runHopperlab({"check", write(kHuge)});
    ASSERT_EQ(huge.exitCode, 0) << huge.err;
    EXPECT_NE(huge.out.find("TiB"), std::string::npos) << huge.out;
    EXPECT_NE(huge.out.find("exceeded; 'hopperlab run' needs --yes"), std::string::npos) << huge.out;
}

TEST_F(Budget, CheckProbeMeasuresTheCostOnFullSamplesAndJudgesTheBudgetByIt) {
    const Outcome o = runHopperlab({"check", write(kTiny), "--probe", "3", "--jobs", "1", "--budget", "1e-9"});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    // One point, so one probe however many are asked for; it ran the whole 2.5 s sample.
    for (const char* s : {"probing: sample 0 of 1 point(s), 2.5 s each, on 1 thread(s)", "probe point",
                          "measured cost: ", "ns per particle-step", "core-hours", "the probes took",
                          "exceeded; 'hopperlab run' needs --yes"})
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
    EXPECT_NE(o.err.find("available; not started. Pass --yes"), std::string::npos) << o.err;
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
