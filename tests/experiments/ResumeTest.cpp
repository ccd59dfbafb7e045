#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "JournalRecords.h"
#include "TinyExperiment.h"
#include "ScratchFolder.h"

namespace hopperlab {
namespace {

namespace fs = std::filesystem;

std::vector<double> dataset(const fs::path& file, const char* path) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(f, 0) << file;
    const hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    std::vector<double> v(H5Sget_simple_extent_npoints(space));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
    return v;
}

pid_t start(const std::vector<std::string>& args, const std::string& errorLog = "/dev/null") {
    const pid_t pid = fork();
    if (pid == 0) {
        std::vector<char*> argv;
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        freopen("/dev/null", "w", stdout);
        freopen(errorLog.c_str(), "w", stderr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    return pid;
}

int wait(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// SIGKILL part-way, then --resume: only unfinished samples are recomputed,
// and the final file holds the same numbers as an uninterrupted run.
TEST(Resume, AKilledRunResumesToTheSameNumbers) {
    const testing::ScratchFolder dir("resume");
    const std::string yaml = (dir / "tiny.yaml").string();
    std::ofstream(yaml) << testing::kTinyExperimentYaml;
    const std::string exe = HOPPERLAB_EXE;
    const std::vector<std::string> common = {exe, "run", yaml, "--jobs", "1", "--samples", "6"};

    auto with = [&](std::vector<std::string> v, const fs::path& out, bool resume) {
        v.push_back("--out");
        v.push_back(out.string());
        if (resume) v.push_back("--resume");
        return v;
    };
    ASSERT_EQ(wait(start(with(common, dir / "whole", false))), 0);

    const fs::path out = dir / "killed";
    const pid_t pid = start(with(common, out, false));
    const fs::path journal = out / "results.h5.journal";
    // Wait until at least two samples are journalled, then kill without warning.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    const std::uintmax_t header = 28;
    while (std::chrono::steady_clock::now() < deadline) {
        std::error_code ec;
        const auto size = fs::file_size(journal, ec);
        if (!ec && size > header + 2 * 400) break;  // a record of 20 snapshots is ~400 bytes
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid, SIGKILL);
    wait(pid);
    ASSERT_FALSE(fs::exists(out / "results.h5"));
    ASSERT_TRUE(fs::exists(journal));

    // The resumed run restores exactly the journal's whole records (at
    // least the two waited for, not all six, since no results file was
    // written) and says so.
    const int journalled = testing::wholeJournalRecords(journal);
    EXPECT_GE(journalled, 2);
    EXPECT_LT(journalled, 6);
    const fs::path log = dir / "resume.log";
    ASSERT_EQ(wait(start(with(common, out, true), log.string())), 0);
    std::ifstream logIn(log);
    const std::string said((std::istreambuf_iterator<char>(logIn)), {});
    EXPECT_NE(said.find("resuming: " + std::to_string(journalled) + " sample(s) already finished"), std::string::npos)
        << said;
    EXPECT_FALSE(fs::exists(journal));  // removed once the results are complete
    for (const char* path : {"/flowrate/samples", "/flowrate/mean", "/flowrate/stderr", "/band/density",
                             "/band/density_mean", "/band/J"}) {
        const std::vector<double> a = dataset(dir / "whole" / "results.h5", path);
        const std::vector<double> b = dataset(out / "results.h5", path);
        ASSERT_EQ(a.size(), b.size()) << path;
        for (std::size_t k = 0; k < a.size(); ++k)
            EXPECT_TRUE(a[k] == b[k] || (std::isnan(a[k]) && std::isnan(b[k]))) << path << "[" << k << "]";
    }
}

}  // namespace
}  // namespace hopperlab
