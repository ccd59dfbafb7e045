// `mpirun -np 2 hopperlab run` against one process: the same file, bit for
// bit, with both ranks computing samples; bad input stops every rank at
// once; --resume hands out only the missing samples. Skipped (with the
// reason) only when hopperlab was built without MPI or mpirun is missing.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/ExperimentLoader.h"
#include "sim/Random.h"
#include "execution/SampleJournal.h"
#include "JournalRecords.h"
#include "TinyExperiment.h"
#include "ScratchFolder.h"

namespace hopperlab {
namespace {

namespace fs = std::filesystem;

// Everything a results file holds, as bytes by name: every dataset (strings
// as their text) and every attribute, of the root and of each dataset.
using Contents = std::map<std::string, std::string>;

std::string readBytes(hid_t object, hid_t type, hid_t space, bool isAttribute) {
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    if (H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0) {
        std::vector<char*> ptrs(std::size_t(n), nullptr);
        const hid_t mem = H5Tcopy(type);  // variable-length, in the file's character set
        const herr_t ok = isAttribute ? H5Aread(object, mem, ptrs.data())
                                      : H5Dread(object, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data());
        if (ok < 0) ADD_FAILURE() << "cannot read a string";
        std::string text;
        for (char* p : ptrs) text += std::string(p ? p : "") + '\0';
        if (ok >= 0) H5Dvlen_reclaim(mem, space, H5P_DEFAULT, ptrs.data());
        H5Tclose(mem);
        return text;
    }
    const hid_t mem = H5Tget_native_type(type, H5T_DIR_ASCEND);
    std::string bytes(std::size_t(n) * H5Tget_size(mem), '\0');
    const herr_t ok = isAttribute ? H5Aread(object, mem, bytes.data())
                                  : H5Dread(object, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
    H5Tclose(mem);
    if (ok < 0) ADD_FAILURE() << "cannot read a value";
    return bytes;
}

void readAttributes(hid_t object, const std::string& prefix, Contents& out) {
    struct Context {
        std::string prefix;
        Contents* out;
    } context{prefix, &out};
    H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, nullptr,
                [](hid_t location, const char* name, const H5A_info_t*, void* data) -> herr_t {
                    auto& c = *static_cast<Context*>(data);
                    // The dimension-scale links hold object references (read
                    // here they would be memory addresses, and HDF5's buffers
                    // for them need reclaiming); which scale each dimension is
                    // attached to is ResultsLayout.*'s check.
                    const std::string attribute = name;
                    if (attribute == "DIMENSION_LIST" || attribute == "REFERENCE_LIST") return 0;
                    const hid_t attr = H5Aopen(location, name, H5P_DEFAULT);
                    const hid_t type = H5Aget_type(attr), space = H5Aget_space(attr);
                    (*c.out)[c.prefix + "@" + name] = readBytes(attr, type, space, true);
                    H5Sclose(space);
                    H5Tclose(type);
                    H5Aclose(attr);
                    return 0;
                },
                &context);
}

Contents readContents(const fs::path& path) {
    Contents out;
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(file, 0) << path;
    if (file < 0) return out;
    readAttributes(file, "/", out);
    // Links and H5Oopen rather than H5Ovisit, whose signature differs between HDF5 1.10 and 1.12.
    H5Lvisit(file, H5_INDEX_NAME, H5_ITER_INC,
             [](hid_t root, const char* name, const H5L_info_t*, void* data) -> herr_t {
                 const hid_t set = H5Oopen(root, name, H5P_DEFAULT);
                 if (H5Iget_type(set) != H5I_DATASET) {
                     H5Oclose(set);
                     return 0;
                 }
                 auto& contents = *static_cast<Contents*>(data);
                 const std::string path = std::string("/") + name;
                 const hid_t type = H5Dget_type(set), space = H5Dget_space(set);
                 hsize_t dims[8] = {};
                 const int rank = H5Sget_simple_extent_ndims(space);
                 H5Sget_simple_extent_dims(space, dims, nullptr);
                 std::string shape;
                 for (int k = 0; k < rank; ++k) shape += std::to_string(dims[k]) + ",";
                 contents[path + "#shape"] = shape;
                 contents[path] = readBytes(set, type, space, false);
                 readAttributes(set, path, contents);
                 H5Sclose(space);
                 H5Tclose(type);
                 H5Oclose(set);
                 return 0;
             },
             &out);
    H5Fclose(file);
    return out;
}

// What may differ between two runs of the same experiment: how long they took.
// What differs between two runs of the same numbers: their cost and, in the
// provenance, when and how each was started (the build, host and seeds agree).
bool isTiming(const std::string& key) {
    return key.rfind("/timing/", 0) == 0 || key == "/@wall_seconds" || key == "/@jobs" || key == "/@created" ||
           key == "/@command_line";
}

struct Outcome {
    int exitCode = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string quote(const std::string& s) {
    std::string q(1, '\'');
    q += s;
    q += '\'';
    return q;
}

// One mpirun of this suite at a time, across the test processes ctest runs
// in parallel: two jobs of two ranks each on a 2-core machine oversubscribe
// it, and two searches started together under load once both overran
// their timeout. Held (flock) while the command runs; released on close.
class OneMpiJobAtATime {
public:
    OneMpiJobAtATime() : fd_(::open((fs::temp_directory_path() / "hopperlab-mpi-tests.lock").c_str(),
                                    O_RDWR | O_CREAT | O_CLOEXEC, 0666)) {
        if (fd_ >= 0) ::flock(fd_, LOCK_EX);
    }
    ~OneMpiJobAtATime() {
        if (fd_ >= 0) ::close(fd_);
    }
    OneMpiJobAtATime(const OneMpiJobAtATime&) = delete;
    OneMpiJobAtATime& operator=(const OneMpiJobAtATime&) = delete;

private:
    int fd_;
};

// A command through the shell, stdin from /dev/null, stopped after
// `seconds` (a hang fails the test instead of holding up the suite).
Outcome shell(const std::vector<std::string>& argv, const fs::path& dir, int seconds = 300) {
    std::string command = "timeout -k 10 " + std::to_string(seconds);
    for (const std::string& a : argv) {
        command += ' ';
        command += quote(a);
    }
    const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
    command += " </dev/null >";
    command += quote(out.string());
    command += " 2>";
    command += quote(err.string());
    std::optional<OneMpiJobAtATime> mpiJob;
    if (!argv.empty() && fs::path(argv.front()).filename().string().rfind("mpi", 0) == 0) mpiJob.emplace();
    const int status = std::system(command.c_str());
    mpiJob.reset();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

std::string mpiexec() {
#ifdef HOPPERLAB_MPIEXEC
    if (::access(HOPPERLAB_MPIEXEC, X_OK) == 0) return HOPPERLAB_MPIEXEC;
#endif
    for (const char* name : {"/usr/bin/mpirun", "/usr/bin/mpiexec"})
        if (::access(name, X_OK) == 0) return name;
    return {};
}

// Under .ci/sanitizers, LeakSanitizer would fail every rank for what Open
// MPI allocates in MPI_Init and keeps: the ranks get the suite's
// suppressions plus Open MPI's libraries, and full malloc stacks (Open MPI
// has no frame pointers) so that the suppressions can match.
std::vector<std::string> sanitizerEnvironment(const fs::path& dir) {
    std::string lsan = std::getenv("LSAN_OPTIONS") ? std::getenv("LSAN_OPTIONS") : "";
    std::string suppressions;
    const std::size_t at = lsan.find("suppressions=");
    if (at != std::string::npos) {
        const std::size_t end = lsan.find(':', at);
        suppressions = slurp(lsan.substr(at + 13, end == std::string::npos ? std::string::npos : end - at - 13));
        lsan.erase(at, end == std::string::npos ? std::string::npos : end - at + 1);
    }
    const fs::path file = dir / "lsan-mpi.supp";
    std::ofstream(file) << suppressions
                        << "\nleak:MPI_Init_thread\nleak:libmpi.so\nleak:libopen-pal.so\nleak:libopen-rte.so\n"
                           "leak:libevent\nleak:libpmix.so\nleak:libhwloc.so\n";
    const std::string asan = std::getenv("ASAN_OPTIONS") ? std::getenv("ASAN_OPTIONS") : "";
    std::vector<std::string> env = {
        "LSAN_OPTIONS=" + lsan + (lsan.empty() || lsan.back() == ':' ? "" : ":") + "suppressions=" + file.string(),
        "ASAN_OPTIONS=" + asan + (asan.empty() ? "" : ":") + "fast_unwind_on_malloc=0"};
#ifdef __SANITIZE_ADDRESS__
    // With full malloc stacks a rank that draws (optimize's plot) deadlocks:
    // llvmpipe registers its JIT code's unwind tables, libgcc's unwinder then
    // allocates while holding its own lock, and the sanitizer's malloc
    // unwinds again into that lock. Mesa's softpipe driver compiles no code,
    // so the ranks draw with it here.
    env.push_back("GALLIUM_DRIVER=softpipe");
#endif
    return env;
}

std::vector<std::string> onRanks(int ranks, const fs::path& dir) {
    // Open MPI's shared-memory transport copies through a buffer instead of
    // reading the other process's memory, which containers often forbid.
    std::vector<std::string> v = {"env", "OMPI_MCA_btl_vader_single_copy_mechanism=none"};
    for (const std::string& e : sanitizerEnvironment(dir)) v.push_back(e);
    for (const std::string& a : {mpiexec(), std::string("-np"), std::to_string(ranks), std::string("--oversubscribe")})
        v.push_back(a);
    if (::geteuid() == 0) v.push_back("--allow-run-as-root");  // CI containers run as root
    v.push_back(HOPPERLAB_EXE);
    return v;
}

// The samples run on each rank, from rank 0's "rank R (host): N sample(s)" lines.
std::map<int, int> samplesByRank(const std::string& err) {
    std::map<int, int> n;
    std::istringstream lines(err);
    for (std::string line; std::getline(lines, line);) {
        int rank = -1, samples = -1, threads = -1;
        const std::size_t colon = line.find("): ");
        if (line.rfind("rank ", 0) != 0 || colon == std::string::npos) continue;
        if (std::sscanf(line.c_str(), "rank %d (", &rank) == 1 &&
            std::sscanf(line.c_str() + colon, "): %d sample(s) on %d thread(s)", &samples, &threads) == 2)
            n[rank] = samples;
    }
    return n;
}

class Mpi : public ::testing::Test {
protected:
    void SetUp() override {
#ifndef HOPPERLAB_WITH_MPI_BUILD
        GTEST_SKIP() << "hopperlab was built without MPI (CMake found no MPI; install libopenmpi-dev)";
#endif
        if (mpiexec().empty()) GTEST_SKIP() << "mpirun is missing (install openmpi-bin)";
        yaml = (dir / "tiny.yaml").string();
        std::ofstream(yaml) << testing::kTinyExperimentYaml;
    }
    std::vector<std::string> runArgs(const std::string& out) const {
        return {"run", yaml, "--jobs", "1", "--out", (dir / out).string()};
    }
    static std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    }
    // Every dataset and attribute of the two files equal, bit for bit, but timing.
    static void expectSameNumbers(const fs::path& a, const fs::path& b) {
        const Contents x = readContents(a), y = readContents(b);
        ASSERT_GT(x.size(), 30u) << a;
        for (const auto& [key, value] : x) {
            if (isTiming(key)) continue;
            const auto it = y.find(key);
            ASSERT_NE(it, y.end()) << key << " missing from " << b;
            EXPECT_TRUE(it->second == value) << key << " differs";
        }
        for (const auto& [key, value] : y) EXPECT_TRUE(x.count(key)) << key << " only in " << b;
    }
    testing::ScratchFolder dir{"mpi"};
    std::string yaml;
};

TEST_F(Mpi, TwoRanksWriteTheSameFileAsOneProcess) {
    const Outcome single = shell(join({HOPPERLAB_EXE}, runArgs("single")), dir);
    ASSERT_EQ(single.exitCode, 0) << single.err;
    const Outcome mpi = shell(join(onRanks(2, dir), runArgs("mpi")), dir);
    ASSERT_EQ(mpi.exitCode, 0) << mpi.out << mpi.err;
    EXPECT_NE(mpi.err.find("on 2 MPI rank(s), 2 thread(s) in all"), std::string::npos) << mpi.err;

    // Both ranks computed samples, and together all 2 x 3 of them.
    const std::map<int, int> byRank = samplesByRank(mpi.err);
    ASSERT_EQ(byRank.size(), 2u) << mpi.err;
    EXPECT_GE(byRank.at(0), 1) << mpi.err;
    EXPECT_GE(byRank.at(1), 1) << mpi.err;
    EXPECT_EQ(byRank.at(0) + byRank.at(1), 6) << mpi.err;

    // One set of outputs, written once (by rank 0): the table, the file, the report.
    for (const char* line : {"obstacle.diameter = none", "obstacle.diameter = 2", "results: ", "report: "}) {
        const std::string& out = mpi.out;
        std::size_t count = 0;
        for (auto at = out.find(line); at != std::string::npos; at = out.find(line, at + 1)) ++count;
        EXPECT_EQ(count, 1u) << line << "\n" << out;
    }
    EXPECT_TRUE(fs::exists(dir / "mpi" / "report.md"));
    EXPECT_FALSE(fs::exists(dir / "mpi" / "results.h5.journal"));
    expectSameNumbers(dir / "single" / "results.h5", dir / "mpi" / "results.h5");
}

TEST_F(Mpi, BadInputStopsEveryRankAndIsReportedOnce) {
    const std::string bad = (dir / "bad.yaml").string();
    std::ofstream(bad) << "scene:\n  hopper: {angle: 120}\n";
    const Outcome o = shell(join(onRanks(2, dir), {"run", bad, "--out", (dir / "bad").string()}), dir);
    EXPECT_EQ(o.exitCode, 2) << o.err;
    const std::string message = bad + ":2:19: scene.hopper.angle: expected an angle";
    const std::size_t first = o.err.find(message);
    ASSERT_NE(first, std::string::npos) << o.err;
    EXPECT_EQ(o.err.find(message, first + 1), std::string::npos) << "printed twice:\n" << o.err;
    EXPECT_FALSE(fs::exists(dir / "bad"));

    // Rank 0 alone refusing to start (here: the time budget) releases the workers.
    const Outcome budget =
        shell(join(onRanks(2, dir), join(runArgs("budget"), {"--budget", "1e-9"})), dir);
    EXPECT_EQ(budget.exitCode, 2) << budget.err;
    EXPECT_NE(budget.err.find("more than the budget"), std::string::npos) << budget.err;
    EXPECT_FALSE(fs::exists(dir / "budget" / "results.h5"));
}

TEST_F(Mpi, ResumeHandsOutOnlyTheMissingSamples) {
    // An interrupted run's journal with two of the six samples, as hopperlab writes it.
    Experiment e = loadExperiment(yaml);
    const fs::path out = dir / "resumed";
    fs::create_directories(out);
    {
        SampleJournal journal((out / "results.h5.journal").string(), resolvedYaml(e), false);
        for (const auto& [point, sample] : {std::pair{0, 1}, std::pair{1, 2}})
            journal.record(point, sample, runSample(e.sceneAt(point), e.run, sampleSeed(e.run.seed, point, sample)));
    }
    const Outcome resumed = shell(join(onRanks(2, dir), join(runArgs("resumed"), {"--resume"})), dir);
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
    EXPECT_NE(resumed.err.find("resuming: 2 sample(s)"), std::string::npos) << resumed.err;
    const std::map<int, int> byRank = samplesByRank(resumed.err);
    ASSERT_EQ(byRank.size(), 2u) << resumed.err;
    EXPECT_EQ(byRank.at(0) + byRank.at(1), 4) << resumed.err;
    EXPECT_FALSE(fs::exists(out / "results.h5.journal"));

    const Outcome single = shell(join({HOPPERLAB_EXE}, runArgs("single")), dir);
    ASSERT_EQ(single.exitCode, 0) << single.err;
    expectSameNumbers(dir / "single" / "results.h5", out / "results.h5");
}


// optimize on two ranks: rank 0 runs the search and broadcasts each round;
// both ranks simulate its samples, and optimize.h5 holds the numbers of one
// process's search.
TEST_F(Mpi, TwoRanksShareAnOptimizeSearchAndWriteTheSameNumbers) {
    auto search = [&](const std::string& out) {
        return std::vector<std::string>{"optimize", yaml, "--budget", "12", "--samples-per-point", "2", "--duration",
                                        "2", "--jobs", "1", "--out", (dir / out).string()};
    };
    const Outcome single = shell(join({HOPPERLAB_EXE}, search("single")), dir);
    ASSERT_EQ(single.exitCode, 0) << single.err;
    const Outcome mpi = shell(join(onRanks(2, dir), search("mpi")), dir);
    ASSERT_EQ(mpi.exitCode, 0) << mpi.out << mpi.err;
    const std::map<int, int> byRank = samplesByRank(mpi.err);
    ASSERT_EQ(byRank.size(), 2u) << mpi.err;
    EXPECT_GE(byRank.at(1), 1) << mpi.err;
    EXPECT_EQ(byRank.at(0) + byRank.at(1), 12) << mpi.err;
    EXPECT_EQ(mpi.out.find("results: "), mpi.out.rfind("results: ")) << "written twice:\n" << mpi.out;
    EXPECT_FALSE(fs::exists(dir / "mpi" / "optimize.h5.journal"));
    expectSameNumbers(dir / "single" / "optimize.h5", dir / "mpi" / "optimize.h5");

    // Rank 0 alone refusing to start (the time budget) releases the worker.
    const Outcome budget = shell(join(onRanks(2, dir), join(search("budget"), {"--max-hours", "1e-9"})), dir);
    EXPECT_EQ(budget.exitCode, 2) << budget.err;
    EXPECT_NE(budget.err.find("more than the budget"), std::string::npos) << budget.err;
}

// A search's journal with its first 5 samples (the file could not be
// written, the journal cut after 5 records): on two ranks --resume hands
// out only the other 7, and the numbers are one process's.
TEST_F(Mpi, AnOptimizeSearchResumesOnTwoRanks) {
    auto search = [&](const std::string& out) {
        return std::vector<std::string>{"optimize", yaml, "--budget", "12", "--samples-per-point", "2", "--duration",
                                        "2", "--jobs", "1", "--out", (dir / out).string()};
    };
    const Outcome single = shell(join({HOPPERLAB_EXE}, search("single")), dir);
    ASSERT_EQ(single.exitCode, 0) << single.err;
    const fs::path out = dir / "resumed", journal = out / "optimize.h5.journal";
    fs::create_directories(out / "optimize.h5.partial" / "inside");
    ASSERT_EQ(shell(join({HOPPERLAB_EXE}, search("resumed")), dir).exitCode, 1);
    fs::remove_all(out / "optimize.h5.partial");
    testing::keepJournalRecords(journal, 5);
    const Outcome resumed = shell(join(onRanks(2, dir), join(search("resumed"), {"--resume"})), dir);
    ASSERT_EQ(resumed.exitCode, 0) << resumed.out << resumed.err;
    EXPECT_NE(resumed.err.find("resuming: 5 sample(s)"), std::string::npos) << resumed.err;
    const std::map<int, int> byRank = samplesByRank(resumed.err);
    ASSERT_EQ(byRank.size(), 2u) << resumed.err;
    EXPECT_EQ(byRank.at(0) + byRank.at(1), 7) << resumed.err;
    EXPECT_FALSE(fs::exists(journal));
    expectSameNumbers(dir / "single" / "optimize.h5", out / "optimize.h5");
}

}  // namespace
}  // namespace hopperlab
