#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/Commands.h"
#include "cli/ExperimentInput.h"
#include "experiment/ExperimentLoader.h"
#include "experiment/ResolvedYaml.h"
#include "figures/Figures.h"
#include "execution/OutputLock.h"
#include "execution/OutputPlan.h"
#include "experiment/OutputNames.h"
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

// The folder holding `file` ("." for a bare name).
std::string folderOf(const std::string& file) {
    const std::string folder = fs::path(file).parent_path().string();
    return folder.empty() ? "." : folder;
}

}  // namespace

// Redraws every plot of a results file, and its report.md, from the file
// alone. The results file is only read: its /analysis stays what the run
// wrote, and report.md and the plots show the analysis of this build.
int plotCommand(const PlotCommandArgs& args) {
    StoredResults results;
    try {
        results = readResults(args.resultsFile);
        if (!args.plotsFrom.empty()) {
            const Experiment other = loadExperimentArgument(args.plotsFrom);
            if (withoutOutputs(other) != withoutOutputs(results.experiment))
                throw std::invalid_argument(args.plotsFrom + ": describes another run than " + args.resultsFile +
                                            " (its scene, run settings, sweep or name differ; only outputs may)");
            results.experiment.outputs.plots = other.outputs.plots;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    const std::string resultsDir = folderOf(args.resultsFile);
    const std::string dir = args.outDir.empty() ? resultsDir : args.outDir;
    // The figures' folder belongs to this command until it ends (created,
    // locked, write-tested); the results file's folder, when it is another,
    // is only read: no lock is taken and nothing is written there.
    std::unique_ptr<FolderReadLock> reading;
    std::unique_ptr<OutputLock> writing;
    try {
        std::error_code ec;
        if (!fs::exists(dir, ec) || !fs::equivalent(dir, resultsDir, ec))
            reading = std::make_unique<FolderReadLock>(resultsDir);
        OutputPlan plan("--out");
        plan.input(args.resultsFile);
        if (!args.plotsFrom.empty()) plan.input(args.plotsFrom);
        for (const PlotOutputs& p : results.experiment.outputs.plots)
            for (const std::string& name : plotFiles(p)) plan.file((fs::path(dir) / name).string());
        plan.file((fs::path(dir) / "report.md").string());
        writing = prepareOutputFolder(dir, "plot", plan);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    }
    try {
        if (results.experiment.outputs.plots.empty())
            std::printf("%s asks for no plots\n", args.resultsFile.c_str());
        // One analysis for the plots and report.md.
        const ResultsAnalysis analysis = analyzeResults(results);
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
