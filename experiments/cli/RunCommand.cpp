#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>

#include "cli/Commands.h"
#include "cli/ExperimentInput.h"
#include "cli/FigureLines.h"
#include "cli/RunOutputs.h"
#include "execution/CostEstimate.h"
#include "execution/DurableFile.h"
#include "execution/MpiRunner.h"
#include "execution/OutputLock.h"
#include "execution/Runner.h"
#include "execution/SampleJournal.h"
#include "execution/StagingFolder.h"
#include "experiment/ExperimentLoader.h"
#include "experiment/OutputNames.h"
#include "figures/Figures.h"
#include "figures/FrameCapture.h"
#include "figures/Report.h"
#include "figures/RunReport.h"
#include "results/ResultsFile.h"
#include "results/TrajectoryCapture.h"

namespace hopperlab {

namespace fs = std::filesystem;

// "" when some sample gave a result; else the first failure, with its place.
static std::string everySampleFailed(const ExperimentResult& r) {
    std::string first;
    for (const PointResult& p : r.points)
        for (std::size_t k = 0; k < p.samples.size(); ++k) {
            if (!p.samples[k].failed) return "";
            if (first.empty())
                first = (p.label.empty() ? std::string() : p.label + ", ") + "sample " + std::to_string(k) + ": " +
                        p.samples[k].failure;
        }
    return first.empty() ? "no sample ran" : first;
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

// The experiment as the flags make it: loaded, overridden, and with
// --point and --sample the one sample alone, with the seed it had in the
// whole run (every rank replays the same one). Returns what is wrong, or "".
static std::string loadRun(const RunCommandArgs& args, Experiment& experiment) {
    try {
        experiment = loadExperimentArgument(args.experimentFile);
        applyOverrides(experiment, args.overrides);
        validateOutputNames(experiment);
    } catch (const InputError& e) {
        return e.what();
    }
    if (!args.point || !args.sample) return "";
    const int points = experiment.pointCount(), samples = experiment.run.samples;
    if (*args.point >= points)
        return "--point " + std::to_string(*args.point) + ": " + args.experimentFile + " has " +
               std::to_string(points) + " point(s), 0 to " + std::to_string(points - 1);
    if (*args.sample >= samples)
        return "--sample " + std::to_string(*args.sample) + ": each point of " + args.experimentFile + " has " +
               std::to_string(samples) + " sample(s), 0 to " + std::to_string(samples - 1);
    experiment = replaySample(experiment, *args.point, *args.sample);
    return "";
}

// Everything a finished run writes, from one summary and one analysis:
// the results file (complete under a temporary name, `partial`, before
// any figure is drawn, and moved into place after them), the summary
// table, the trajectories and figures (drawn into `staging`, then moved
// into `outDir`), report.md and the lines naming each file. The journal
// goes once the results file holds every sample. Throws on a failure, with
// `partial` naming the complete results if they were written.
static void writeRunOutputs(const Experiment& experiment, const ExperimentResult& result, const FrameCapture& capture,
                            TrajectoryCapture& trajectories, SampleJournal& journal, const fs::path& staging,
                            const std::string& outDir, const std::string& resultsPath, std::string& partial) {
    const StoredResults stored = storedResultsOf(experiment, result);
    const ResultsAnalysis analysis = analyzeResults(stored);
    partial = writeResultsPartial(resultsPath, experiment, result, stored, analysis);
    printSummaryTable(stdout, experiment, result);
    const std::vector<std::string> trajectoryFiles = trajectories.finish();
    std::vector<std::string> figures;
    if (experiment.outputs.wantsFigures()) {
        createFolder(staging.string());
        figures = writeSnapshotFigures(experiment, capture, staging.string());
        if (!experiment.outputs.plots.empty())
            for (const std::string& name : writePlots(stored, analysis, staging.string()))
                figures.push_back(name);
    }
    if (fs::exists(staging)) {
        moveFigures(staging, outDir);
        fs::remove_all(staging);
    }
    commitResults(partial, resultsPath);
    journal.remove();  // the results file now holds every sample
    std::vector<std::string> outputs = figures;
    outputs.insert(outputs.end(), trajectoryFiles.begin(), trajectoryFiles.end());
    removeStaleFrames(outDir, outputs);
    std::printf("results: %s\n", resultsPath.c_str());
    // The headline numbers beside the results.
    std::printf("report: %s\n",
                (fs::path(outDir) / writeRunReport(stored, analysis, figures, outDir)).string().c_str());
    for (const SteadinessCheck& c : analysis.steadiness)
        if (c.drifts())
            std::fprintf(stderr,
                         "warning: %s: not steady: the flowrate of the window's second half differs from the "
                         "first by %+.2f +- %.2f 1/s (%.2f against %.2f); a longer run.warmup may help\n",
                         experiment.pointLabel(c.point).c_str(), c.difference, c.stderror, c.secondHalf,
                         c.firstHalf);
    printFigureLines(stdout, outDir, figures);
    for (const std::string& name : trajectoryFiles)
        std::printf("trajectory: %s\n", (fs::path(outDir) / name).string().c_str());
}

// The run itself. With `session` (MPI, several ranks) every rank loads the
// experiment; rank 0 runs it as a single process would, with the other
// ranks as remote workers (MpiRunner.h), and alone prints and writes.
static int runOnThisRank(const RunCommandArgs& args, mpi::Session* session) {
    Experiment experiment;
    std::string outDir;
    int jobs = defaultJobs(args.jobs);
    const std::string loadError = loadRun(args, experiment);
    int threads = jobs;  // in all, over every rank
#ifdef HOPPERLAB_WITH_MPI
    std::unique_ptr<mpi::Coordinator> coordinator;
    RankTeam team;
    if (session) {
        if (const std::optional<int> code = joinRanks(*session, loadError, args.jobs, jobs, team)) return *code;
        if (session->rank() != 0) {
            // A worker: no prompt, no progress line, no file; rank 0 says it all.
            mpi::serveAsWorker(experiment, jobs);
            return kExitDone;
        }
        threads = team.threads;
        coordinator = std::make_unique<mpi::Coordinator>(*session, experiment);
    }
    // Rank 0 stopping before the run: the workers are waiting for tasks.
    auto stop = [&](int code) {
        if (coordinator) coordinator->dismiss();
        return code;
    };
#else
    (void)session;
    auto stop = [](int code) { return code; };
#endif
    if (!loadError.empty()) {
        std::fprintf(stderr, "error: %s\n", loadError.c_str());
        return kExitBadInput;
    }
    // A replay's default folder is its own, so it never replaces the whole run's file.
    std::string defaultOut = "out/" + experiment.name;
    if (experiment.replayOf)
        defaultOut += "/point" + std::to_string(experiment.replayOf->point) + "_sample" +
                      std::to_string(experiment.replayOf->sample);
    outDir = args.outDir.empty() ? defaultOut : args.outDir;
    BudgetGate gate;
    gate.hours = args.budgetHours;
    gate.yes = args.yes;
    gate.howToLower = "lower run.samples, run.duration, run.band.snapshots or the sweep";
    if (const std::optional<int> code = checkBudget(experiment, jobs, threads, outDir, gate)) return stop(*code);
    std::unique_ptr<OutputLock> lock;
    try {
        lock = prepareOutputFolder(outDir, "run", runOutputPlan(args.experimentFile, outDir, experiment));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return stop(kExitBadInput);
    }
    removeLeftoversOfKilledRuns(outDir);
    // A figure-less run never loads the renderer (no GL library, no context);
    // one with figures loads it before hours of simulation, not after.
    if (experiment.outputs.wantsFigures())
        if (const std::string problem = rendererProblem(); !problem.empty()) {
            std::fprintf(stderr, "error: %s\n", problem.c_str());
            return stop(kExitFailure);
        }
    FrameCapture capture(experiment);
    const fs::path staging = fs::path(outDir) / (".hopperlab-staging-" + std::to_string(getpid()));
    // Trajectories are written as their samples run, into the staging
    // folder, and move into place with the figures.
    TrajectoryCapture trajectories(experiment, (staging / "trajectories").string(), args.provenance);
    RunOptions options;
    // Frames stay in this process: Runner.cpp keeps the tasks that draw or
    // write them here.
    if (!capture.empty() || !trajectories.empty())
        options.configureHooks = [&](int point, int sample, SampleHooks& hooks) {
            capture.configure(point, sample, hooks);
            trajectories.configure(point, sample, hooks);
        };
    // No more threads than samples that can run at once (ranks share theirs out).
    options.jobs = session ? jobs : std::max(1, concurrentTasks(experiment, jobs));
    options.progress = !args.quiet;
    if (session)
        std::fprintf(stderr, "%s: %d point(s) x %d sample(s) of %g s on %d MPI rank(s), %d thread(s) in all\n",
                     experiment.name.c_str(), experiment.pointCount(), experiment.run.samples,
                     experiment.run.duration, session->size(), threads);
    else
        std::fprintf(stderr, "%s: %d point(s) x %d sample(s) of %g s on %d thread(s)\n",
                     experiment.name.c_str(), experiment.pointCount(), experiment.run.samples,
                     experiment.run.duration, options.jobs);
    const std::string resultsPath = (fs::path(outDir) / experiment.outputs.resultsFile).string();
    // Every finished sample goes to the journal at once (fsync), so a killed
    // run loses only the samples in flight; --resume reads them back.
    const std::unique_ptr<SampleJournal> journal =
        openSampleJournal(resultsPath + ".journal", resolvedYaml(experiment), args.resume, args.fresh);
    if (!journal) return stop(kExitBadInput);
    // Restored samples are never handed out (neither to a thread nor to a rank).
    options.restore = [&](int point, int sample, SampleResult& out) { return journal->restore(point, sample, out); };
    std::atomic<int> computed{0};
    options.onSampleDone = [&](int point, int sample, const SampleResult& r) {
        journal->record(point, sample, r);
        ++computed;
    };
#ifdef HOPPERLAB_WITH_MPI
    options.remote = coordinator.get();
#endif
    std::string partial;
    try {
        if (!trajectories.empty()) {
            createFolder(staging.string());
            createFolder((staging / "trajectories").string());
        }
        ExperimentResult result = runExperiment(experiment, options);
        result.provenance = args.provenance;
#ifdef HOPPERLAB_WITH_MPI
        if (coordinator) {
            // Which rank computed how many samples, on how many threads.
            result.jobs = threads;
            printSamplesByRank(team, computed, coordinator->samplesByRank());
        }
#endif
        if (const std::string failure = everySampleFailed(result); !failure.empty()) {
            // Nothing was measured: no results file, figures or report
            // replace an earlier run's, and no journal holds failures to resume.
            printSummaryTable(stdout, experiment, result);
            journal->remove();
            fs::remove_all(staging);
            std::fprintf(stderr, "error: every sample failed: %s; nothing written to %s\n", failure.c_str(),
                         outDir.c_str());
#ifdef HOPPERLAB_WITH_MPI
            if (coordinator && !coordinator->workersReleased()) coordinator->dismiss();
#endif
            return kExitFailure;
        }
        writeRunOutputs(experiment, result, capture, trajectories, *journal, staging, outDir, resultsPath,
                        partial);
    } catch (const std::exception& e) {
        std::error_code ignored;
        fs::remove_all(staging, ignored);
        // A figure's message names its final place, not the staging folder.
        std::string message = e.what();
        const std::string hidden = staging.string() + "/";
        for (auto at = message.find(hidden); at != std::string::npos; at = message.find(hidden))
            message.replace(at, hidden.size(), (fs::path(outDir) / "").string());
        std::fprintf(stderr, "error: %s\n", message.c_str());
        // Hours of simulation are not thrown away for a figure: the complete
        // file stays under its temporary name, and any earlier one in place.
        if (!partial.empty() && fs::exists(partial))
            std::fprintf(stderr, "error: the new results are complete in %s (hopperlab plot redraws its figures); "
                                 "%s is left as it was\n", partial.c_str(), resultsPath.c_str());
#ifdef HOPPERLAB_WITH_MPI
        endRanksAfterFailure(session, coordinator.get());
#endif
        return kExitFailure;
    }
    reportLoadedLibraries();
    return kExitDone;
}

int runCommand(const RunCommandArgs& args) {
    return withMpiRanks([&](mpi::Session* session) { return runOnThisRank(args, session); });
}

}  // namespace hopperlab
