// Finished work is never discarded silently: a journal holding finished
// samples stops a run that neither resumes nor starts fresh; a damaged
// record costs only itself; an output name taken by a link or a folder is
// refused; frames of an earlier run and folders of a killed one are
// removed and said so.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "experiment/ExperimentLoader.h"
#include "Launch.h"
#include "execution/Runner.h"
#include "execution/SampleJournal.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

const char* kTiny = R"(
name: finished-work
scene:
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep: {parameter: hopper.angle, values: [20, 30]}
)";

class FinishedWork : public ::testing::Test {
protected:
    void SetUp() override {
        out = dir / "out";
        file = (dir / "experiment.yaml").string();
        std::ofstream(file) << kTiny;
    }
    Outcome run(std::vector<std::string> extra = {}, const char* yaml = nullptr) {
        if (yaml) std::ofstream(file) << yaml;
        std::vector<std::string> args = {"run", file, "--out", out.string(), "--jobs", "2"};
        args.insert(args.end(), extra.begin(), extra.end());
        return runHopperlab(args);
    }
    // The journal a run killed after its last sample leaves: every sample.
    std::string writeJournal() {
        fs::create_directories(out);
        const Experiment e = loadExperiment(file);
        const std::string path = (out / "results.h5.journal").string();
        SampleJournal journal(path, resolvedYaml(e), false);
        RunOptions options;
        options.jobs = 2;
        options.onSampleDone = [&](int point, int sample, const SampleResult& r) { journal.record(point, sample, r); };
        runExperiment(e, options);
        return path;
    }
    ScratchFolder dir{"finished"};
    fs::path out;
    std::string file;
};

TEST_F(FinishedWork, AJournalWithFinishedSamplesIsNotDiscardedWithoutAWord) {
    const std::string journal = writeJournal();
    const std::string before = readFile(journal);
    const Outcome o = run();
    EXPECT_EQ(o.exitCode, 2) << o.err;
    const std::string message =
        "error: 4 finished sample(s) in " + journal + "; use --resume to keep them or --fresh to discard them\n";
    ASSERT_GE(o.err.size(), message.size()) << o.err;
    EXPECT_EQ(o.err.substr(o.err.size() - message.size()), message) << o.err;
    EXPECT_EQ(readFile(journal), before);
    EXPECT_FALSE(fs::exists(out / "results.h5"));
    const Outcome fresh = run({"--fresh"});
    EXPECT_EQ(fresh.exitCode, 0) << fresh.err;
    EXPECT_FALSE(fs::exists(journal));
    EXPECT_NE(runHopperlab({"run", file, "--fresh", "--resume"}).exitCode, 0);
}

TEST_F(FinishedWork, ADamagedRecordIsSkippedAndTheRecordsAfterItAreKept) {
    const std::string journal = writeJournal();
    std::string bytes = readFile(journal);
    // The header is 28 bytes; a flip inside the first record's payload.
    bytes[28 + 16 + 40] ^= 0x10;
    std::ofstream(journal, std::ios::binary | std::ios::trunc) << bytes;
    const Outcome o = run({"--resume"});
    EXPECT_EQ(o.exitCode, 0) << o.err;
    EXPECT_NE(o.err.find("warning: " + journal + ": skipped 1 damaged record(s) (the first at byte 28: its length "
                         "or checksum does not match; a disk or copy error) and kept the 3 whole one(s)"),
              std::string::npos)
        << o.err;
    EXPECT_NE(o.err.find("resuming: 3 sample(s) already finished"), std::string::npos) << o.err;
}

TEST_F(FinishedWork, ALinkOrAFolderWhereAnOutputBelongsIsRefusedBeforeTheRun) {
    fs::create_directories(out);
    const fs::path victim = dir / "victim.md";
    std::ofstream(victim) << "keep me";
    for (const char* name : {"report.md", "results.h5.journal", "results.h5"}) {
        fs::create_symlink(victim, out / name);
        const Outcome o = run();
        EXPECT_EQ(o.exitCode, 2) << name << "\n" << o.err;
        EXPECT_EQ(o.err, "error: " + (out / name).string() +
                             ": is a symbolic link where an output belongs; hopperlab does not write through links "
                             "(remove it, or choose another --out)\n");
        EXPECT_EQ(readFile(victim.string()), "keep me");
        fs::remove(out / name);
    }
    fs::create_directory_symlink(dir, out / "snapshots");
    EXPECT_EQ(run().exitCode, 2);
    fs::remove(out / "snapshots");
    fs::create_directories(out / "report.md");
    const Outcome folder = run();
    EXPECT_EQ(folder.exitCode, 2) << folder.err;
    EXPECT_NE(folder.err.find("report.md: is a folder where an output file belongs"), std::string::npos) << folder.err;
    EXPECT_FALSE(fs::exists(out / "results.h5"));
}

TEST_F(FinishedWork, FramesOfAnEarlierRunAreRemovedAndSaidSo) {
    const std::string withFrames = std::string(kTiny) +
                                   "outputs: {snapshots: {times: [1, 2], points: [0], size: [100, 200]}}\n";
    ASSERT_EQ(run({}, withFrames.c_str()).exitCode, 0);
    ASSERT_TRUE(fs::exists(out / "snapshots/point000_sample000_t0001.000.png"));
    std::ofstream(out / "snapshots" / "notes.txt") << "mine";
    const std::string fewer = std::string(kTiny) + "outputs: {snapshots: {times: [2], points: [0], size: [100, 200]}}\n";
    const Outcome o = run({}, fewer.c_str());
    ASSERT_EQ(o.exitCode, 0) << o.err;
    EXPECT_FALSE(fs::exists(out / "snapshots/point000_sample000_t0001.000.png"));
    EXPECT_TRUE(fs::exists(out / "snapshots/point000_sample000_t0002.000.png"));
    EXPECT_TRUE(fs::exists(out / "snapshots/notes.txt"));  // not a frame: left alone
    EXPECT_NE(o.err.find("note: removed 1 snapshot, panel or trajectory file(s) of an earlier run from " + out.string() +
                         " (first: point000_sample000_t0001.000.png)"),
              std::string::npos)
        << o.err;
}

TEST_F(FinishedWork, TheStagingFolderOfAKilledRunIsRemovedByTheNext) {
    const pid_t child = fork();
    if (child == 0) _exit(0);
    waitpid(child, nullptr, 0);  // a pid that has ended
    const fs::path staging = out / (".hopperlab-staging-" + std::to_string(child));
    fs::create_directories(staging / "snapshots");
    std::ofstream(staging / "snapshots" / "half.png") << "x";
    const Outcome o = run();
    EXPECT_EQ(o.exitCode, 0) << o.err;
    EXPECT_FALSE(fs::exists(staging));
    EXPECT_NE(o.err.find("note: removed " + staging.string() + ", left by an earlier run that was killed"),
              std::string::npos)
        << o.err;
}

}  // namespace
}  // namespace hopperlab::testing
