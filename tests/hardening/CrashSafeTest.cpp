// Results and figures reach their final names only complete: written under
// a temporary name, renamed into place, and never over an earlier file by a
// run that fails. A full disk is RLIMIT_FSIZE in the child (write() fails
// with EFBIG, as it fails with ENOSPC on a full disk).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Launch.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

// 2 points x 2 samples of 120 discs, and one 1400 x 2800 snapshot: the
// results file is about 64 KiB, the PNG about 134 KiB; the size limit
// between them keeps about 35 KiB from each, so that a results file grown
// by a few datasets still fits.
const char* kExperiment = R"(
name: crash-safe
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep: {parameter: obstacle.diameter, values: [none, 2]}
outputs:
  snapshots: {times: [2], samples: [0], points: [1], size: [1400, 2800]}
)";
constexpr long long kFitsResultsNotFigure = 100 * 1024;
constexpr long long kFitsNothing = 8 * 1024;
const char* kFigure = "snapshots/point001_sample000_t0002.000.png";

class CrashSafe : public ::testing::Test {
protected:
    void SetUp() override {
        file = (dir / "experiment.yaml").string();
        std::ofstream(file) << kExperiment;
        out = dir / "out";
    }

    Outcome run(const std::vector<std::string>& extra = {}, const Launch& launch = {}) {
        std::vector<std::string> args = {"run", file, "--out", out.string(), "--quiet", "--jobs", "2"};
        args.insert(args.end(), extra.begin(), extra.end());
        return runHopperlab(args, launch);
    }
    // Anything but the final files: *.partial, *.tmp.*, staging folders. The
    // folder's lock file stays (empty once its holder ended; OutputLock.h).
    std::vector<std::string> leftovers() const {
        std::vector<std::string> found;
        for (const auto& e : fs::recursive_directory_iterator(out)) {
            const std::string name = e.path().filename().string();
            if (name == ".hopperlab.lock" && fs::file_size(e.path()) == 0) continue;
            if (name.find(".partial") != std::string::npos || name.find(".tmp") != std::string::npos ||
                name.rfind(".hopperlab", 0) == 0)
                found.push_back(e.path().string());
        }
        return found;
    }
    ScratchFolder dir{"crash"};
    fs::path out;
    std::string file;
};

TEST_F(CrashSafe, ASuccessfulRunLeavesOnlyTheFinalFiles) {
    const Outcome o = run();
    ASSERT_EQ(o.exitCode, 0) << o.err;
    EXPECT_TRUE(fs::exists(out / "results.h5"));
    EXPECT_TRUE(fs::exists(out / kFigure));
    EXPECT_EQ(leftovers(), std::vector<std::string>{});
}

TEST_F(CrashSafe, AFullDiskKeepsTheEarlierResultsByteIdentical) {
    ASSERT_EQ(run().exitCode, 0);
    const std::string before = readFile((out / "results.h5").string());
    ASSERT_FALSE(before.empty());
    Launch fullDisk;
    fullDisk.fileSizeLimit = kFitsNothing;
    const Outcome o = run({"--samples", "3"}, fullDisk);
    EXPECT_EQ(o.exitCode, 1) << o.err;
    EXPECT_NE(o.err.find("error: cannot write " + (out / "results.h5").string() + ": "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("File too large"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("is left as it was"), std::string::npos) << o.err;
    EXPECT_EQ(readFile((out / "results.h5").string()), before);
    EXPECT_EQ(leftovers(), std::vector<std::string>{});
}

TEST_F(CrashSafe, AFigureThatCannotBeWrittenKeepsTheEarlierResultsAndFigures) {
    ASSERT_EQ(run().exitCode, 0);
    const std::string resultsBefore = readFile((out / "results.h5").string());
    const std::string figureBefore = readFile((out / kFigure).string());
    ASSERT_FALSE(figureBefore.empty());
    Launch fullDisk;
    fullDisk.fileSizeLimit = kFitsResultsNotFigure;
    const Outcome o = run({"--samples", "3"}, fullDisk);
    EXPECT_EQ(o.exitCode, 1) << o.err;
    EXPECT_NE(o.err.find("error: cannot write " + (out / kFigure).string() + ": "), std::string::npos) << o.err;
    EXPECT_EQ(readFile((out / "results.h5").string()), resultsBefore);
    EXPECT_EQ(readFile((out / kFigure).string()), figureBefore);
    // The new results are not lost: complete, under the temporary name.
    EXPECT_NE(o.err.find("the new results are complete in " + (out / "results.h5.partial").string()),
              std::string::npos) << o.err;
    EXPECT_TRUE(fs::exists(out / "results.h5.partial"));
    EXPECT_FALSE(fs::exists(out / ("snapshots/point001_sample000_t0002.000.png.tmp")));
}

TEST_F(CrashSafe, AKilledRunLeavesTheEarlierResultsInPlace) {
    ASSERT_EQ(run().exitCode, 0);
    const std::string before = readFile((out / "results.h5").string());
    Launch killed;
    killed.killAfterSeconds = 1.0;  // mid-simulation: the run takes several seconds
    const Outcome o = run({"--samples", "4", "--duration", "60"}, killed);
    EXPECT_EQ(o.exitCode, -1) << "the run ended before it was killed";
    EXPECT_EQ(readFile((out / "results.h5").string()), before);
}

}  // namespace
}  // namespace hopperlab::testing
