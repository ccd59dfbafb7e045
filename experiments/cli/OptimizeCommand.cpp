#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "cli/Commands.h"
#include "cli/ExperimentInput.h"
#include "execution/DurableFile.h"
#include "execution/MpiRunner.h"
#include "execution/OutputPlan.h"
#include "execution/Runner.h"
#include "execution/SampleJournal.h"
#include "experiment/ExperimentLoader.h"
#include "experiment/ObstacleFit.h"
#include "experiment/SceneParameters.h"
#include "figures/OptimizeFigures.h"
#include "results/OptimizeFile.h"
#include "results/OptimizeStudy.h"
#include "results/RunIdentity.h"
#include "sim/Hopper.h"
#include "studies/Optimize.h"
#include "studies/OptimizeRounds.h"
#include "results/NumberText.h"

// `hopperlab optimize FILE.yaml`: the obstacle diameter (or height) with the
// highest flowrate for the file's hopper, within a budget of samples, and
// whether it beats no obstacle (Optimize.h has the search). Each round of
// the search runs on the common runner (Runner.h) as one experiment, so it
// has run's journal (--resume), MPI ranks and progress line. Writes
// optimize.h5, optimize.md and the flowrate plot.
namespace hopperlab {

namespace fs = std::filesystem;

namespace {

std::string exact(double v) { return numberText(v, "%.10g"); }  // for a command that repeats the search

std::pair<double, double> parseRange(const std::string& text) {
    const auto colon = text.find(':');
    double lo = NAN, hi = NAN;
    if (colon != std::string::npos) {
        try {
            std::size_t used = 0;
            lo = std::stod(text.substr(0, colon), &used);
            if (used != colon) lo = NAN;
            const std::string rest = text.substr(colon + 1);
            hi = std::stod(rest, &used);
            if (used != rest.size()) hi = NAN;
        } catch (const std::exception&) {
            lo = hi = NAN;
        }
    }
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi) || !(lo > 0.0))
        throw InputError("command line", {}, "--range",
                         "expected LO:HI with 0 < LO < HI in metres, e.g. 1:3; got '" + text + "'");
    return {lo, hi};
}

// The search's scene, range and settings from the file and the flags, as
// every rank reads them; `speak`: notes on stderr (rank 0 only). Throws
// InputError.
void prepareSearch(const OptimizeCommandArgs& args, OptimizeStudy& st, bool speak) {
    st.over = args.over;
    Experiment& e = st.experiment;
    e = loadExperimentArgument(args.experimentFile);
    applyOverrides(e, {std::nullopt, args.duration});
    if (args.angle) {
        const std::string expected = checkValue(ValueRule::Angle, *args.angle);
        if (!expected.empty())
            throw InputError("command line", {}, "--angle", "expected " + expected + " (degrees from the vertical)");
        e.scene.hopper.angleDeg = *args.angle;
    }
    if (st.over != "diameter" && st.over != "height")
        throw InputError("command line", {}, "--over", "expected diameter or height, got '" + st.over + "'");
    const std::string path = "obstacle." + st.over;
    st.parameter = findSceneParameter(path);
    // One scene: sweeps over the obstacle (and over the angle, with
    // --angle) are the search's business; any other axis is refused.
    for (std::size_t a = 0; a < e.sweep.size(); ++a) {
        const SweepAxis& axis = e.sweep[a];
        std::vector<std::string> swept;
        for (const SweepAxis& m : axis.members) swept.push_back(m.parameter);
        if (axis.members.empty()) swept.push_back(axis.parameter);
        std::string names;
        for (const std::string& p : swept) {
            names += (names.empty() ? "" : ", ") + p;
            if (p.rfind("obstacle.", 0) == 0 || (p == "hopper.angle" && args.angle)) continue;
            throw InputError(e.sourcePath, axis.mark, "sweep[" + std::to_string(a) + "] (" + p + ")",
                             "optimize searches one scene: remove this axis and set the value under scene:" +
                                 std::string(p == "hopper.angle" ? " (or pass --angle)" : ""));
        }
        if (speak)
            std::fprintf(stderr, "note: ignoring the file's sweep over %s: optimize chooses its own points\n",
                         names.c_str());
    }
    e.sweep.clear();
    e.outputs = OutputsDef{};
    e.accuracy.reset();
    if (!e.scene.hopper.obstacle) {
        e.scene.hopper.obstacle = ObstacleDef{};
        if (speak)
            std::fprintf(stderr, "note: the file has no obstacle; the %s stays at the default %s\n",
                         st.over == "diameter" ? "height" : "diameter", st.fixedCaption().c_str());
    }
    // The range, narrowed to obstacles that fit the hopper.
    const std::pair<double, double> asked =
        args.range.empty() ? (st.over == "diameter" ? std::make_pair(1.0, 3.0) : std::make_pair(1.5, 6.0))
                           : parseRange(args.range);
    const auto fits = fittingRange(e.scene, *st.parameter, asked.first, asked.second);
    if (!fits) {
        std::string why;
        obstacleFits(e.scene, *st.parameter, 0.5 * (asked.first + asked.second), &why);
        throw InputError("command line", {}, "--range",
                         "no obstacle with " + st.symbol() + " in [" + shortNumber(asked.first) + ", " +
                             shortNumber(asked.second) + "] m fits this hopper (" + st.fixedCaption() + ": the obstacle " +
                             why + ")");
    }
    st.settings.lo = fits->first;
    st.settings.hi = fits->second;
    if (fits->first != asked.first || fits->second != asked.second) {
        std::string reasons;
        for (const double out : {asked.first, asked.second}) {
            std::string why;
            if (obstacleFits(e.scene, *st.parameter, out, &why)) continue;
            reasons += (reasons.empty() ? "at " : "; at ") + st.symbol() + " = " + shortNumber(out) + " m the obstacle " + why;
        }
        if (speak)
            std::fprintf(stderr, "note: range %s:%s narrowed to %s:%s m (%s)\n", shortNumber(asked.first).c_str(),
                         shortNumber(asked.second).c_str(), shortNumber(st.settings.lo).c_str(), shortNumber(st.settings.hi).c_str(),
                         reasons.c_str());
    }
    // Every other check of the loader at both ends and without obstacle.
    for (const SweepValue v : {SweepValue(st.settings.lo), SweepValue(st.settings.hi), SweepValue()}) {
        Experiment one = e;
        one.scene = st.sceneAt(v);
        try {
            validatePoints(one);
        } catch (const InputError& err) {
            throw InputError("command line", {}, "--range",
                             (v ? "at " + st.symbol() + " = " + shortNumber(*v) + " m: " : std::string("without obstacle: ")) +
                                 err.what());
        }
    }
    st.settings.budget = args.budget;
    st.settings.samplesPerPoint = args.samplesPerPoint;
    st.settings.bootstrapSeed = e.run.seed;
    try {
        planOptimize(st.settings);
    } catch (const std::invalid_argument& err) {
        throw InputError("command line", {}, "--budget", err.what());
    }
    st.provenance = args.provenance;
    // What decides the numbers (not --jobs, --out or --quiet).
    st.commandLine = "hopperlab optimize " + e.sourcePath + " --over " + st.over + " --range " +
                     exact(st.settings.lo) + ":" + exact(st.settings.hi) + " --budget " +
                     std::to_string(st.settings.budget) + " --samples-per-point " +
                     std::to_string(st.settings.samplesPerPoint) + " --duration " + exact(e.run.duration) +
                     (args.angle ? " --angle " + exact(*args.angle) : std::string());
}

}  // namespace

// The search on this rank. With `session` (MPI, several ranks) every rank
// prepares the same search; rank 0 runs it, sharing each round's samples
// with the other ranks (MpiRunner.h), and alone prints and writes.
static int optimizeOnThisRank(const OptimizeCommandArgs& args, mpi::Session* session) {
    OptimizeStudy st;
    const bool rankZero = !session || session->rank() == 0;
    std::string loadError;
    try {
        prepareSearch(args, st, rankZero);
    } catch (const InputError& err) {
        loadError = err.what();
    }
    int jobs = defaultJobs(args.jobs), threads = jobs;
    // Rank 0 tells the workers each round, then "" for the end of the search.
    std::function<void()> endRounds = [] {};
#ifdef HOPPERLAB_WITH_MPI
    std::unique_ptr<mpi::Coordinator> coordinator;
    RankTeam team;
    std::vector<int> remoteSamples;  // by rank, over every round
    if (session) {
        if (const std::optional<int> code = joinRanks(*session, loadError, args.jobs, jobs, team)) return *code;
        if (session->rank() != 0) {
            // A worker serves round after round until told the search is over.
            for (std::string round;;) {
                session->broadcast(round);
                if (round.empty()) return kExitDone;
                mpi::serveAsWorker(roundFromDescription(st, round), jobs);
            }
        }
        threads = team.threads;
        endRounds = [session, ended = false]() mutable {
            if (ended) return;
            ended = true;
            std::string end;
            session->broadcast(end);
        };
    }
#endif
    if (!loadError.empty()) {
        std::fprintf(stderr, "error: %s\n", loadError.c_str());
        return kExitBadInput;
    }
    st.jobs = threads;
    // Every way out of rank 0 releases the workers.
    struct AtExit {
        std::function<void()>& f;
        ~AtExit() { f(); }
    } releaseWorkers{endRounds};
    const Experiment& e = st.experiment;
    const std::string outDir = args.outDir.empty() ? "out/" + e.name + "/optimize-" + st.over : args.outDir;
    BudgetGate gate;
    gate.subject = "this search";
    gate.hoursFlag = "--max-hours";
    gate.hours = args.maxHours;
    gate.yes = args.yes;
    gate.howToLower = "lower --budget or --duration";
    // The search's whole budget of samples, at mid-range.
    Experiment proxy = e;
    proxy.scene = st.sceneAt(0.5 * (st.settings.lo + st.settings.hi));
    proxy.run.samples = st.settings.budget;
    if (const std::optional<int> stop = checkBudget(proxy, jobs, threads, outDir, gate)) return *stop;
    // The folder is this search's before anything is written there; the
    // lock is held to the end.
    std::unique_ptr<OutputLock> lock;
    const std::string h5 = (fs::path(outDir) / "optimize.h5").string();
    const std::string md = (fs::path(outDir) / "optimize.md").string();
    try {
        // Every file it writes, checked before and under the lock: no link,
        // folder or device where a file belongs, no input, and no record of
        // another run or search.
        OutputPlan plan("--out");
        plan.input(args.experimentFile);
        const std::string parameter = st.parameter->path;
        plan.file(h5, [&](const std::string& path) { return searchOfAnotherExperiment(path, e, parameter); });
        const std::string header = journalHeader(st);
        plan.file(h5 + ".journal", [&](const std::string& path) {
            return SampleJournal::ofAnotherExperiment(path, header)
                       ? std::string("it keeps the finished samples of another search, which neither --resume nor "
                                     "--fresh may take over; choose another --out, or remove it yourself")
                       : std::string();
        });
        plan.file(md);
        plan.file((fs::path(outDir) / optimizePlotName(st)).string());
        lock = prepareOutputFolder(outDir, "optimize", plan);
    } catch (const std::exception& err) {
        std::fprintf(stderr, "error: %s\n", err.what());
        return kExitBadInput;
    }
    return runCommandBody([&] {
        // A build or machine without the renderer still gets the numbers.
        const std::string noRenderer = rendererProblem();
        const bool withPlot = noRenderer.empty();
        if (!withPlot) std::fprintf(stderr, "note: no plot (the renderer is not available: %s)\n", noRenderer.c_str());

        // Every finished sample goes to the journal at once, so a killed
        // search loses only the samples in flight; --resume replays the
        // search and takes them back instead of simulating them again.
        const std::unique_ptr<SampleJournal> journal =
            openSampleJournal(h5 + ".journal", journalHeader(st), args.resume, args.fresh);
        if (!journal) return kExitBadInput;

        const OptimizePlan plan = planOptimize(st.settings);
        const std::string where = session ? std::to_string(session->size()) + " MPI rank(s), " +
                                                std::to_string(threads) + " thread(s) in all"
                                          : std::to_string(threads) + " thread(s)";
        if (!args.quiet)
            std::fprintf(stderr,
                         "%s: optimizing %s over [%s, %s] m at θ = %s°, %s: a budget of %d samples of %g s, %d per "
                         "new point, a grid of %d points, then zooming to %s m, on %s\n",
                         e.name.c_str(), st.parameter->path, shortNumber(st.settings.lo).c_str(), shortNumber(st.settings.hi).c_str(),
                         shortNumber(e.scene.hopper.angleDeg).c_str(), st.fixedCaption().c_str(), st.settings.budget,
                         e.run.duration, st.settings.samplesPerPoint, plan.gridPoints, shortNumber(plan.resolution).c_str(),
                         where.c_str());
        const auto start = std::chrono::steady_clock::now();
        RoundRunner evaluate(st, *journal, jobs, !args.quiet);
#ifdef HOPPERLAB_WITH_MPI
        auto countRemoteSamples = [&] {
            if (!coordinator) return;
            remoteSamples.resize(std::size_t(session->size()), 0);
            for (std::size_t r = 0; r < remoteSamples.size(); ++r) remoteSamples[r] += coordinator->samplesByRank()[r];
            coordinator.reset();
        };
        if (session)
            evaluate.coordinate = [&](const Experiment& round, const std::string& description) -> RemoteWorkers* {
                std::string text = description;
                session->broadcast(text);
                countRemoteSamples();
                coordinator = std::make_unique<mpi::Coordinator>(*session, round);
                return coordinator.get();
            };
#endif
        OptimizeResult result;
        try {
            // Every point the search asks for was checked to fit (fittingRange).
            const Evaluator checked = [&](const std::vector<EvaluationRequest>& requests) {
                for (const EvaluationRequest& q : requests) {
                    std::string why;
                    if (q.value && !obstacleFits(e.scene, *st.parameter, *q.value, &why))
                        throw std::runtime_error("internal: the obstacle at " + shortNumber(*q.value) + " m " + why);
                }
                return evaluate(requests);
            };
            result = optimize(st.settings, checked, OptimizeRoundLines(st, args.quiet));
        } catch (const std::exception& err) {
            std::fprintf(stderr, "\nerror: %s\n", err.what());
#ifdef HOPPERLAB_WITH_MPI
            endRanksAfterFailure(session, coordinator.get());
#endif
            return kExitFailure;
        }
        endRounds();
#ifdef HOPPERLAB_WITH_MPI
        if (session) {
            // Which rank computed how many samples, on how many threads.
            countRemoteSamples();
            printSamplesByRank(team, evaluate.computed(), remoteSamples);
        }
#endif
        st.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        printOptimizeSummary(stdout, st, result);
        writeOptimizeFile(h5, st, result);
        journal->remove();  // optimize.h5 now holds every sample
        std::printf("results: %s\n", h5.c_str());
        if (withPlot) writeOptimizePlot(outDir, st, result);
        writeOptimizeReport(md, st, result, withPlot);
        std::printf("report: %s\n", md.c_str());
        if (withPlot) std::printf("figure: %s\n", (fs::path(outDir) / optimizePlotName(st)).string().c_str());
        return kExitDone;
    });
}

int optimizeCommand(const OptimizeCommandArgs& args) {
    return withMpiRanks([&](mpi::Session* session) { return optimizeOnThisRank(args, session); });
}

}  // namespace hopperlab
