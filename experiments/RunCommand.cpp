#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "Commands.h"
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
    RunOptions options;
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
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitFailure;
    }
    return kExitDone;
}

}  // namespace hopperlab
