#include "cli/CommandSkeleton.h"

#include <sched.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <thread>

#include "execution/CostEstimate.h"
#include "execution/DurableFile.h"
#include "figures/Figures.h"
#include "results/TrajectoryCost.h"
#ifdef HOPPERLAB_WITH_MPI
#include "execution/MpiRunner.h"
#endif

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

int runCommandBody(const std::function<int()>& body) {
    try {
        return body();
    } catch (const InputError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return kExitFailure;
    }
}

std::unique_ptr<OutputLock> prepareOutputFolder(const std::string& dir, const std::string& command) {
    try {
        createFolder(dir);
    } catch (const std::exception& e) {
        throw InputError(dir, {}, "--out", "cannot create the output folder: " + withoutPath(e.what(), dir));
    }
    // Said as such, not as the lock file's "Permission denied".
    if (::access(dir.c_str(), W_OK | X_OK) != 0) throw InputError(dir, {}, "--out", "the output folder is not writable");
    auto lock = std::make_unique<OutputLock>(dir, command);
    const std::string probe = (fs::path(dir) / (".hopperlab-write-test-" + std::to_string(::getpid()))).string();
    ::unlink(probe.c_str());  // a link or file left under this pid's name, never followed
    try {
        ::close(createNewFile(probe));
    } catch (const std::exception&) {
        throw InputError(dir, {}, "--out", "the output folder is not writable");
    }
    ::unlink(probe.c_str());
    return lock;
}

std::unique_ptr<OutputLock> prepareOutputFolder(const std::string& dir, const std::string& command,
                                                const OutputPlan& plan) {
    plan.check();
    std::unique_ptr<OutputLock> lock = prepareOutputFolder(dir, command);
    plan.check();
    return lock;
}

std::unique_ptr<SampleJournal> openSampleJournal(const std::string& path, const std::string& header, bool resume,
                                                 bool fresh) {
    if (!resume && !fresh)
        if (const std::size_t finished = SampleJournal::finishedSamples(path); finished > 0) {
            std::fprintf(stderr, "error: %zu finished sample(s) in %s; use --resume to keep them or --fresh "
                                 "to discard them\n", finished, path.c_str());
            return nullptr;
        }
    std::unique_ptr<SampleJournal> journal;
    try {
        journal = std::make_unique<SampleJournal>(path, header, resume);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return nullptr;
    }
    if (!journal->damage().empty())
        std::fprintf(stderr, "warning: %s: %s\n", journal->path().c_str(), journal->damage().c_str());
    if (journal->restoredCount() > 0)
        std::fprintf(stderr, "resuming: %zu sample(s) already finished in %s\n", journal->restoredCount(),
                     journal->path().c_str());
    return journal;
}

std::string rendererProblem() {
    try {
        renderer();
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

namespace {

std::string wholeNumber(double n) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f", n);
    return text;
}

}  // namespace

// `jobs` threads here hold the discs in memory; `threads` in all (every MPI
// rank's) share the work. Figures are drawn here, one at a time, after the
// simulation.
std::optional<int> checkBudget(const Experiment& e, int jobs, int threads, const std::string& outDir,
                               const BudgetGate& gate) {
    if (gate.yes) return std::nullopt;
    double budget = 0.0;
    try {
        budget = budgetHours(gate.hours);
    } catch (const InputError& err) {
        std::fprintf(stderr, "error: %s\n", err.what());
        return kExitBadInput;
    }
    std::vector<std::string> problems;
    std::string howToLower = gate.howToLower;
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
            problems.push_back(what + ", more than the budget of " + formatDuration(budget * 3600.0) + " (" +
                               gate.hoursFlag + ", HOPPERLAB_BUDGET_HOURS)");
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
    std::string what = gate.subject;
    for (std::size_t k = 0; k < problems.size(); ++k) what += (k ? ", and " : " ") + problems[k];
    if (askToStartAnyway(what, howToLower + " ('hopperlab check' shows the estimates)")) return std::nullopt;
    return kExitBadInput;
}

int withMpiRanks(const std::function<int(mpi::Session*)>& body) {
#ifdef HOPPERLAB_WITH_MPI
    if (mpi::launchedWithSeveralRanks()) {
        mpi::Session session;
        if (session.size() > 1) return body(&session);
        std::fprintf(stderr,
                     "error: started as one of several tasks, but MPI sees this process alone: each copy "
                     "would run the whole experiment (under Slurm, use srun --mpi=pmix or mpirun)\n");
        return kExitBadInput;
    }
#endif
    return body(nullptr);
}

#ifdef HOPPERLAB_WITH_MPI
// The cores this process may run on (mpirun binds each rank to some), or 0.
static int allowedCores() {
    cpu_set_t set;
    CPU_ZERO(&set);
    return sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 0;
}
#endif

#ifdef HOPPERLAB_WITH_MPI
std::optional<int> joinRanks(mpi::Session& session, const std::string& loadError, int requestedJobs, int& jobs,
                             RankTeam& team) {
    // Every rank reads the same file, so bad input usually fails on all
    // of them alike; either way all of them stop (none is left waiting),
    // and the error is printed once: by rank 0, or by the rank that
    // alone could not read it (e.g. a file missing on its node).
    const std::vector<int> failed = session.allGather(loadError.empty() ? 0 : 1);
    bool anyFailed = false;
    for (int f : failed) anyFailed = anyFailed || f;
    if (anyFailed) {
        if (session.rank() == 0 && !loadError.empty())
            std::fprintf(stderr, "error: %s\n", loadError.c_str());
        else if (!loadError.empty() && !failed[0])
            std::fprintf(stderr, "error: rank %d (%s): %s\n", session.rank(), session.host().c_str(),
                         loadError.c_str());
        return kExitBadInput;
    }
    // --jobs is per rank; by default, the cores mpirun bound this rank to.
    const int cores = allowedCores();
    if (requestedJobs <= 0 && cores > 0) jobs = cores;
    team.threadsByRank = session.allGather(jobs);
    const std::vector<int> coresByRank = session.allGather(cores);
    team.hosts = session.allGather(session.host());
    if (session.rank() == 0)
        for (int r = 0; r < session.size(); ++r)
            if (coresByRank[std::size_t(r)] > 0 && team.threadsByRank[std::size_t(r)] > coresByRank[std::size_t(r)])
                std::fprintf(stderr,
                             "warning: rank %d (%s) runs %d thread(s) on the %d core(s) mpirun bound it to; "
                             "pass --bind-to none or --map-by slot:PE=%d to mpirun\n",
                             r, team.hosts[std::size_t(r)].c_str(), team.threadsByRank[std::size_t(r)],
                             coresByRank[std::size_t(r)], team.threadsByRank[std::size_t(r)]);
    team.threads = 0;
    for (int t : team.threadsByRank) team.threads += t;
    return std::nullopt;
}
#endif

void endRanksAfterFailure(mpi::Session* session, const mpi::Coordinator* coordinator) {
#ifdef HOPPERLAB_WITH_MPI
    if (!session || !coordinator || coordinator->workersReleased()) return;
    std::fflush(stdout);
    std::fflush(stderr);
    session->abort(kExitFailure);
#else
    (void)session;
    (void)coordinator;
#endif
}

void printSamplesByRank(const RankTeam& team, int computed, const std::vector<int>& remote) {
    auto remoteOf = [&](std::size_t r) { return r < remote.size() ? remote[r] : 0; };
    int here = computed;
    for (int n : remote) here -= n;
    for (std::size_t r = 0; r < team.hosts.size(); ++r)
        std::fprintf(stderr, "rank %zu (%s): %d sample(s) on %d thread(s)\n", r, team.hosts[r].c_str(),
                     r == 0 ? here : remoteOf(r), team.threadsByRank[r]);
}

}  // namespace hopperlab
