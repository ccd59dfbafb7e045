#include "cli/RunOutputs.h"

#include <filesystem>

#include "execution/SampleJournal.h"
#include "experiment/OutputNames.h"
#include "experiment/ResolvedYaml.h"
#include "results/RunIdentity.h"
#include "results/Trajectory.h"

namespace hopperlab {

namespace fs = std::filesystem;

OutputPlan runOutputPlan(const std::string& experimentFile, const std::string& outDir, const Experiment& experiment) {
    OutputPlan plan("--out");
    plan.input(experimentFile);
    const fs::path out(outDir);
    const std::string results = (out / experiment.outputs.resultsFile).string();
    plan.file(results, [experiment](const std::string& path) { return resultsOfAnotherRun(path, experiment); });
    const std::string header = resolvedYaml(experiment);
    plan.file(results + ".journal", [header](const std::string& path) {
        return SampleJournal::ofAnotherExperiment(path, header)
                   ? std::string("it keeps the finished samples of another experiment, which neither --resume nor "
                                 "--fresh may take over; choose another --out, or remove it yourself")
                   : std::string();
    });
    plan.file((out / "report.md").string());
    plan.folder((out / "snapshots").string());
    plan.folder((out / "trajectories").string());
    for (const auto& [name, caption] : snapshotFigureNames(experiment)) plan.file((out / name).string());
    for (const PlotOutputs& p : experiment.outputs.plots)
        for (const std::string& name : plotFiles(p)) plan.file((out / name).string());
    // Trajectories are HDF5 too: this run's folder (its results file checked
    // above) holds its own earlier ones, which it replaces.
    if (const auto& t = experiment.outputs.trajectory)
        for (const auto& [point, sample] : t->tasks(experiment.pointCount()))
            plan.file((out / trajectoryPath(experiment, point, sample)).string(),
                      [](const std::string&) { return std::string(); });
    return plan;
}

}  // namespace hopperlab
