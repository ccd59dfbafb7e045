// The output folder is owned by one command at a time: a run holds an
// exclusive flock on OUT/.hopperlab.lock from before it writes anything to
// its end; a second command that writes into OUT meanwhile exits 2 naming
// the holder (pid, host) and writes nothing. The kernel releases the lock
// when its holder ends, so a lock file left by a killed run is taken over.
#include <gtest/gtest.h>
#include <sys/file.h>
#include <fcntl.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <thread>
#include <unistd.h>

#include "Launch.h"
#include "TinyScan.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

// About 2-4 s of simulation on 2 threads: long enough to be caught running.
const char* kFirst = R"(
name: first
scene:
  particles: {count: 414}
run: {duration: 10, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
)";
const char* kSecond = R"(
name: second
scene:
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
outputs: {results: second.h5}
)";

std::string hostName() {
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    return host;
}

class OutputLock : public ::testing::Test {
protected:
    void SetUp() override {
        out = dir / "out";
        lockFile = out / ".hopperlab.lock";
    }
    std::string write(const char* name, const char* yaml) {
        const std::string path = (dir / name).string();
        std::ofstream(path) << yaml;
        return path;
    }
    // The lock held by this test process, as another hopperlab would hold it.
    int holdLock(const std::string& pid) {
        fs::create_directories(out);
        const int fd = open(lockFile.c_str(), O_RDWR | O_CREAT, 0644);
        EXPECT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);
        const std::string text = "pid " + pid + "\nhost node07\ncommand run\nstarted 2026-12-15 08:00:00 UTC\n";
        EXPECT_EQ(write_(fd, text), ssize_t(text.size()));
        return fd;
    }
    static ssize_t write_(int fd, const std::string& text) { return pwrite(fd, text.data(), text.size(), 0); }
    ScratchFolder dir{"lock"};
    fs::path out, lockFile;
};

TEST_F(OutputLock, ASecondRunIntoTheSameFolderExitsTwoNamingTheFirstAndTheFirstFinishes) {
    const std::string first = write("first.yaml", kFirst), second = write("second.yaml", kSecond);
    auto running = std::async(std::launch::async, [&] {
        return runHopperlab({"run", first, "--out", out.string(), "--quiet", "--jobs", "2"});
    });
    // The first run names itself in the lock file once it holds the lock.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (readFile(lockFile.string()).find("command run") == std::string::npos &&
           std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::string holder = readFile(lockFile.string());
    ASSERT_NE(holder.find("pid "), std::string::npos) << holder;
    const std::string pid = holder.substr(4, holder.find('\n') - 4);

    const Outcome o = runHopperlab({"run", second, "--out", out.string(), "--quiet"});
    const Outcome firstRun = running.get();
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_EQ(o.err.rfind("error: " + out.string() + " is in use by hopperlab run (pid " + pid + " on " + hostName() +
                              ", since ",
                          0),
              0u)
        << o.err;
    EXPECT_NE(o.err.find("); wait for it to finish, or choose another --out\n"), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    // The second wrote nothing; the first finished with its results intact.
    EXPECT_FALSE(fs::exists(out / "second.h5"));
    EXPECT_FALSE(fs::exists(out / "second.h5.journal"));
    EXPECT_EQ(firstRun.exitCode, 0) << firstRun.err;
    EXPECT_TRUE(fs::exists(out / "results.h5"));
    EXPECT_NE(readFile((out / "report.md").string()).find("first"), std::string::npos);
    // Released at the end, and the file says no more who held it.
    EXPECT_EQ(readFile(lockFile.string()), "");
    EXPECT_EQ(runHopperlab({"run", second, "--out", out.string(), "--quiet"}).exitCode, 0);
}

// A scan the verdict factorial reads: no obstacle, a D scan and an H scan.
const std::string kScan = tinyScanYaml("second", "", "outputs: {results: second.h5}\n");

TEST_F(OutputLock, EveryCommandThatWritesIntoTheFolderWaitsItsTurn) {
    const std::string second = write("second.yaml", kScan.c_str());
    ASSERT_EQ(runHopperlab({"run", second, "--out", out.string(), "--quiet"}).exitCode, 0);
    const std::string accuracyYaml = std::string(kSecond) + "accuracy: {dt_fractions: [0.1], sample_counts: [2], durations: [2.5]}\n";
    const std::string accuracy = write("accuracy.yaml", accuracyYaml.c_str());
    // A record of the scan for `angles` (its one cell confirmed), outside the folder.
    const fs::path record = out.parent_path() / "records" / "second";
    ASSERT_EQ(runHopperlab({"factorial", (out / "second.h5").string(), "--out", record.string()}).exitCode, 0);
    const fs::path confirmation = *fs::directory_iterator(record / "confirm");
    ASSERT_EQ(runHopperlab({"run", confirmation.string(), "--out", (record / "run").string(), "--quiet"}).exitCode, 0);
    ASSERT_EQ(runHopperlab({"factorial", (out / "second.h5").string(), "--confirmed",
                            (record / "run" / "results.h5").string(), "--out", record.string()})
                  .exitCode,
              0);
    ASSERT_EQ(runHopperlab({"export", (out / "second.h5").string(), "--per-point", "--out",
                            (record / "points.csv").string()})
                  .exitCode,
              0);
    const int fd = holdLock("4242");
    const auto before = fs::last_write_time(out / "second.h5");
    const std::vector<std::vector<std::string>> commands = {
        {"run", second, "--out", out.string(), "--quiet", "--fresh"},
        {"plot", (out / "second.h5").string()},
        {"accuracy", accuracy, "--out", out.string(), "--quiet"},
        {"optimize", second, "--out", out.string(), "--budget", "20", "--quiet", "--yes"},
        {"factorial", (out / "second.h5").string(), "--out", out.string()},
        {"angles", second, "--records", record.parent_path().string(), "--out", out.string()},
    };
    for (const auto& args : commands) {
        const Outcome o = runHopperlab(args);
        EXPECT_EQ(o.exitCode, 2) << args[0] << ": " << o.err;
        EXPECT_NE(o.err.find(out.string() + " is in use by hopperlab run (pid 4242 on node07, since "
                                            "2026-12-15 08:00:00 UTC); wait for it to finish"),
                  std::string::npos)
            << args[0] << ": " << o.err;
    }
    EXPECT_EQ(fs::last_write_time(out / "second.h5"), before);
    EXPECT_FALSE(fs::exists(out / "accuracy.md"));
    EXPECT_FALSE(fs::exists(out / "optimize.md"));
    EXPECT_FALSE(fs::exists(out / "factorial.md"));
    close(fd);
    // Released: plot redraws into the folder.
    EXPECT_EQ(runHopperlab({"plot", (out / "second.h5").string()}).exitCode, 0);
}

TEST_F(OutputLock, ALockFileLeftByAKilledRunIsTakenOver) {
    fs::create_directories(out);
    std::ofstream(lockFile) << "pid 999999\nhost elsewhere\ncommand run\nstarted 2026-12-01 00:00:00 UTC\n";
    const Outcome o = runHopperlab({"run", write("second.yaml", kSecond), "--out", out.string(), "--quiet"});
    EXPECT_EQ(o.exitCode, 0) << o.err;
    EXPECT_TRUE(fs::exists(out / "second.h5"));
    EXPECT_EQ(readFile(lockFile.string()), "");
}

TEST_F(OutputLock, ALinkWhereTheLockFileBelongsIsRefusedAndNotWrittenThrough) {
    fs::create_directories(out);
    const fs::path target = dir / "precious.txt";
    std::ofstream(target) << "keep me\n";
    fs::create_symlink(target, lockFile);
    const Outcome o = runHopperlab({"run", write("second.yaml", kSecond), "--out", out.string(), "--quiet"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_EQ(o.err, "error: " + lockFile.string() +
                         ": is a symbolic link where an output belongs; hopperlab does not write through links "
                         "(remove it, or choose another --out)\n");
    EXPECT_EQ(readFile(target.string()), "keep me\n");
    EXPECT_FALSE(fs::exists(out / "second.h5"));
}

}  // namespace
}  // namespace hopperlab::testing
