// Messages and estimates that are true: `check` says a run will start only
// of a run that will (its output folder writable, no output in the way, as
// the run itself decides), and every range a message states is the range
// applied (tests/hardening/FlagsTest.cpp has the flags' own).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "FinishedRun.h"
#include "Launch.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

class TrueMessages : public ::testing::Test {
protected:
    void SetUp() override {
        file = (dir / "run.yaml").string();
        std::ofstream(file) << finishedRunYaml("run");
        // Readable by the unprivileged user of the read-only test, whatever the umask.
        ::chmod(dir.path().c_str(), 0755);
        ::chmod(file.c_str(), 0644);
    }
    ScratchFolder dir{"true-messages"};
    std::string file;
};

TEST_F(TrueMessages, CheckSaysARunIntoAReadOnlyFolderWillNotStart) {
    if (!unprivilegedCanRun(dir.string()))
        GTEST_SKIP() << "user nobody cannot start " HOPPERLAB_EXE " in " << dir.string()
                     << " (a folder above one of them is closed to other users)";
    const fs::path out = dir / "readonly";
    fs::create_directories(out);
    ::chmod(out.c_str(), 0555);
    Launch asUser;
    asUser.unprivileged = true;
    const Outcome check = runHopperlab({"check", file, "--out", out.string()}, asUser);
    EXPECT_EQ(check.exitCode, 2) << check.err;
    EXPECT_EQ(check.out.find("will start it"), std::string::npos) << check.out;
    EXPECT_NE(check.out.find("'hopperlab run' will not start it (its output folder, below)"), std::string::npos)
        << check.out;
    EXPECT_EQ(check.err, "error: " + out.string() + ": --out: the output folder is not writable\n");
    // And the run, as check said, does not start.
    const Outcome run = runHopperlab({"run", file, "--out", out.string(), "--quiet"}, asUser);
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_EQ(run.err, check.err);
    // A folder still to be made under one that is read-only: the same.
    const Outcome below = runHopperlab({"check", file, "--out", (out / "new").string()}, asUser);
    EXPECT_EQ(below.exitCode, 2) << below.err;
    EXPECT_NE(below.err.find("the output folder is not writable (" + out.string()), std::string::npos) << below.err;
}

TEST_F(TrueMessages, CheckRefusesWhatTheRunWouldRefuseInItsFolder) {
    const fs::path out = dir / "out";
    fs::create_directories(out);
    fs::create_symlink(dir / "elsewhere.md", out / "report.md");
    const Outcome link = runHopperlab({"check", file, "--out", out.string()});
    EXPECT_EQ(link.exitCode, 2) << link.err;
    EXPECT_EQ(link.err, "error: " + (out / "report.md").string() +
                            ": is a symbolic link where an output belongs; hopperlab does not write through links "
                            "(remove it, or choose another --out)\n");
    EXPECT_FALSE(fs::exists(dir / "elsewhere.md"));
    fs::remove(out / "report.md");
    // Another experiment's results in the folder.
    const std::string other = (dir / "other.yaml").string();
    std::ofstream(other) << finishedRunYaml("other");
    ASSERT_EQ(runHopperlab({"run", other, "--out", out.string(), "--quiet"}).exitCode, 0);
    const Outcome taken = runHopperlab({"check", file, "--out", out.string()});
    EXPECT_EQ(taken.exitCode, 2) << taken.err;
    EXPECT_NE(taken.err.find("it holds the results of the whole run 'other'"), std::string::npos) << taken.err;
    // And what check accepts, the run starts.
    const Outcome fine = runHopperlab({"check", file, "--out", (dir / "fresh").string()});
    EXPECT_EQ(fine.exitCode, 0) << fine.err;
    EXPECT_NE(fine.out.find("'hopperlab run' will start it"), std::string::npos) << fine.out;
    EXPECT_FALSE(fs::exists(dir / "fresh"));  // check creates nothing
}

}  // namespace
}  // namespace hopperlab::testing
