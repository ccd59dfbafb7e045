// No output replaces an input or another run's record: every command checks
// every file it will write before it writes any, and refuses one that is
// one of its inputs, a results or journal file of another run, or a folder;
// a refusal (exit 2) leaves every file as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "FinishedRun.h"
#include "Launch.h"
#include "ScratchFolder.h"
#include "TinyScan.h"
#include "execution/Runner.h"
#include "execution/SampleJournal.h"
#include "experiment/ExperimentLoader.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

class OutputsOverRecords : public ::testing::Test {
protected:
    std::string write(const std::string& name, const std::string& text) {
        const std::string path = (dir / name).string();
        std::ofstream(path) << text;
        return path;
    }
    // `yaml` run into `out`, which must succeed.
    void runInto(const std::string& file, const fs::path& out) {
        const Outcome o = runHopperlab({"run", file, "--out", out.string(), "--quiet", "--jobs", "2"});
        ASSERT_EQ(o.exitCode, 0) << o.err;
    }
    ScratchFolder dir{"over-records"};
};

TEST_F(OutputsOverRecords, ExportOntoAnotherRunsResultsIsRefused) {
    runInto(write("a.yaml", finishedRunYaml("a")), dir / "a");
    runInto(write("b.yaml", finishedRunYaml("b")), dir / "b");
    const auto before = folderContents(dir / "a");
    const std::string target = (dir / "a" / "results.h5").string();
    const Outcome o = runHopperlab({"export", (dir / "b" / "results.h5").string(), "-o", target});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_EQ(o.err, "error: " + target +
                         ": is an HDF5 file (a run's results, an optimize file or a trajectory), which hopperlab "
                         "never writes over: it is not this command's to replace; choose another --out\n");
    EXPECT_EQ(folderContents(dir / "a"), before);
}

TEST_F(OutputsOverRecords, AnOutputThatIsAnInputIsRefusedWhateverItsSpelling) {
    runInto(write("a.yaml", finishedRunYaml("a")), dir / "a");
    const auto before = folderContents(dir / "a");
    // A hard link to the results file is the same file under another name.
    fs::create_hard_link(dir / "a" / "results.h5", dir / "alias.h5");
    for (const std::string& target : {(dir / "a" / "." / "results.h5").string(), (dir / "alias.h5").string()}) {
        const Outcome o = runHopperlab({"export", (dir / "a" / "results.h5").string(), "-o", target});
        EXPECT_EQ(o.exitCode, 2) << target << "\n" << o.err;
        EXPECT_NE(o.err.find(target + ": is an input of this command"), std::string::npos) << o.err;
    }
    EXPECT_EQ(folderContents(dir / "a"), before);
    // The factorial's recorded table is one of its inputs too.
    const std::string scan = write("scan.yaml", tinyScanYaml("scan"));
    runInto(scan, dir / "scan");
    const fs::path summary = dir / "summary";
    ASSERT_EQ(runHopperlab({"factorial", (dir / "scan" / "results.h5").string(), "--out", summary.string()}).exitCode, 0);
    const auto summaryBefore = folderContents(summary);
    const Outcome again = runHopperlab({"factorial", (dir / "scan" / "results.h5").string(), "--recorded",
                                        (summary / "factorial.csv").string(), "--out", summary.string()});
    EXPECT_EQ(again.exitCode, 2) << again.err;
    EXPECT_NE(again.err.find((summary / "factorial.csv").string() + ": is an input of this command"),
              std::string::npos)
        << again.err;
    EXPECT_EQ(folderContents(summary), summaryBefore);
}

TEST_F(OutputsOverRecords, AReplayIntoTheWholeRunsFolderIsRefusedAndItsFramesKept) {
    const std::string file = write("whole.yaml", finishedRunYaml("whole"));
    runInto(file, dir / "whole");
    ASSERT_TRUE(fs::exists(dir / "whole" / "snapshots" / "point000_sample000_t0001.500.png"));
    const auto before = folderContents(dir / "whole");
    const Outcome o = runHopperlab({"run", file, "--point", "1", "--sample", "1", "--out", (dir / "whole").string(),
                                    "--quiet"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("results.h5: is an HDF5 file (a run's results, an optimize file or a trajectory), which "
                         "hopperlab never writes over: it holds the results of the whole run 'whole', and this is a "
                         "replay of point 1, sample 1 of 'whole'; choose another --out, or remove it yourself"),
              std::string::npos)
        << o.err;
    EXPECT_EQ(folderContents(dir / "whole"), before);
    // A folder of its own takes it, and a second replay there replaces the first.
    EXPECT_EQ(runHopperlab({"run", file, "--point", "1", "--sample", "1", "--out", (dir / "one").string(), "--quiet"})
                  .exitCode,
              0);
    EXPECT_EQ(runHopperlab({"run", file, "--point", "1", "--sample", "1", "--out", (dir / "one").string(), "--quiet"})
                  .exitCode,
              0);
}

TEST_F(OutputsOverRecords, AnotherExperimentsResultsOrJournalAreNeverTakenOver) {
    runInto(write("a.yaml", finishedRunYaml("a")), dir / "shared");
    const std::string b = write("b.yaml", finishedRunYaml("b"));
    const auto before = folderContents(dir / "shared");
    const Outcome o = runHopperlab({"run", b, "--out", (dir / "shared").string(), "--quiet"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("it holds the results of the whole run 'a', and this is the whole run 'b'"),
              std::string::npos)
        << o.err;
    EXPECT_EQ(folderContents(dir / "shared"), before);

    // A killed run's journal: its finished samples are another run's, which
    // a replay's --fresh must not discard (it used to advise just that).
    const fs::path killed = dir / "killed";
    fs::create_directories(killed);
    const std::string whole = write("killed.yaml", finishedRunYaml("killed"));
    {
        const Experiment e = loadExperiment(whole);
        SampleJournal journal((killed / "results.h5.journal").string(), resolvedYaml(e), false);
        RunOptions options;
        options.jobs = 2;
        options.onSampleDone = [&](int point, int sample, const SampleResult& r) { journal.record(point, sample, r); };
        runExperiment(e, options);
    }
    const auto journalled = folderContents(killed);
    for (const std::vector<std::string>& extra : {std::vector<std::string>{}, {"--fresh"}, {"--resume"}}) {
        std::vector<std::string> args = {"run", whole, "--point", "0", "--sample", "1", "--out", killed.string(),
                                         "--quiet"};
        args.insert(args.end(), extra.begin(), extra.end());
        const Outcome replay = runHopperlab(args);
        EXPECT_EQ(replay.exitCode, 2) << replay.err;
        EXPECT_NE(replay.err.find("results.h5.journal: is a sample journal, which hopperlab never writes over: it "
                                  "keeps the finished samples of another experiment"),
                  std::string::npos)
            << replay.err;
        EXPECT_EQ(replay.err.find("use --fresh"), std::string::npos) << replay.err;
    }
    EXPECT_EQ(folderContents(killed), journalled);
    // The run the journal belongs to resumes it.
    const Outcome resumed = runHopperlab({"run", whole, "--out", killed.string(), "--resume"});
    EXPECT_EQ(resumed.exitCode, 0) << resumed.err;
    EXPECT_NE(resumed.err.find("resuming: 4 sample(s) already finished"), std::string::npos) << resumed.err;
}

TEST_F(OutputsOverRecords, AFigureNameTakenByAFolderStopsTheRunBeforeAnythingIsReplaced) {
    const std::string file = write("frames.yaml", finishedRunYaml("frames"));
    runInto(file, dir / "out");
    // The next run draws a frame at t = 2.5 s, whose name a folder holds.
    const std::string later = write("frames.yaml", finishedRunYaml("frames").replace(
                                                       finishedRunYaml("frames").find("[1.5, 2]"), 8, "[2, 2.5]"));
    fs::create_directories(dir / "out" / "snapshots" / "point000_sample000_t0002.500.png");
    const auto before = folderContents(dir / "out");
    const Outcome o = runHopperlab({"run", later, "--out", (dir / "out").string(), "--quiet"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_EQ(o.err, "error: " + (dir / "out" / "snapshots" / "point000_sample000_t0002.500.png").string() +
                         ": is a folder where an output file belongs (remove it, or choose another --out)\n");
    // Refused before the simulation: the earlier frames and results stay.
    EXPECT_EQ(folderContents(dir / "out"), before);
    EXPECT_TRUE(o.out.empty()) << o.out;
}

TEST_F(OutputsOverRecords, PlotNeverDrawsOverItsOwnInputs) {
    runInto(write("a.yaml", finishedRunYaml("a")), dir / "a");
    // The plot's name made another name of the results file (a hard link).
    const fs::path plot = dir / "a" / "flowrate_vs_obstacle_diameter.png";
    fs::remove(plot);
    fs::create_hard_link(dir / "a" / "results.h5", plot);
    const auto before = folderContents(dir / "a");
    const Outcome o = runHopperlab({"plot", (dir / "a" / "results.h5").string()});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find(plot.string() + ": is an input of this command (" + (dir / "a" / "results.h5").string() +
                         "); choose another --out"),
              std::string::npos)
        << o.err;
    EXPECT_EQ(folderContents(dir / "a"), before);
}

}  // namespace
}  // namespace hopperlab::testing
