// No file is created through a link, temporaries included: a symbolic link
// planted at any name a command writes is refused (exit 2) or, for a
// temporary the command removes first, replaced without being followed;
// the file it points to is never touched. Names that carry the process id
// cannot be planted from outside a test, so the functions every file and
// folder is created with are tested directly as well.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "FinishedRun.h"
#include "Launch.h"
#include "ScratchFolder.h"
#include "TinyScan.h"
#include "execution/DurableFile.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

class NoLinkFollowed : public ::testing::Test {
protected:
    void SetUp() override {
        fs::create_directories(outside);
        std::ofstream(victim) << "keep me\n";
    }
    std::string write(const std::string& name, const std::string& text) {
        const std::string path = (dir / name).string();
        std::ofstream(path) << text;
        return path;
    }
    // Plants a link at `at` to the victim file, runs `args`, and checks the
    // victim and the folder it lies in are untouched; returns the outcome.
    Outcome withLinkAt(const fs::path& at, const std::vector<std::string>& args) {
        fs::create_directories(at.parent_path());
        fs::remove(at);
        fs::create_symlink(victim, at);
        const Outcome o = runHopperlab(args);
        EXPECT_EQ(readFile(victim.string()), "keep me\n") << at;
        EXPECT_EQ(std::distance(fs::directory_iterator(outside), fs::directory_iterator{}), 1) << at;
        return o;
    }
    ScratchFolder dir{"no-link"};
    const fs::path outside = dir / "outside";
    const fs::path victim = outside / "victim.txt";
};

TEST_F(NoLinkFollowed, TheFunctionsThatCreateFilesAndFoldersRefuseALink) {
    const fs::path link = dir / "link";
    fs::create_symlink(victim, link);
    EXPECT_THROW(createNewFile(link.string()), std::runtime_error);
    EXPECT_THROW(openOwnFile(link.string(), O_WRONLY), std::runtime_error);
    EXPECT_THROW(writeFileReplacing(link.string(), "new"), std::runtime_error);
    const fs::path folderLink = dir / "folder-link";
    fs::create_directory_symlink(outside, folderLink);
    EXPECT_THROW(createFolder(folderLink.string()), std::runtime_error);
    EXPECT_EQ(readFile(victim.string()), "keep me\n");
    // A dangling link is refused as well: O_CREAT would make its target.
    const fs::path dangling = dir / "dangling";
    fs::create_symlink(outside / "made.txt", dangling);
    EXPECT_THROW(createNewFile(dangling.string()), std::runtime_error);
    EXPECT_FALSE(fs::exists(outside / "made.txt"));
    // What they make is what they say.
    const int fd = createNewFile((dir / "new.txt").string());
    EXPECT_GE(fd, 0);
    ::close(fd);
    createFolder((dir / "a" / "b").string());
    EXPECT_TRUE(fs::is_directory(dir / "a" / "b"));
}

TEST_F(NoLinkFollowed, RunRefusesALinkAtEveryNameItWrites) {
    const std::string file = write("run.yaml", finishedRunYaml("run"));
    const fs::path out = dir / "out";
    const std::vector<std::string> run = {"run", file, "--out", out.string(), "--quiet"};
    for (const char* name : {"results.h5", "results.h5.journal", "report.md", "flowrate_vs_obstacle_diameter.png",
                             "snapshots/point000_sample000_t0002.000.png", ".hopperlab.lock"}) {
        const Outcome o = withLinkAt(out / name, run);
        EXPECT_EQ(o.exitCode, 2) << name << "\n" << o.err;
        EXPECT_NE(o.err.find("is a symbolic link"), std::string::npos) << name << "\n" << o.err;
        fs::remove(out / name);
    }
    // The partial results file is removed first, never written through.
    const Outcome partial = withLinkAt(out / "results.h5.partial", run);
    EXPECT_EQ(partial.exitCode, 0) << partial.err;
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / "results.h5")));
    EXPECT_FALSE(fs::exists(fs::symlink_status(out / "results.h5.partial")));
    // Folders: a link where snapshots/ or the output folder itself belongs.
    fs::remove_all(out / "snapshots");
    fs::create_directory_symlink(outside, out / "snapshots");
    EXPECT_EQ(runHopperlab(run).exitCode, 2);
    fs::remove(out / "snapshots");
    const fs::path linkedOut = dir / "linked-out";
    fs::create_directory_symlink(outside, linkedOut);
    const Outcome o = runHopperlab({"run", file, "--out", linkedOut.string(), "--quiet"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_EQ(std::distance(fs::directory_iterator(outside), fs::directory_iterator{}), 1);
}

TEST_F(NoLinkFollowed, PlotExportFactorialAndAnglesRefuseALinkAtEveryNameTheyWrite) {
    const std::string file = write("run.yaml", finishedRunYaml("run"));
    const fs::path out = dir / "out";
    ASSERT_EQ(runHopperlab({"run", file, "--out", out.string(), "--quiet"}).exitCode, 0);
    const std::string results = (out / "results.h5").string();
    for (const char* name : {"report.md", "flowrate_vs_obstacle_diameter.png"}) {
        const Outcome o = withLinkAt(dir / "plots" / name, {"plot", results, "--out", (dir / "plots").string()});
        EXPECT_EQ(o.exitCode, 2) << name << "\n" << o.err;
        fs::remove(dir / "plots" / name);
    }
    // plot no longer writes a copy of its input beside it.
    const Outcome plot = withLinkAt(out / "results.h5.analysis", {"plot", results});
    EXPECT_EQ(plot.exitCode, 0) << plot.err;
    const Outcome csv = withLinkAt(dir / "table.csv", {"export", results, "-o", (dir / "table.csv").string()});
    EXPECT_EQ(csv.exitCode, 2) << csv.err;

    // The factorial: its summary files and its confirm/ folder.
    const std::string scan = write("scan.yaml", tinyScanYaml("scan"));
    ASSERT_EQ(runHopperlab({"run", scan, "--out", (dir / "scan").string(), "--quiet"}).exitCode, 0);
    const std::vector<std::string> factorial = {"factorial", (dir / "scan" / "results.h5").string(), "--out",
                                                (dir / "summary").string()};
    for (const char* name : {"factorial.md", "factorial.csv"}) {
        const Outcome o = withLinkAt(dir / "summary" / name, factorial);
        EXPECT_EQ(o.exitCode, 2) << name << "\n" << o.err;
        fs::remove(dir / "summary" / name);
    }
    fs::create_directory_symlink(outside, dir / "summary" / "confirm");
    const Outcome confirm = runHopperlab(factorial);
    EXPECT_EQ(confirm.exitCode, 2) << confirm.err;
    EXPECT_EQ(std::distance(fs::directory_iterator(outside), fs::directory_iterator{}), 1);
    fs::remove(dir / "summary" / "confirm");
    ASSERT_EQ(runHopperlab(factorial).exitCode, 0);
    const fs::path cellFile = *fs::directory_iterator(dir / "summary" / "confirm");
    const Outcome cell = withLinkAt(cellFile, factorial);
    EXPECT_EQ(cell.exitCode, 2) << cell.err;
    fs::remove(cellFile);

    // angles, from the record a confirmed factorial and export make.
    recordConfirmedScan(dir / "scan" / "results.h5", dir / "records" / "scan", dir / "confirmed");
    const std::vector<std::string> angles = {"angles", scan, "--records", (dir / "records").string(), "--out",
                                             (dir / "angles").string()};
    for (const char* name : {"angles.md", "angles.csv", "optimum_vs_angle.png"}) {
        const Outcome o = withLinkAt(dir / "angles" / name, angles);
        EXPECT_EQ(o.exitCode, 2) << name << "\n" << o.err;
        fs::remove(dir / "angles" / name);
    }
    EXPECT_EQ(runHopperlab(angles).exitCode, 0);
}

// accuracy and optimize plan their files as every command does: a link at
// any of them stops the command before its study or search starts.
TEST_F(NoLinkFollowed, AccuracyAndOptimizeRefuseALinkAtEveryNameTheyWrite) {
    const std::string accuracy = write("accuracy.yaml", finishedRunYaml("accuracy") +
                                                            "accuracy: {dt_fractions: [0.1], sample_counts: [2], "
                                                            "durations: [2.5]}\n");
    for (const char* name : {"accuracy.md", "accuracy.csv", "error_vs_wall_time.png", "sampling_error.png"}) {
        const Outcome o = withLinkAt(dir / "acc" / name, {"accuracy", accuracy, "-o", (dir / "acc").string()});
        EXPECT_EQ(o.exitCode, 2) << name << "\n" << o.err;
        EXPECT_NE(o.err.find("is a symbolic link"), std::string::npos) << name << "\n" << o.err;
        fs::remove(dir / "acc" / name);
    }
    const std::string search = write("search.yaml", finishedRunYaml("search"));
    for (const char* name : {"optimize.h5", "optimize.h5.journal", "optimize.md", "flowrate_vs_obstacle_diameter.png"}) {
        const Outcome o = withLinkAt(dir / "opt" / name, {"optimize", search, "-o", (dir / "opt").string(), "--yes"});
        EXPECT_EQ(o.exitCode, 2) << name << "\n" << o.err;
        EXPECT_NE(o.err.find("is a symbolic link"), std::string::npos) << name << "\n" << o.err;
        fs::remove(dir / "opt" / name);
    }
}

}  // namespace
}  // namespace hopperlab::testing
