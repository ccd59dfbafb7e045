#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <memory>
#include <cstdlib>
#include <set>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cli/Commands.h"
#include "execution/CostEstimate.h"
#include "figures/Figures.h"
#include "figures/FrameCapture.h"
#include "experiment/ExperimentLoader.h"
#include "execution/MpiRunner.h"
#include "experiment/OutputNames.h"
#include "execution/DurableFile.h"
#include "execution/OutputLock.h"
#include "figures/Report.h"
#include "results/ResultsFile.h"
#include "figures/RunReport.h"
#include "execution/Runner.h"
#include "execution/SampleJournal.h"
#include "results/TrajectoryCapture.h"
#include "results/TrajectoryCost.h"

namespace hopperlab {

namespace fs = std::filesystem;

int defaultJobs(int requested) {
    const unsigned detected = std::thread::hardware_concurrency();
    const int cores = detected ? int(detected) : 1;
    if (requested <= 0) return cores;
    const int most = kThreadsPerCore * cores;
    if (requested <= most) return requested;
    std::fprintf(stderr, "note: --jobs %d: running %d thread(s), at most %d per core on the %d core(s) here\n",
                 requested, most, kThreadsPerCore, cores);
    return most;
}

// The output folder must be writable before hours of simulation start, and
// this run's: its lock is taken before anything else is written there, and
// held to the end (only rank 0 gets here; the workers write nothing).
static std::unique_ptr<OutputLock> prepareOutDir(const std::string& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir, {}, "--out", "cannot create the output folder: " + ec.message());
    auto lock = std::make_unique<OutputLock>(dir, "run");
    const fs::path probe = fs::path(dir) / ".hopperlab-write-test";
    std::ofstream test(probe);
    if (!test) throw InputError(dir, {}, "--out", "the output folder is not writable");
    test.close();
    fs::remove(probe, ec);
    return lock;
}

static std::string wholeNumber(double n) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f", n);
    return text;
}

// Whether to start a run whose estimate exceeds the time budget, the memory
// available or the free disk of its output folder: with --yes, always; on a
// terminal, the user says; in a script or a batch job, no (a mistake must
// not hold a node for days, nor fill a shared disk). Returns the exit code
// to stop with, or nothing to go on.
// `jobs` threads here hold the discs in memory; `threads` in all (every MPI
// rank's) share the work. Figures are drawn here, one at a time, after the
// simulation.
static std::optional<int> checkBudget(const Experiment& e, int jobs, int threads, const std::string& outDir,
                                      const RunCommandArgs& args) {
    if (args.yes) return std::nullopt;
    double budget = 0.0;
    try {
        budget = budgetHours(args.budgetHours);
    } catch (const InputError& err) {
        std::fprintf(stderr, "error: %s\n", err.what());
        return kExitBadInput;
    }
    std::vector<std::string> problems;
    std::string howToLower = "lower run.samples, run.duration, run.band.snapshots or the sweep";
    const MemoryEstimate memory = estimateMemory(e, jobs);
    const double available = availableMemoryBytes();
    if (available > 0.0 && memory.total() > available)
        problems.push_back("needs about " + formatBytes(memory.total()) + " of memory (band snapshots " +
                           formatBytes(memory.bandBytes) + ", frames " + formatBytes(memory.frameBytes) +
                           ", discs " + formatBytes(memory.particleBytes) + "), more than the " +
                           formatBytes(available) + " available");
    const int workers = concurrentTasks(e, threads);
    const double particleSteps = totalParticleSteps(e);
    const FigureCount figures = countFigures(e);
    const double freeDisk = freeDiskBytes(outDir);
    // Only a run that might not fit is worth measuring (up to 2 s of
    // simulation, about a second of drawing): at the slowest rates first.
    DrawCost draw = kSlowestDraw;
    // Trajectories are written by the sample threads as they run, one
    // file at a time at worst: their whole writing time adds to the wall.
    const TrajectoryCount trajectories = countTrajectories(e);
    TrajectoryCost trajectory = kSlowestTrajectory;
    double simulation = particleSteps / (kSlowestRate * workers);
    const bool mightNotFit =
        simulation + draw.seconds(figures) + trajectory.seconds(trajectories) > budget * 3600.0 ||
        (freeDisk > 0.0 && resultsBytes(e) + draw.bytes(figures) + trajectory.bytes(trajectories) > freeDisk);
    if (mightNotFit) {
        double wall = 0.0;
        simulation = particleSteps / calibrateRate(e, 2.0, wall) / workers;
        if (trajectories.files > 0) {
            try {
                trajectory = measureTrajectoryCost(e);
            } catch (const std::exception&) {
                // Judged at the slowest rates; the run itself says why it cannot write.
            }
        }
        simulation += trajectory.seconds(trajectories);
        if (figures.files() > 0) {
            try {
                draw = measureDrawCost(e);
            } catch (const std::exception&) {
                // Judged at the slowest rates; the renderer's error stops the run just after.
            }
        }
        const double drawing = draw.seconds(figures);
        if (simulation + drawing > budget * 3600.0) {
            std::string what = "is estimated to take at least " + formatDuration(simulation + drawing) + " on " +
                               std::to_string(workers) + " thread(s)";
            if (figures.files() > 0)
                what += " (simulation " + formatDuration(simulation) + ", drawing " + wholeNumber(figures.files()) +
                        " figure(s) of up to " + std::to_string(figures.largest.width) + " x " +
                        std::to_string(figures.largest.height) + " px " + formatDuration(drawing) + ")";
            problems.push_back(what + ", more than the budget of " + formatDuration(budget * 3600.0) +
                               " (--budget, HOPPERLAB_BUDGET_HOURS)");
        }
        const double disk = resultsBytes(e) + draw.bytes(figures) + trajectory.bytes(trajectories);
        if (freeDisk > 0.0 && disk > freeDisk)
            problems.push_back("needs about " + formatBytes(disk) + " of disk (" +
                               (figures.files() > 0 ? wholeNumber(figures.files()) + " PNG figure(s) " +
                                                          formatBytes(draw.bytes(figures)) + ", "
                                                    : std::string()) +
                               (trajectories.files > 0 ? wholeNumber(trajectories.files) + " trajectory file(s) " +
                                                             formatBytes(trajectory.bytes(trajectories)) + ", "
                                                       : std::string()) +
                               "results and journal " + formatBytes(resultsBytes(e)) + "), more than the " +
                               formatBytes(freeDisk) + " free at " + outDir);
        if (figures.files() > 0)
            howToLower += ", or draw fewer or smaller figures (outputs.snapshots: times or every, samples, points, size)";
        if (trajectories.files > 0)
            howToLower += ", or write fewer trajectory frames (outputs.trajectory: every, samples, points)";
    }
    if (problems.empty()) return std::nullopt;
    std::string what = "this run";
    for (std::size_t k = 0; k < problems.size(); ++k) what += (k ? ", and " : " ") + problems[k];
    if (askToStartAnyway(what, howToLower + " ('hopperlab check' shows the estimates)")) return std::nullopt;
    return kExitBadInput;
}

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

// Figures are drawn into a hidden folder beside the results and moved into
// place only when every figure and the results file are complete, so a
// failure halfway leaves the earlier set as it was. Renames within one
// folder tree are atomic.
static void moveFigures(const fs::path& staging, const fs::path& outDir) {
    for (const auto& entry : fs::recursive_directory_iterator(staging)) {
        if (!entry.is_regular_file()) continue;
        const fs::path target = outDir / fs::relative(entry.path(), staging);
        fs::create_directories(target.parent_path());
        fs::rename(entry.path(), target);
    }
}

// Staging folders and half-written files an earlier run left when it was
// killed (its pid is gone): removed, with a note.
static void removeLeftoversOfKilledRuns(const fs::path& outDir) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(outDir, ec)) {
        const std::string name = entry.path().filename().string();
        std::string::size_type at = std::string::npos;
        if (name.rfind(".hopperlab-staging-", 0) == 0)
            at = name.rfind('-') + 1;
        else if (name.rfind(".report.md.new-", 0) == 0)
            at = name.rfind('-') + 1;
        if (at == std::string::npos || at >= name.size()) continue;
        char* end = nullptr;
        const long pid = std::strtol(name.c_str() + at, &end, 10);
        if (*end != '\0' || pid <= 0 || pid == long(getpid())) continue;
        if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // still running (or not ours to judge)
        std::error_code removed;
        fs::remove_all(entry.path(), removed);
        if (!removed)
            std::fprintf(stderr, "note: removed %s, left by an earlier run that was killed (pid %ld)\n",
                         entry.path().string().c_str(), pid);
    }
}

// Frames, panels and trajectories of an earlier run that this run did not
// write (other times, points or samples): removed, so the folder holds one
// run's, and said so. Other files are left alone.
static void removeStaleFrames(const fs::path& outDir, const std::vector<std::string>& written) {
    const std::set<std::string> kept(written.begin(), written.end());
    std::vector<fs::path> stale;
    auto isFrame = [](const std::string& name, const char* prefix) {
        return name.rfind(prefix, 0) == 0 && name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0 &&
               name.find("_t") != std::string::npos;
    };
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(outDir / "snapshots", ec))
        if (entry.is_regular_file() && isFrame(entry.path().filename().string(), "point") &&
            !kept.count("snapshots/" + entry.path().filename().string()))
            stale.push_back(entry.path());
    // Trajectories: trajectories/point<P>_sample<S>.h5 or .xyz.
    for (const auto& entry : fs::directory_iterator(outDir / "trajectories", ec)) {
        const std::string name = entry.path().filename().string(), ext = entry.path().extension().string();
        if (entry.is_regular_file() && name.rfind("point", 0) == 0 && (ext == ".h5" || ext == ".xyz") &&
            !kept.count("trajectories/" + name))
            stale.push_back(entry.path());
    }
    for (const auto& entry : fs::directory_iterator(outDir, ec))
        if (entry.is_regular_file() && isFrame(entry.path().filename().string(), "panel_sample") &&
            !kept.count(entry.path().filename().string()))
            stale.push_back(entry.path());
    std::size_t removed = 0;
    for (const fs::path& p : stale) removed += fs::remove(p, ec) ? 1 : 0;
    if (removed > 0)
        std::fprintf(stderr, "note: removed %zu snapshot, panel or trajectory file(s) of an earlier run from %s (first: %s)\n",
                     removed, outDir.string().c_str(), stale.front().filename().string().c_str());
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

#ifdef HOPPERLAB_WITH_MPI
// The cores this process may run on (mpirun binds each rank to some), or 0.
static int allowedCores() {
    cpu_set_t set;
    CPU_ZERO(&set);
    return sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 0;
}
#endif

// The run itself. With `session` (MPI, several ranks) every rank loads the
// experiment; rank 0 runs it as a single process would, with the other
// ranks as remote workers (MpiRunner.h), and alone prints and writes.
static int runOnThisRank(const RunCommandArgs& args, mpi::Session* session) {
    Experiment experiment;
    std::string outDir;
    int jobs = defaultJobs(args.jobs);
    std::string loadError;
    try {
        experiment = loadExperiment(args.experimentFile);
        applyOverrides(experiment, {args.samples, args.duration});
        validateOutputNames(experiment);
    } catch (const InputError& e) {
        loadError = e.what();
    }
    // One sample alone, with the seed it had in the whole run (every rank
    // replays the same one).
    if (loadError.empty() && args.point && args.sample) {
        const int points = experiment.pointCount(), samples = experiment.run.samples;
        if (*args.point >= points)
            loadError = "--point " + std::to_string(*args.point) + ": " + args.experimentFile + " has " +
                        std::to_string(points) + " point(s), 0 to " + std::to_string(points - 1);
        else if (*args.sample >= samples)
            loadError = "--sample " + std::to_string(*args.sample) + ": each point of " + args.experimentFile +
                        " has " + std::to_string(samples) + " sample(s), 0 to " + std::to_string(samples - 1);
        else
            experiment = replaySample(experiment, *args.point, *args.sample);
    }
    int threads = jobs;  // in all, over every rank
#ifdef HOPPERLAB_WITH_MPI
    std::unique_ptr<mpi::Coordinator> coordinator;
    std::vector<std::string> hosts;
    std::vector<int> threadsByRank;
    if (session) {
        // Every rank reads the same file, so bad input usually fails on all
        // of them alike; either way all of them stop (none is left waiting),
        // and the error is printed once: by rank 0, or by the rank that
        // alone could not read it (e.g. a file missing on its node).
        const std::vector<int> failed = session->allGather(loadError.empty() ? 0 : 1);
        bool anyFailed = false;
        for (int f : failed) anyFailed = anyFailed || f;
        if (anyFailed) {
            if (session->rank() == 0 && !loadError.empty())
                std::fprintf(stderr, "error: %s\n", loadError.c_str());
            else if (!loadError.empty() && !failed[0])
                std::fprintf(stderr, "error: rank %d (%s): %s\n", session->rank(), session->host().c_str(),
                             loadError.c_str());
            return kExitBadInput;
        }
        // --jobs is per rank; by default, the cores mpirun bound this rank to.
        const int cores = allowedCores();
        if (args.jobs <= 0 && cores > 0) jobs = cores;
        threadsByRank = session->allGather(jobs);
        const std::vector<int> coresByRank = session->allGather(cores);
        hosts = session->allGather(session->host());
        if (session->rank() == 0)
            for (int r = 0; r < session->size(); ++r)
                if (coresByRank[std::size_t(r)] > 0 && threadsByRank[std::size_t(r)] > coresByRank[std::size_t(r)])
                    std::fprintf(stderr,
                                 "warning: rank %d (%s) runs %d thread(s) on the %d core(s) mpirun bound it to; "
                                 "pass --bind-to none or --map-by slot:PE=%d to mpirun\n",
                                 r, hosts[std::size_t(r)].c_str(), threadsByRank[std::size_t(r)],
                                 coresByRank[std::size_t(r)], threadsByRank[std::size_t(r)]);
        if (session->rank() != 0) {
            // A worker: no prompt, no progress line, no file; rank 0 says it all.
            mpi::serveAsWorker(experiment, jobs);
            return kExitDone;
        }
        threads = 0;
        for (int t : threadsByRank) threads += t;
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
    if (const std::optional<int> code = checkBudget(experiment, jobs, threads, outDir, args)) return stop(*code);
    std::unique_ptr<OutputLock> lock;
    try {
        lock = prepareOutDir(outDir);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return stop(kExitBadInput);
    }
    // A link, folder or device where an output belongs is refused before
    // the run, never written through.
    try {
        for (const std::string name : {experiment.outputs.resultsFile, experiment.outputs.resultsFile + ".journal",
                                       std::string("report.md")})
            refuseNonRegularOutput((fs::path(outDir) / name).string());
        for (const char* folder : {"snapshots", "trajectories"}) {
            const fs::path at = fs::path(outDir) / folder;
            if (fs::is_symlink(at) || (fs::exists(at) && !fs::is_directory(at)))
                throw std::runtime_error(at.string() + ": is a symbolic link or a file where the " + folder +
                                         " folder belongs (remove it, or choose another --out)");
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return stop(kExitBadInput);
    }
    removeLeftoversOfKilledRuns(outDir);
    // A figure-less run never loads the renderer (no GL library, no context);
    // one with figures loads it before hours of simulation, not after.
    if (experiment.outputs.wantsFigures()) {
        try {
            renderer();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "error: %s\n", e.what());
            return stop(kExitFailure);
        }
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
    std::unique_ptr<SampleJournal> journal;
    // Finished work is not thrown away without being asked to.
    if (!args.resume && !args.fresh)
        if (const std::size_t finished = SampleJournal::finishedSamples(resultsPath + ".journal"); finished > 0) {
            std::fprintf(stderr, "error: %zu finished sample(s) in %s.journal; use --resume to keep them or --fresh "
                                 "to discard them\n", finished, resultsPath.c_str());
            return stop(kExitBadInput);
        }
    try {
        journal = std::make_unique<SampleJournal>(resultsPath + ".journal", resolvedYaml(experiment), args.resume);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return stop(kExitBadInput);
    }
    if (!journal->damage().empty())
        std::fprintf(stderr, "warning: %s: %s\n", journal->path().c_str(), journal->damage().c_str());
    if (journal->restoredCount() > 0)
        std::fprintf(stderr, "resuming: %zu sample(s) already finished in %s\n", journal->restoredCount(),
                     journal->path().c_str());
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
        if (!trajectories.empty()) fs::create_directories(staging / "trajectories");
        ExperimentResult result = runExperiment(experiment, options);
        result.provenance = args.provenance;
#ifdef HOPPERLAB_WITH_MPI
        if (coordinator) {
            // Which rank computed how many samples, on how many threads.
            result.jobs = threads;
            const std::vector<int>& remote = coordinator->samplesByRank();
            int here = computed;
            for (int n : remote) here -= n;
            for (int r = 0; r < session->size(); ++r)
                std::fprintf(stderr, "rank %d (%s): %d sample(s) on %d thread(s)\n", r, hosts[std::size_t(r)].c_str(),
                             r == 0 ? here : remote[std::size_t(r)], threadsByRank[std::size_t(r)]);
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
        // One summary and one analysis serve the results file, the figures and the report.
        const StoredResults stored = storedResultsOf(experiment, result);
        const ResultsAnalysis analysis = analyzeResults(stored);
        partial = writeResultsPartial(resultsPath, experiment, result, stored, analysis);
        printSummaryTable(stdout, experiment, result);
        const std::vector<std::string> trajectoryFiles = trajectories.finish();
        std::vector<std::string> figures;
        if (experiment.outputs.wantsFigures()) {
            fs::create_directories(staging);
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
        journal->remove();  // the results file now holds every sample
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
        for (const std::string& name : figures) std::printf("figure: %s\n", (fs::path(outDir) / name).string().c_str());
        for (const std::string& name : trajectoryFiles)
            std::printf("trajectory: %s\n", (fs::path(outDir) / name).string().c_str());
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
        // A worker may still wait for an answer that will not come: end them all
        // (the journal keeps every finished sample for --resume).
        if (coordinator && !coordinator->workersReleased()) {
            std::fflush(stdout);
            std::fflush(stderr);
            session->abort(kExitFailure);
        }
#endif
        return kExitFailure;
    }
    reportLoadedLibraries();
    return kExitDone;
}

int runCommand(const RunCommandArgs& args) {
#ifdef HOPPERLAB_WITH_MPI
    // Under mpirun/srun with several ranks: MPI starts here, before any thread.
    if (mpi::launchedWithSeveralRanks()) {
        mpi::Session session;
        if (session.size() > 1) return runOnThisRank(args, &session);
        // Several copies each believing it is alone would all write the same files.
        std::fprintf(stderr,
                     "error: started as one of several tasks, but MPI sees this process alone: each copy "
                     "would run the whole experiment (under Slurm, use srun --mpi=pmix or mpirun)\n");
        return kExitBadInput;
    }
#endif
    return runOnThisRank(args, nullptr);
}

}  // namespace hopperlab
