#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

#include "TinyExperiment.h"

namespace hopperlab {
namespace {

namespace fs = std::filesystem;

struct Outcome {
    int exitCode;
    std::string output;  // stdout and stderr together
};

Outcome hopperlab(const std::string& args) {
    const std::string command = std::string(HOPPERLAB_EXE) + " " + args + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf{};
    while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

class CommandLine : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("hopperlab-cli-" + std::to_string(::getpid()));
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string write(const std::string& name, const std::string& text) {
        const fs::path p = dir / name;
        std::ofstream(p) << text;
        return p.string();
    }
    fs::path dir;
};

TEST_F(CommandLine, EveryCommandHasHelp) {
    for (const char* c : {"--help", "run --help", "check --help", "bench --help"}) {
        const Outcome o = hopperlab(c);
        EXPECT_EQ(o.exitCode, 0) << c;
        EXPECT_NE(o.output.find("Usage"), std::string::npos) << c;
    }
}

TEST_F(CommandLine, CheckPrintsApertureTimeStepAndCost) {
    const Outcome o = hopperlab("check " + std::string(HOPPERLAB_SOURCE_DIR) + "/experiments/default.yaml");
    EXPECT_EQ(o.exitCode, 0) << o.output;
    for (const char* s : {"obstacle.diameter = 2", "1.3660", "4.309", "0.000626", "1.252e-05", "estimated cost"})
        EXPECT_NE(o.output.find(s), std::string::npos) << s << "\n" << o.output;
}

TEST_F(CommandLine, BadInputExitsWithTwoAndNamesThePlace) {
    const std::string bad = write("bad.yaml", "scene:\n  hopper: {angle: 120}\n");
    for (const std::string& cmd : {"check " + bad, "run " + bad + " --out " + (dir / "out").string()}) {
        const Outcome o = hopperlab(cmd);
        EXPECT_EQ(o.exitCode, 2);
        EXPECT_NE(o.output.find(bad + ":2:19: scene.hopper.angle: expected an angle"), std::string::npos) << o.output;
    }
    EXPECT_FALSE(fs::exists(dir / "out" / "results.h5"));
    EXPECT_EQ(hopperlab("run " + (dir / "missing.yaml").string()).exitCode, 2);
    EXPECT_EQ(hopperlab("run").exitCode, 2);
    EXPECT_EQ(hopperlab("run " + bad + " --jobs 0").exitCode, 2);
}

TEST_F(CommandLine, RunWritesResultsAndTheTable) {
    const std::string file = write("tiny.yaml", testing::kTinyExperimentYaml);
    const Outcome o = hopperlab("run " + file + " --out " + (dir / "out").string() + " --jobs 2 --samples 2 --duration 2");
    EXPECT_EQ(o.exitCode, 0) << o.output;
    EXPECT_TRUE(fs::exists(dir / "out" / "results.h5"));
    EXPECT_NE(o.output.find("obstacle.diameter = none"), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("+-"), std::string::npos);
    EXPECT_NE(o.output.find("samples 4/4"), std::string::npos) << o.output;  // the progress line
}

TEST_F(CommandLine, UnwritableOutputFolderIsBadInput) {
    const std::string file = write("tiny.yaml", testing::kTinyExperimentYaml);
    write("blocker", "a file, not a folder");
    const Outcome o = hopperlab("run " + file + " --out " + (dir / "blocker" / "out").string());
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_NE(o.output.find("cannot create the output folder"), std::string::npos) << o.output;
}

}  // namespace
}  // namespace hopperlab
