#include <cstdio>
#include <cstdlib>
#include <set>
#include <filesystem>
#include <fstream>
#include <thread>

#include "Commands.h"
#include "Figures.h"
#include "FrameCapture.h"
#include "ExperimentLoader.h"
#include "Report.h"
#include "ResultsFile.h"
#include "Runner.h"

namespace hopperlab {

namespace fs = std::filesystem;

int defaultJobs(int requested) {
    if (requested > 0) return requested;
    const unsigned cores = std::thread::hardware_concurrency();
    return cores ? int(cores) : 1;
}

// The output folder must be writable before hours of simulation start.
static std::string prepareOutDir(const std::string& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir, {}, "--out", "cannot create the output folder: " + ec.message());
    const fs::path probe = fs::path(dir) / ".hopperlab-write-test";
    std::ofstream test(probe);
    if (!test) throw InputError(dir, {}, "--out", "the output folder is not writable");
    test.close();
    fs::remove(probe, ec);
    return dir;
}

// With HOPPERLAB_REPORT_LIBRARIES set, lists the graphics libraries mapped
// into this process: the proof (tested) that a run without figures loads none.
static void reportLoadedLibraries() {
    if (!std::getenv("HOPPERLAB_REPORT_LIBRARIES")) return;
    std::ifstream maps("/proc/self/maps");
    std::set<std::string> seen;
    for (std::string line; std::getline(maps, line);) {
        const auto slash = line.find('/');
        if (slash == std::string::npos) continue;
        const std::string path = line.substr(slash);
        for (const char* lib : {"libOSMesa", "libGL", "hopperlab_render", "libfreetype", "libpng", "libLLVM"})
            if (path.find(lib) != std::string::npos && seen.insert(path).second)
                std::fprintf(stderr, "loaded: %s\n", path.c_str());
    }
    if (seen.empty()) std::fprintf(stderr, "loaded: no graphics library\n");
}

int runCommand(const RunCommandArgs& args) {
    Experiment experiment;
    std::string outDir;
    try {
        experiment = loadExperiment(args.experimentFile);
        applyOverrides(experiment, {args.samples, args.duration});
        outDir = prepareOutDir(args.outDir.empty() ? "out/" + experiment.name : args.outDir);
    } catch (const InputError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    // A figure-less run never loads the renderer (no GL library, no context);
    // one with figures loads it before hours of simulation, not after.
    if (experiment.outputs.wantsFigures()) {
        try {
            renderer();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "error: %s\n", e.what());
            return kExitFailure;
        }
    }
    FrameCapture capture(experiment);
    RunOptions options;
    if (!capture.empty())
        options.configureHooks = [&](int point, int sample, SampleHooks& hooks) {
            capture.configure(point, sample, hooks);
        };
    options.jobs = defaultJobs(args.jobs);
    options.progress = !args.quiet;
    std::fprintf(stderr, "%s: %d point(s) x %d sample(s) of %g s on %d thread(s)\n",
                 experiment.name.c_str(), experiment.pointCount(), experiment.run.samples,
                 experiment.run.duration, options.jobs);
    try {
        const ExperimentResult result = runExperiment(experiment, options);
        const std::string resultsPath = (fs::path(outDir) / experiment.outputs.resultsFile).string();
        writeResults(resultsPath, experiment, result);
        printSummaryTable(stdout, experiment, result);
        std::printf("results: %s\n", resultsPath.c_str());
        std::vector<std::string> figures = writeSnapshotFigures(experiment, capture, outDir);
        if (!experiment.outputs.plots.empty())
            for (const std::string& name : writePlots(readResults(resultsPath), outDir)) figures.push_back(name);
        for (const std::string& name : figures) std::printf("figure: %s\n", (fs::path(outDir) / name).string().c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitFailure;
    }
    reportLoadedLibraries();
    return kExitDone;
}

}  // namespace hopperlab
