// `hopperlab optimize` keeps every finished sample in OUT/optimize.h5.journal
// as `run` does: a search stopped part-way (killed) or one whose file could
// not be written resumes with --resume to the same numbers as a search that
// was never interrupted; without --resume or --fresh the journal stops it.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "JournalRecords.h"
#include "TinyExperiment.h"
#include "ScratchFolder.h"

namespace hopperlab {
namespace {

namespace fs = std::filesystem;

struct Outcome {
    int exitCode = -1;
    std::string output;  // stdout and stderr
};

Outcome hopperlab(const std::vector<std::string>& args) {
    std::string command = HOPPERLAB_EXE;
    for (const std::string& a : args) command += " '" + a + "'";
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    std::string out;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// Every dataset optimize.h5 holds numbers in (not the wall times), as doubles.
std::vector<double> dataset(const fs::path& file, const char* path) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(f, 0) << file;
    const hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    std::vector<double> v(std::size_t(H5Sget_simple_extent_npoints(space)));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
    return v;
}

void expectSameNumbers(const fs::path& a, const fs::path& b) {
    for (const char* path : {"/points/value", "/points/seed_index", "/flowrate/samples", "/flowrate/mean",
                             "/flowrate/stderr", "/flowrate/count", "/samples/seed", "/samples/failed"}) {
        const std::vector<double> x = dataset(a, path), y = dataset(b, path);
        ASSERT_EQ(x.size(), y.size()) << path;
        for (std::size_t k = 0; k < x.size(); ++k)
            EXPECT_TRUE(x[k] == y[k] || (std::isnan(x[k]) && std::isnan(y[k]))) << path << "[" << k << "]";
    }
}

class OptimizeResume : public ::testing::Test {
protected:
    void SetUp() override {
        tiny = (dir / "tiny.yaml").string();
        std::ofstream(tiny) << testing::kTinyExperimentYaml;
    }
    std::vector<std::string> search(const fs::path& out, std::vector<std::string> more = {}) const {
        std::vector<std::string> v = {"optimize", tiny, "--budget", "12", "--samples-per-point", "2", "--duration",
                                      "2",        "--jobs", "1",  "--out", out.string()};
        v.insert(v.end(), more.begin(), more.end());
        return v;
    }
    testing::ScratchFolder dir{"optimize-resume"};
    std::string tiny;
};

// Killed without warning after two samples, then resumed: the search is
// replayed, the journalled samples are taken back instead of simulated,
// and the file holds the numbers of a search that ran through.
TEST_F(OptimizeResume, AKilledSearchResumesToTheSameNumbers) {
    ASSERT_EQ(hopperlab(search(dir / "whole")).exitCode, 0);

    const fs::path out = dir / "killed", journal = out / "optimize.h5.journal";
    const std::vector<std::string> args = search(out);
    const pid_t pid = fork();
    if (pid == 0) {
        std::vector<char*> argv = {const_cast<char*>(HOPPERLAB_EXE)};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        freopen("/dev/null", "w", stdout);
        freopen("/dev/null", "w", stderr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline && testing::wholeJournalRecords(journal) < 2)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    ASSERT_FALSE(fs::exists(out / "optimize.h5"));
    const int journalled = testing::wholeJournalRecords(journal);
    ASSERT_GE(journalled, 2);
    ASSERT_LT(journalled, 12);

    // Finished work is not thrown away without being asked to.
    const Outcome refused = hopperlab(search(out));
    EXPECT_EQ(refused.exitCode, 2) << refused.output;
    EXPECT_NE(refused.output.find("finished sample(s) in " + journal.string() +
                                  "; use --resume to keep them or --fresh to discard them"),
              std::string::npos)
        << refused.output;

    const Outcome resumed = hopperlab(search(out, {"--resume"}));
    ASSERT_EQ(resumed.exitCode, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("resuming: " + std::to_string(journalled) + " sample(s) already finished"),
              std::string::npos)
        << resumed.output;
    EXPECT_FALSE(fs::exists(journal));  // optimize.h5 holds every sample now
    expectSameNumbers(dir / "whole" / "optimize.h5", out / "optimize.h5");
}

// A search whose optimize.h5 could not be written keeps its whole journal:
// --resume then simulates nothing and writes the same numbers; another
// search's journal is refused, and --fresh discards it.
TEST_F(OptimizeResume, AFailedWriteKeepsTheJournalForResume) {
    ASSERT_EQ(hopperlab(search(dir / "whole")).exitCode, 0);
    const fs::path out = dir / "blocked", journal = out / "optimize.h5.journal";
    fs::create_directories(out / "optimize.h5.partial" / "inside");
    const Outcome failed = hopperlab(search(out));
    ASSERT_EQ(failed.exitCode, 1) << failed.output;
    ASSERT_EQ(testing::wholeJournalRecords(journal), 12);
    fs::remove_all(out / "optimize.h5.partial");

    // A journal of another search (another budget: other points) is not used.
    const Outcome other = hopperlab(search(out, {"--resume", "--budget", "14"}));
    EXPECT_EQ(other.exitCode, 2) << other.output;
    EXPECT_FALSE(fs::exists(out / "optimize.h5"));

    const Outcome resumed = hopperlab(search(out, {"--resume"}));
    ASSERT_EQ(resumed.exitCode, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("resuming: 12 sample(s) already finished"), std::string::npos) << resumed.output;
    expectSameNumbers(dir / "whole" / "optimize.h5", out / "optimize.h5");

    // --fresh starts again, with no journal to refuse.
    fs::create_directories(out / "optimize.h5.partial" / "inside");
    ASSERT_EQ(hopperlab(search(out)).exitCode, 1);
    fs::remove_all(out / "optimize.h5.partial");
    const Outcome fresh = hopperlab(search(out, {"--fresh"}));
    ASSERT_EQ(fresh.exitCode, 0) << fresh.output;
    EXPECT_EQ(fresh.output.find("resuming:"), std::string::npos) << fresh.output;
    expectSameNumbers(dir / "whole" / "optimize.h5", out / "optimize.h5");
}

// A journal holding the first 5 of 12 samples (a search whose file could
// not be written, its journal cut): --resume simulates the other 7 and
// writes the numbers of an uninterrupted search.
TEST_F(OptimizeResume, APartialJournalResumesToTheSameNumbers) {
    ASSERT_EQ(hopperlab(search(dir / "whole")).exitCode, 0);
    const fs::path out = dir / "partial", journal = out / "optimize.h5.journal";
    fs::create_directories(out / "optimize.h5.partial" / "inside");
    ASSERT_EQ(hopperlab(search(out)).exitCode, 1);
    fs::remove_all(out / "optimize.h5.partial");
    testing::keepJournalRecords(journal, 5);
    ASSERT_EQ(testing::wholeJournalRecords(journal), 5);
    // On two threads this time: the numbers do not depend on it.
    std::vector<std::string> args = search(out, {"--resume"});
    *(std::find(args.begin(), args.end(), "--jobs") + 1) = "2";
    const Outcome resumed = hopperlab(args);
    ASSERT_EQ(resumed.exitCode, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("resuming: 5 sample(s) already finished"), std::string::npos) << resumed.output;
    EXPECT_FALSE(fs::exists(journal));
    expectSameNumbers(dir / "whole" / "optimize.h5", out / "optimize.h5");
}

}  // namespace
}  // namespace hopperlab
