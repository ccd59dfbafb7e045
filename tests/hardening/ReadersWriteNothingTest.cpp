// A command that reads does not write what it reads: plot, export,
// factorial and angles leave every input file byte-identical, take no lock
// in and write nothing to a folder they only read (a read-only run folder
// reads as well as any), and refuse to read a folder a run is writing.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "FinishedRun.h"
#include "Launch.h"
#include "ScratchFolder.h"
#include "TinyScan.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

class ReadersWriteNothing : public ::testing::Test {
protected:
    void SetUp() override {
        file = (dir / "run.yaml").string();
        std::ofstream(file) << finishedRunYaml("run");
        const Outcome o = runHopperlab({"run", file, "--out", run.string(), "--quiet"});
        ASSERT_EQ(o.exitCode, 0) << o.err;
        results = (run / "results.h5").string();
    }
    // A folder any user may write into, for the unprivileged commands' outputs.
    fs::path openFolder(const std::string& name) {
        const fs::path p = dir / name;
        fs::create_directories(p);
        ::chmod(p.c_str(), 0777);
        return p;
    }
    ScratchFolder dir{"readers"};
    fs::path run = dir / "run";
    std::string file, results;
};

TEST_F(ReadersWriteNothing, PlotLeavesItsResultsFileByteIdentical) {
    const std::string before = readFile(results);
    // Into the run's own folder: the figures and report.md are its outputs,
    // the results file (its /analysis included) is not.
    const Outcome o = runHopperlab({"plot", results});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    EXPECT_EQ(o.out.find(":/analysis"), std::string::npos) << o.out;
    EXPECT_EQ(readFile(results), before);
    // Elsewhere: nothing in the run's folder changes, the lock file included.
    const auto folder = folderContents(run);
    for (int k = 0; k < 3; ++k) {
        const Outcome again = runHopperlab({"plot", results, "--out", (dir / "plots").string()});
        ASSERT_EQ(again.exitCode, 0) << again.err;
    }
    EXPECT_EQ(folderContents(run), folder);
    EXPECT_TRUE(fs::exists(dir / "plots" / "report.md"));
    EXPECT_TRUE(fs::exists(dir / "plots" / "flowrate_vs_obstacle_diameter.png"));
    EXPECT_FALSE(fs::exists(dir / "plots" / "results.h5"));
}

TEST_F(ReadersWriteNothing, ExportFactorialAndAnglesLeaveTheirInputsByteIdentical) {
    const std::string scan = (dir / "scan.yaml").string();
    std::ofstream(scan) << tinyScanYaml("scan");
    ASSERT_EQ(runHopperlab({"run", scan, "--out", (dir / "scan").string(), "--quiet"}).exitCode, 0);
    const fs::path record = dir / "records" / "scan";
    recordConfirmedScan(dir / "scan" / "results.h5", record, dir / "confirmed");
    // Every reading command again, over inputs fixed now.
    const auto scanFolder = folderContents(dir / "scan"), runFolder = folderContents(run),
               confirmedFolder = folderContents(dir / "confirmed"), recordFolder = folderContents(record);
    const std::string yaml = readFile(scan);
    EXPECT_EQ(runHopperlab({"export", results, "-o", (dir / "samples.csv").string()}).exitCode, 0);
    EXPECT_EQ(runHopperlab({"factorial", (dir / "scan" / "results.h5").string(), "--confirmed",
                            (dir / "confirmed" / "results.h5").string(), "--recorded",
                            (record / "factorial.csv").string(), "--out", (dir / "summary").string()})
                  .exitCode,
              0);
    EXPECT_EQ(runHopperlab({"angles", scan, "--records", (dir / "records").string(), "--out", (dir / "angles").string()})
                  .exitCode,
              0);
    EXPECT_EQ(folderContents(run), runFolder);
    EXPECT_EQ(folderContents(dir / "scan"), scanFolder);
    EXPECT_EQ(folderContents(dir / "confirmed"), confirmedFolder);
    EXPECT_EQ(folderContents(record), recordFolder);
    EXPECT_EQ(readFile(scan), yaml);
}

TEST_F(ReadersWriteNothing, AReadOnlyRunFolderIsReadByEveryCommandThatWritesElsewhere) {
    if (!unprivilegedCanRun(dir.string()))
        GTEST_SKIP() << "user nobody cannot start " HOPPERLAB_EXE " in " << dir.string()
                     << " (a folder above one of them is closed to other users)";
    makeReadOnly(run);
    const auto before = folderContents(run);
    Launch asUser;
    asUser.unprivileged = true;
    const fs::path plots = openFolder("plots"), tables = openFolder("tables");
    const Outcome plot = runHopperlab({"plot", results, "--out", plots.string()}, asUser);
    EXPECT_EQ(plot.exitCode, 0) << plot.err;
    const Outcome csv = runHopperlab({"export", results, "-o", (tables / "samples.csv").string()}, asUser);
    EXPECT_EQ(csv.exitCode, 0) << csv.err;
    EXPECT_EQ(folderContents(run), before);
    // Into the read-only folder itself, the refusal says so before anything.
    const Outcome inPlace = runHopperlab({"plot", results}, asUser);
    EXPECT_EQ(inPlace.exitCode, 2) << inPlace.err;
    EXPECT_NE(inPlace.err.find("not writable"), std::string::npos) << inPlace.err;
    EXPECT_EQ(folderContents(run), before);
}

TEST_F(ReadersWriteNothing, AFolderARunIsWritingIsNotRead) {
    const std::string lock = (run / ".hopperlab.lock").string();
    const int fd = ::open(lock.c_str(), O_RDWR);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    const std::string holder = "pid 4242\nhost node07\ncommand run\nstarted 2026-12-15 08:00:00 UTC\n";
    ASSERT_EQ(::pwrite(fd, holder.data(), holder.size(), 0), ssize_t(holder.size()));
    const Outcome o = runHopperlab({"plot", results, "--out", (dir / "plots").string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_EQ(o.err, "error: " + run.string() +
                         " is being written by hopperlab run (pid 4242 on node07, since 2026-12-15 08:00:00 UTC); "
                         "wait for it to finish before reading it\n");
    EXPECT_FALSE(fs::exists(dir / "plots" / "report.md"));
    ::close(fd);
    // Released: it reads.
    EXPECT_EQ(runHopperlab({"plot", results, "--out", (dir / "plots").string()}).exitCode, 0);
}

}  // namespace
}  // namespace hopperlab::testing
