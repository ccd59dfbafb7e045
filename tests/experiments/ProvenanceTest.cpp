#include <gtest/gtest.h>
#include <hdf5.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "execution/Provenance.h"
#include "execution/ThisHost.h"
#include "sim/Random.h"
#include "Launch.h"
#include "TinyExperiment.h"
#include "ScratchFolder.h"

// Provenance in results.h5 and the one-sample rerun `run FILE --point P
// --sample S` (experiments/README.md, "Results file").
namespace hopperlab {
namespace {

namespace fs = std::filesystem;
using namespace testing;

template <typename T>
std::vector<T> dataset(const fs::path& file, const char* path, hid_t type) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(f, 0) << file;
    const hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    EXPECT_GE(d, 0) << file << ": " << path;
    const hid_t space = H5Dget_space(d);
    std::vector<T> v(std::size_t(H5Sget_simple_extent_npoints(space)));
    H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
    return v;
}

// True when text has the shape of pattern, '#' standing for any digit.
bool hasShape(const std::string& text, const std::string& pattern) {
    if (text.size() != pattern.size()) return false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const bool fits = pattern[i] == '#' ? std::isdigit(static_cast<unsigned char>(text[i])) != 0
                                            : text[i] == pattern[i];
        if (!fits) return false;
    }
    return true;
}

// A root attribute as text (strings) or its number printed.
std::string attribute(const fs::path& file, const char* name) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    std::string value = "<missing>";
    if (H5Aexists(f, name) > 0) {
        const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
        const hid_t type = H5Aget_type(a);
        if (H5Tget_class(type) == H5T_STRING) {
            char* text = nullptr;  // variable-length UTF-8 (ResultsLayout.* checks it is)
            H5Aread(a, type, &text);
            value = text ? text : "";
            H5free_memory(text);
        } else {
            double number = 0;
            H5Aread(a, H5T_NATIVE_DOUBLE, &number);
            value = std::to_string(int(number));
        }
        H5Tclose(type);
        H5Aclose(a);
    }
    H5Fclose(f);
    return value;
}

class Replay : public ::testing::Test {
protected:
    void SetUp() override {
        yaml = (dir / "tiny.yaml").string();
        std::ofstream(yaml) << testing::kTinyExperimentYaml;
    }
    testing::ScratchFolder dir{"provenance"};
    std::string yaml;
};

// Sample 2 of point 1, rerun alone, gives that sample's numbers bit for bit:
// its seed, its flowrate and every band snapshot.
TEST_F(Replay, OneSampleAloneReproducesItBitForBit) {
    const Outcome full = runHopperlab({"run", yaml, "--out", (dir / "full").string(), "--quiet", "--jobs", "2"});
    ASSERT_EQ(full.exitCode, 0) << full.err;
    const Outcome one = runHopperlab({"run", yaml, "--point", "1", "--sample", "2", "--out", (dir / "one").string(), "--quiet",
                                      "--jobs", "1"});
    ASSERT_EQ(one.exitCode, 0) << one.err;
    const fs::path a = dir / "full" / "results.h5", b = dir / "one" / "results.h5";

    const auto seeds = dataset<std::uint64_t>(a, "/samples/seed", H5T_NATIVE_UINT64);
    ASSERT_EQ(seeds.size(), 6u);  // 2 points x 3 samples
    for (int p = 0; p < 2; ++p)
        for (int s = 0; s < 3; ++s) EXPECT_EQ(seeds[std::size_t(p * 3 + s)], sampleSeed(5, p, s));
    const auto oneSeed = dataset<std::uint64_t>(b, "/samples/seed", H5T_NATIVE_UINT64);
    ASSERT_EQ(oneSeed.size(), 1u);
    EXPECT_EQ(oneSeed[0], seeds[5]);

    const auto q = dataset<double>(a, "/flowrate/samples", H5T_NATIVE_DOUBLE);
    const auto oneQ = dataset<double>(b, "/flowrate/samples", H5T_NATIVE_DOUBLE);
    ASSERT_EQ(oneQ.size(), 1u);
    EXPECT_EQ(oneQ[0], q[5]);
    for (const char* band : {"/band/density", "/band/velocity"}) {
        const auto all = dataset<double>(a, band, H5T_NATIVE_DOUBLE), alone = dataset<double>(b, band, H5T_NATIVE_DOUBLE);
        ASSERT_EQ(all.size(), 6u * 20u) << band;
        ASSERT_EQ(alone.size(), 20u) << band;
        for (std::size_t k = 0; k < 20; ++k) {
            const double x = all[5 * 20 + k], y = alone[k];
            EXPECT_TRUE(x == y || (std::isnan(x) && std::isnan(y))) << band << "[" << k << "]: " << x << " vs " << y;
        }
    }
    EXPECT_EQ(attribute(b, "replay_of_point"), "1");
    EXPECT_EQ(attribute(b, "replay_of_sample"), "2");
    EXPECT_EQ(attribute(a, "replay_of_point"), "<missing>");
    // The point's swept value, not the whole sweep.
    EXPECT_EQ(dataset<double>(b, "/sweep/obstacle.diameter", H5T_NATIVE_DOUBLE), std::vector<double>{2.0});
}

// Every results file names the build and the run that wrote it.
TEST_F(Replay, ResultsNameTheBuildAndTheRun) {
    const Outcome run = runHopperlab({"run", yaml, "--out", (dir / "full").string(), "--quiet", "--jobs", "1", "--samples", "1"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const fs::path file = dir / "full" / "results.h5";
    const Outcome version = runHopperlab({"--version"});
    EXPECT_NE(version.out.find("hopperlab " + attribute(file, "hopperlab_version") + " (git " +
                                  attribute(file, "git_commit")),
              std::string::npos)
        << version.out;
    EXPECT_NE(version.out.find("compiler: " + attribute(file, "compiler")), std::string::npos);
    EXPECT_NE(version.out.find("flags: " + attribute(file, "build_flags")), std::string::npos);
    EXPECT_TRUE(hasShape(attribute(file, "created"), "####-##-##T##:##:##Z")) << attribute(file, "created");
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    EXPECT_EQ(attribute(file, "host"), host);
    const std::string line = attribute(file, "command_line");
    EXPECT_NE(line.find(" run " + yaml + " --out "), std::string::npos) << line;
    EXPECT_NE(line.find("--samples 1"), std::string::npos) << line;
    for (const char* name : {"git_dirty", "mpi", "build_type"}) EXPECT_NE(attribute(file, name), "<missing>") << name;
}

TEST_F(Replay, APointOrSampleOutsideTheExperimentIsRefused) {
    Outcome o = runHopperlab({"run", yaml, "--point", "2", "--sample", "0", "--out", (dir / "x").string(), "--quiet"});
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_NE(o.err.find("--point 2: " + yaml + " has 2 point(s), 0 to 1"), std::string::npos) << o.err;
    o = runHopperlab({"run", yaml, "--point", "0", "--sample", "3", "--out", (dir / "x").string(), "--quiet"});
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_NE(o.err.find("--sample 3: each point of " + yaml + " has 3 sample(s), 0 to 2"), std::string::npos)
        << o.err;
    o = runHopperlab({"run", yaml, "--point", "0", "--out", (dir / "x").string(), "--quiet"});
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("--sample"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(dir / "x" / "results.h5"));
}

TEST(Provenance, CommandLinesAreQuotedAsAShellTakesThemBack) {
    EXPECT_EQ(shellQuoted({"hopperlab", "run", "a b.yaml", "it's", "--out=x/y", ""}),
              "hopperlab run 'a b.yaml' 'it'\\''s' --out=x/y ''");
}

// What the output lock and the provenance stamp: this machine's name and
// the time now, in UTC to the second.
TEST(ThisHost, GivesTheSystemsHostNameAndTheTimeNowInIso8601) {
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    EXPECT_EQ(hostName(), host);

    const std::time_t before = std::time(nullptr);
    const std::string now = utcNow();
    const std::time_t after = std::time(nullptr);
    ASSERT_TRUE(hasShape(now, "####-##-##T##:##:##Z")) << now;
    std::tm utc{};
    ASSERT_NE(strptime(now.c_str(), "%Y-%m-%dT%H:%M:%SZ", &utc), nullptr) << now;
    const std::time_t stamped = timegm(&utc);
    EXPECT_GE(stamped, before) << now;
    EXPECT_LE(stamped, after) << now;
}

}  // namespace
}  // namespace hopperlab
