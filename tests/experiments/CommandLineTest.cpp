#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

#include "TinyExperiment.h"
#include "ScratchFolder.h"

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
    std::string write(const std::string& name, const std::string& text) {
        const fs::path p = dir / name;
        std::ofstream(p) << text;
        return p.string();
    }
    testing::ScratchFolder dir{"cli"};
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

namespace hopperlab {
namespace {

const char* kFigureYaml = R"(
name: tiny-figures
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep: {parameter: obstacle.diameter, values: [none, 2]}
outputs:
  snapshots: {every: 1, samples: [0], points: [1], size: [200, 400]}
  panels: [{time: 2, sample: 1, size: [500, 400]}]
  plots: [{type: flowrate_vs_parameter, x: obstacle.diameter}, {type: velocity_density}]
)";

TEST_F(CommandLine, RunWithoutFiguresLoadsNoGraphicsLibrary) {
    const std::string file = write("tiny.yaml", testing::kTinyExperimentYaml);
    const Outcome o = hopperlab("run " + file + " --quiet --out " + (dir / "out").string());
    ASSERT_EQ(o.exitCode, 0) << o.output;
    // Not --quiet: the report is printed on success.
    const std::string command = "HOPPERLAB_REPORT_LIBRARIES=1 " + std::string(HOPPERLAB_EXE) + " run " + file +
                                " --out " + (dir / "out").string() + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    std::string out;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
    pclose(pipe);
    EXPECT_NE(out.find("loaded: no graphics library"), std::string::npos) << out;
    // Nor is any linked: the renderer is a module loaded only for figures.
    FILE* ldd = popen(("ldd " + std::string(HOPPERLAB_EXE)).c_str(), "r");
    std::string libs;
    while (std::size_t n = std::fread(buf, 1, sizeof buf, ldd)) libs.append(buf, n);
    pclose(ldd);
    EXPECT_EQ(libs.find("OSMesa"), std::string::npos) << libs;
    EXPECT_EQ(libs.find("libGL"), std::string::npos) << libs;
    EXPECT_EQ(libs.find("freetype"), std::string::npos) << libs;
}

TEST_F(CommandLine, RunWithFiguresWritesThemAndPlotRedrawsThePlotsFromTheFile) {
    const std::string file = write("fig.yaml", kFigureYaml);
    const fs::path out = dir / "out";
    const Outcome o = hopperlab("run " + file + " -o " + out.string());
    ASSERT_EQ(o.exitCode, 0) << o.output;
    // The snapshot series is one line; the panel and plots one line each.
    EXPECT_NE(o.output.find("\nfigures: 3 snapshots in " + out.string() +
                            "/snapshots/ (point001_sample000_t0000.000.png ... point001_sample000_t0002.000.png)\n"
                            "figure: " + (out / "panel_sample001_t0002.000.png").string() + "\n"),
              std::string::npos)
        << o.output;
    EXPECT_NE(o.output.find("\nfigure: " + (out / "velocity_density.png").string() + "\n"), std::string::npos)
        << o.output;
    EXPECT_EQ(o.output.find("figure: " + out.string() + "/snapshots/"), std::string::npos) << o.output;
    for (const char* name : {"snapshots/point001_sample000_t0000.000.png", "snapshots/point001_sample000_t0001.000.png",
                             "snapshots/point001_sample000_t0002.000.png", "panel_sample001_t0002.000.png",
                             "flowrate_vs_obstacle_diameter.png", "velocity_density.png"})
        EXPECT_TRUE(fs::exists(out / name)) << name << "\n" << o.output;
    EXPECT_FALSE(fs::exists(out / "snapshots/point000_sample000_t0001.000.png"));

    const fs::path again = dir / "again";
    const Outcome p = hopperlab("plot " + (out / "results.h5").string() + " --out " + again.string());
    ASSERT_EQ(p.exitCode, 0) << p.output;
    for (const char* name : {"flowrate_vs_obstacle_diameter.png", "velocity_density.png"}) {
        std::ifstream a(out / name, std::ios::binary), b(again / name, std::ios::binary);
        const std::string da((std::istreambuf_iterator<char>(a)), {}), db((std::istreambuf_iterator<char>(b)), {});
        EXPECT_FALSE(da.empty());
        EXPECT_EQ(da, db) << name;
    }
    EXPECT_EQ(hopperlab("plot " + (dir / "nothing.h5").string()).exitCode, 2);
}

// --plots-from draws another file's plots of the same run (reference
// flowrates added after it); a file of another run is refused, exit 2,
// and the figures already drawn stay as they were.
TEST_F(CommandLine, PlotDrawsThePlotsOfAnotherFileOfTheSameRun) {
    const std::string base = R"(
name: tiny-plot
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 120}
run: {duration: 2, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep: {parameter: obstacle.diameter, values: [none, 2]}
)";
    const std::string file =
        write("plain.yaml", base + "outputs: {plots: [{type: flowrate_vs_parameter, x: obstacle.diameter}]}\n");
    const fs::path out = dir / "out";
    ASSERT_EQ(hopperlab("run " + file + " --quiet --out " + out.string()).exitCode, 0);
    auto bytes = [](const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), {});
    };
    const fs::path png = out / "flowrate_vs_obstacle_diameter.png";
    const std::string before = bytes(png);
    ASSERT_FALSE(before.empty());

    const std::string other = write("other.yaml", R"(
name: tiny-plot
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 120}
run: {duration: 2, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep: {parameter: obstacle.diameter, values: [none, 2.5]}
outputs: {plots: [{type: flowrate_vs_parameter, x: obstacle.diameter}]}
)");
    const Outcome refused = hopperlab("plot " + (out / "results.h5").string() + " --plots-from " + other);
    EXPECT_EQ(refused.exitCode, 2) << refused.output;
    EXPECT_NE(refused.output.find(other + ": describes another run than"), std::string::npos) << refused.output;
    EXPECT_EQ(bytes(png), before);

    const std::string annotated = write("annotated.yaml", base + R"(outputs:
  plots:
    - type: flowrate_vs_parameter
      x: obstacle.diameter
      references: [{label: published, flowrate: 40, error: 2, x: 2}]
)");
    const Outcome drawn = hopperlab("plot " + (out / "results.h5").string() + " --plots-from " + annotated);
    ASSERT_EQ(drawn.exitCode, 0) << drawn.output;
    EXPECT_NE(bytes(png), before);
}

}  // namespace
}  // namespace hopperlab
