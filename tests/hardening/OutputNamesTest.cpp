// Output names cannot destroy data: every name is checked after YAML
// unescaping (no control character, no '.', '..' or hidden name), and no
// two outputs of one run share a name in the output folder, so a bad name
// stops the run before any simulation, with exit 2 and one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Launch.h"
#include "ScratchFolder.h"

namespace hopperlab::testing {
namespace {

namespace fs = std::filesystem;

const std::string kBase = R"(
scene:
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
sweep: {parameter: hopper.angle, values: [20, 30]}
)";

struct BadName {
    const char* label;
    std::string yaml;      // appended to kBase
    std::string expected;  // in the one-line message
};

const std::vector<BadName> kBadNames = {
    {"ResultsOverTheReport", "outputs: {results: report.md}",
     "outputs.results: writes report.md, which the run's report writes too; choose another name"},
    {"ResultsWithANul", "outputs: {results: \"r\\u0000.h5\"}",
     "outputs.results: expected a plain file name such as results.h5, not a control character (r\\x00.h5)"},
    {"ResultsDotDot", "outputs: {results: \"..\"}",
     "outputs.results: expected a plain file name such as results.h5, not a name starting with '.' ('..')"},
    {"ResultsHidden", "outputs: {results: .r.h5}", "not a name starting with '.'"},
    {"ResultsOverTheSnapshotsFolder", "outputs: {results: snapshots, snapshots: {times: [1]}}",
     "outputs.results: writes snapshots, which outputs.snapshots (its folder) writes too"},
    {"NameWithANul", "name: \"a\\u0000b\"", "name: expected a plain folder name without control characters, got 'a\\x00b'"},
    {"NameWithANewline", "name: \"a\\nb\"", "got 'a\\x0ab'"},
    {"NameWithAnEscapeSequence", "name: \"\\e[31mred\"", "got '\\x1b[31mred'"},
    {"PlotFileWithAnEscape", "outputs: {plots: [{type: velocity_density, file: \"\\e[1m.png\"}]}",
     "outputs.plots[0].file: expected a plain file name ending in .png, not a control character"},
    {"TwoPlotsOneFile",
     "outputs: {plots: [{type: velocity_density, file: a.png}, {type: flowrate_vs_parameter, x: hopper.angle, file: a.png}]}",
     "outputs.plots[1].file: writes a.png, which outputs.plots[0].file writes too"},
    {"APlotOverAnotherPlotsPart",
     "outputs: {plots: [{type: band_vs_parameter, x: hopper.angle, file: b.png}, {type: velocity_density, file: "
     "b_density.png}]}",
     "outputs.plots[1].file: writes b_density.png, which outputs.plots[0].file writes too"},
    {"SnapshotTimesRoundingToOneName", "outputs: {snapshots: {every: 0.0005, size: [100, 200]}}",
     "outputs.snapshots.times: frames at t = 0.0005 s and t = 0.001 s would both be written as ..._t0000.001.png; "
     "file names keep 1 ms, so times must be at least 1 ms apart"},
    {"SnapshotTimesListedTwice", "outputs: {snapshots: {times: [1, 1.0004]}}", "frames at t = 1 s and t = 1.0004 s"},
    {"SnapshotSampleListedTwice", "outputs: {snapshots: {times: [1], samples: [0, 0]}}",
     "outputs.snapshots.samples: 0 is listed twice"},
    {"TwoPanelsOneFile", "outputs: {panels: [{time: 1}, {time: 1.0001}]}",
     "outputs.panels[1].time: writes panel_sample000_t0001.000.png, which outputs.panels[0].time writes too"},
};

class OutputNames : public ::testing::TestWithParam<BadName> {
protected:
    ScratchFolder dir{"names"};
};

TEST_P(OutputNames, AreRefusedBeforeAnySimulationOnOneLine) {
    const BadName& c = GetParam();
    const std::string file = (dir / "experiment.yaml").string();
    std::ofstream(file) << kBase << c.yaml << "\n";
    for (const char* command : {"check", "run"}) {
        std::vector<std::string> args = {command, file};
        if (std::string(command) == "run") args.insert(args.end(), {"--out", (dir / "out").string(), "--quiet"});
        const Outcome o = runHopperlab(args);
        EXPECT_EQ(o.exitCode, 2) << command << "\n" << o.err;
        EXPECT_EQ(o.err.rfind("error: " + file + ":", 0), 0u) << o.err;  // file:line:col
        EXPECT_NE(o.err.find(c.expected), std::string::npos) << command << "\n" << o.err;
        EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << "one line:\n" << o.err;
        for (char ch : o.err) EXPECT_FALSE((unsigned char)ch < 0x20 && ch != '\n') << "raw control byte\n" << o.err;
    }
    EXPECT_FALSE(fs::exists(dir / "out"));
}

INSTANTIATE_TEST_SUITE_P(Table, OutputNames, ::testing::ValuesIn(kBadNames),
                         [](const ::testing::TestParamInfo<BadName>& info) { return std::string(info.param.label); });

}  // namespace
}  // namespace hopperlab::testing
