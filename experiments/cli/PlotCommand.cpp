#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/Commands.h"
#include "experiment/ExperimentLoader.h"
#include "experiment/ResolvedYaml.h"
#include "figures/Figures.h"
#include "execution/OutputLock.h"
#include "results/ResultsFile.h"
#include "figures/RunReport.h"

namespace hopperlab {

namespace fs = std::filesystem;

namespace {

// The experiment without what may differ between two files of one run: its
// outputs.
std::string withoutOutputs(Experiment e) {
    e.outputs = OutputsDef{};
    return resolvedYaml(e);
}

}  // namespace

// Redraws every plot of a results file, and its report.md, from the file
// alone, and rewrites the file's /analysis from its data.
int plotCommand(const PlotCommandArgs& args) {
    StoredResults results;
    try {
        results = readResults(args.resultsFile);
        if (!args.plotsFrom.empty()) {
            const Experiment other = loadExperiment(args.plotsFrom);
            if (withoutOutputs(other) != withoutOutputs(results.experiment))
                throw std::invalid_argument(args.plotsFrom + ": describes another run than " + args.resultsFile +
                                            " (its scene, run settings, sweep or name differ; only outputs may)");
            results.experiment.outputs.plots = other.outputs.plots;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    const std::string outDir =
        args.outDir.empty() ? fs::path(args.resultsFile).parent_path().string() : args.outDir;
    // The figures' folder (write-tested), and the results file's when it is
    // another one (its /analysis is rewritten, or a warning says why not),
    // belong to this command until it ends.
    std::vector<std::unique_ptr<OutputLock>> locks;
    try {
        const std::string resultsDir = fs::path(args.resultsFile).parent_path().string();
        locks.push_back(prepareOutputFolder(outDir.empty() ? "." : outDir, "plot"));
        if (!fs::equivalent(outDir.empty() ? "." : outDir, resultsDir.empty() ? "." : resultsDir))
            locks.push_back(std::make_unique<OutputLock>(resultsDir.empty() ? "." : resultsDir, "plot"));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    try {
        if (results.experiment.outputs.plots.empty())
            std::printf("%s asks for no plots\n", args.resultsFile.c_str());
        const std::string dir = outDir.empty() ? "." : outDir;
        // One analysis for the file's /analysis, the plots and report.md.
        const ResultsAnalysis analysis = analyzeResults(results);
        try {
            writeAnalysis(args.resultsFile, analysis);
            std::printf("wrote %s:/analysis\n", args.resultsFile.c_str());
        } catch (const std::exception& e) {
            std::fprintf(stderr, "warning: %s\n", e.what());
        }
        const std::vector<std::string> plots = writePlots(results, analysis, dir);
        for (const std::string& name : plots) std::printf("wrote %s\n", (fs::path(dir) / name).string().c_str());
        std::printf("wrote %s\n", (fs::path(dir) / writeRunReport(results, analysis, plots, dir)).string().c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitFailure;
    }
    return kExitDone;
}

}  // namespace hopperlab
