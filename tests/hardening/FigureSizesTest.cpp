// Image sizes the renderer cannot draw are refused when the file is read,
// naming the size field, before any simulation: frames and panels below
// 64 px a side or too narrow for their scenes beside the colour bar (whose
// type grows with the height), plots below 200 x 150 px. The width the
// message asks for does draw.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "Launch.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

const std::string kBase = R"(name: sizes
scene:
  particles: {count: 120}
run: {duration: 1.2, warmup: 1, samples: 1, seed: 5, band: {snapshots: 10}}
sweep: {parameter: hopper.angle, values: [20, 25, 30, 35, 40, 45]}
)";

class FigureSizes : public ::testing::Test {
protected:
    void SetUp() override {
        out = dir / "out";
        file = (dir / "experiment.yaml").string();
    }
    // The one line `check` and `run` refuse `outputs` with (exit 2, nothing written).
    std::string refusal(const std::string& outputs) {
        std::ofstream(file) << kBase << "outputs:\n  " << outputs << "\n";
        const Outcome checked = runHopperlab({"check", file});
        EXPECT_EQ(checked.exitCode, 2) << checked.out;
        const Outcome ran = runHopperlab({"run", file, "--out", out.string(), "--quiet"});
        EXPECT_EQ(ran.exitCode, 2);
        EXPECT_EQ(ran.err, checked.err);
        EXPECT_FALSE(fs::exists(out));
        EXPECT_EQ(std::count(checked.err.begin(), checked.err.end(), '\n'), 1) << checked.err;
        return checked.err;
    }
    ScratchFolder dir{"sizes"};
    fs::path out;
    std::string file;
};

TEST_F(FigureSizes, AFrameBelowTheRenderersSmallestIsRefusedAtItsSizeField) {
    EXPECT_EQ(refusal("snapshots: {times: [1], size: [63, 400]}"),
              "error: " + file + ":7:33: outputs.snapshots.size: 63 x 400 px is below the smallest frame the renderer "
                                 "draws, 64 x 64 px\n");
}

TEST_F(FigureSizes, AFrameTooNarrowForItsHeightSaysHowWideItMustBe) {
    // 2 % of 16384 rows is 328 px type: the colour bar alone is wider than 1500 px.
    const std::string err = refusal("snapshots: {times: [1], size: [1500, 16384]}");
    EXPECT_NE(err.find(":7:33: outputs.snapshots.size: 1500 x 16384 px leaves no room for the scene: at this height the "
                       "type is 328 px and the margins, gaps and colour bar take about "),
              std::string::npos)
        << err;
    EXPECT_NE(err.find(" px wide, or lower the height\n"), std::string::npos) << err;
}

TEST_F(FigureSizes, APanelOfManyPointsNeedsTheirShareOfTheWidth) {
    const std::string err = refusal("panels: [{time: 1, size: [300, 1200]}]");
    EXPECT_NE(err.find(":7:28: outputs.panels[0].size: 300 x 1200 px leaves no room for 6 scenes side by side"),
              std::string::npos)
        << err;
    EXPECT_NE(err.find(", or list fewer points\n"), std::string::npos) << err;
}

TEST_F(FigureSizes, APlotBelowTwoHundredByOneHundredFiftyIsRefused) {
    EXPECT_EQ(refusal("plots: [{type: flowrate_vs_parameter, x: hopper.angle, size: [1000, 149]}]"),
              "error: " + file + ":7:64: outputs.plots[0].size: 1000 x 149 px is below the smallest plot the renderer "
                                 "draws, 200 x 150 px\n");
}

TEST_F(FigureSizes, TheWidthTheMessageAsksForDraws) {
    // The loader's width is on the safe side of the renderer's own layout:
    // a frame and a panel exactly as wide as it asks for are drawn.
    const std::string frame = refusal("snapshots: {times: [1.1], points: [0], size: [100, 1400]}");
    const std::string panel = refusal("panels: [{time: 1.1, size: [300, 1400]}]");
    auto widthIn = [](const std::string& err) {
        const auto at = err.find("make it at least ") + 17;
        return std::stoi(err.substr(at));
    };
    std::ofstream(file) << kBase << "outputs:\n  snapshots: {times: [1.1], points: [0], size: [" << widthIn(frame)
                        << ", 1400]}\n  panels: [{time: 1.1, size: [" << widthIn(panel) << ", 1400]}]\n";
    const Outcome o = runHopperlab({"run", file, "--out", out.string(), "--quiet"});
    EXPECT_EQ(o.exitCode, 0) << o.err;
    EXPECT_TRUE(fs::exists(out / "snapshots" / "point000_sample000_t0001.100.png")) << o.err;
    EXPECT_TRUE(fs::exists(out / "panel_sample000_t0001.100.png")) << o.err;
}

}  // namespace
}  // namespace hopperlab::testing
