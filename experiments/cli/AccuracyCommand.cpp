#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "figures/AccuracyReport.h"
#include "studies/Accuracy.h"
#include "cli/Commands.h"
#include "cli/ExperimentInput.h"
#include "experiment/ExperimentLoader.h"
#include "execution/OutputLock.h"
#include "execution/OutputPlan.h"

namespace hopperlab {

namespace fs = std::filesystem;

// Runs an experiment file's `accuracy:` study and writes its report.
int accuracyCommand(const AccuracyCommandArgs& args) {
    Experiment e;
    std::string outDir;
    try {
        e = loadExperimentArgument(args.experimentFile);
        applyOverrides(e, args.overrides);
        if (!e.accuracy)
            throw InputError(e.sourcePath, {}, "accuracy", "missing: this command needs an 'accuracy:' section");
        outDir = args.outDir.empty() ? "out/" + e.name : args.outDir;
    } catch (const InputError& err) {
        std::fprintf(stderr, "error: %s\n", err.what());
        return kExitBadInput;
    }
    std::unique_ptr<OutputLock> lock;  // held to the end
    try {
        // Every file it writes, checked before and under the lock.
        OutputPlan plan("--out");
        plan.input(args.experimentFile);
        for (const std::string& name : accuracyReportFiles()) plan.file((fs::path(outDir) / name).string());
        lock = prepareOutputFolder(outDir, "accuracy", plan);
    } catch (const std::exception& err) {
        std::fprintf(stderr, "error: %s\n", err.what());
        return kExitBadInput;
    }
    // Fail before the study, not after.
    if (const std::string problem = rendererProblem(); !problem.empty()) {
        std::fprintf(stderr, "error: %s\n", problem.c_str());
        return kExitFailure;
    }
    try {
        const AccuracyReport report = runAccuracyStudy(e, defaultJobs(args.jobs), !args.quiet);
        for (const std::string& name : writeAccuracyReport(report, e, outDir))
            std::printf("wrote %s\n", (fs::path(outDir) / name).string().c_str());
        std::ifstream md(fs::path(outDir) / "accuracy.md");
        std::printf("\n%s", std::string(std::istreambuf_iterator<char>(md), {}).c_str());
    } catch (const std::exception& err) {
        std::fprintf(stderr, "error: %s\n", err.what());
        return kExitFailure;
    }
    return kExitDone;
}

}  // namespace hopperlab
