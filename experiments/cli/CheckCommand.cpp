#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cli/Commands.h"
#include "cli/ExperimentInput.h"
#include "cli/RunOutputs.h"
#include "execution/CostEstimate.h"
#include "experiment/ExperimentLoader.h"
#include "sim/Hopper.h"
#include "experiment/OutputNames.h"
#include "execution/DurableFile.h"
#include "sim/Placement.h"
#include "sim/TimeStep.h"
#include "results/TrajectoryCost.h"

namespace hopperlab {

namespace fs = std::filesystem;

namespace {

// What one part of the run costs: seconds of wall time, bytes of disk.
struct PartCost {
    double seconds = 0.0, bytes = 0.0;
};

// Each point's aperture, contact time, time step, steps and how many discs
// fit; returns the width of the point column, for the tables after it.
int printPoints(const Experiment& e) {
    int labelWidth = 40;
    for (int k = 0; k < e.pointCount(); ++k) labelWidth = std::max(labelWidth, int(e.pointLabel(k).size()));
    // A is the nominal aperture (to the walls' core lines), A_clear the gap
    // to their surface; they differ by the wall thickness.
    std::printf("%-*s %8s %7s %11s %11s %11s %11s %9s\n", labelWidth, "point", "A (m)", "A/d", "A_clear (m)",
                "t_c (s)", "dt (s)", "steps", "capacity");
    for (int k = 0; k < e.pointCount(); ++k) {
        const SceneDef s = e.sceneAt(k);
        const Hopper hopper(s.hopper);
        const double dt = resolveTimeStep(s, e.run);
        std::printf("%-*s %8.4f %7.3f %11.4f %11.4g %11.4g %11lld %9d\n", labelWidth, e.pointLabel(k).c_str(),
                    hopper.aperture(), hopper.aperture() / s.particles.diameter, hopper.clearAperture(),
                    sceneCollisionTime(s),
                    dt, stepsFor(e.run.duration, dt), placementCapacity(hopper, s.particles));
    }
    return labelWidth;
}

// The simulation's wall time on `workers` threads: the calibration's floor,
// or with --probes what sample 0 of a few points measured.
double estimateSimulation(const Experiment& e, const CheckCommandArgs& args, int labelWidth, int jobs, int workers) {
    const double particleSteps = totalParticleSteps(e);
    double calibrationWall = 0.0;
    const double rate = calibrateRate(e, 2.0, calibrationWall);
    const double seconds = particleSteps / rate / workers;
    std::printf("\npoints: %d, samples per point: %d, particle-steps in all: %.3g\n", e.pointCount(),
                e.run.samples, particleSteps);
    std::printf("calibration: %.3g particle-steps/s on one thread (point 0, %.2f s wall)\n", rate,
                calibrationWall);
    std::printf("estimated cost: at least %.0f s wall on %d thread(s) (%.0f core-seconds); steady flow "
                "costs up to ~1.6x the calibration\n",
                seconds, workers, seconds * workers);

    double measured = seconds;
    if (args.probes > 0) {
        std::printf("\nprobing: sample 0 of %d point(s), %g s each, on %d thread(s)...\n",
                    int(probePoints(e.pointCount(), args.probes).size()), e.run.duration, jobs);
        std::fflush(stdout);
        const ProbeEstimate p = probeCost(e, args.probes, jobs);
        const int width = labelWidth;
        std::printf("%-*s %10s %12s %10s\n", width, "probe point", "wall (s)", "ns/p-step", "Q (1/s)");
        for (const ProbeSample& s : p.probes) {
            if (!s.failure.empty())
                std::printf("%-*s failed: %s\n", width, e.pointLabel(s.point).c_str(), s.failure.c_str());
            else
                std::printf("%-*s %10.2f %12.2f %10.2f\n", width, e.pointLabel(s.point).c_str(), s.wallSeconds,
                            1e9 * s.wallSeconds / s.particleSteps, s.flowrate);
        }
        if (p.coreSeconds > 0.0) {
            measured = p.coreSeconds / workers;
            std::printf("measured cost: %.3g +- %.2g ns per particle-step (the probes' wall over their particle-steps, standard error) "
                        "-> %s +- %s on %d thread(s) (%.3g +- %.2g core-hours); the probes took %.0f s wall\n",
                        p.nsPerParticleStep, p.nsError, formatDuration(measured).c_str(),
                        formatDuration(p.coreSecondsError / workers).c_str(), workers, p.coreSeconds / 3600.0,
                        p.coreSecondsError / 3600.0, p.wallSeconds);
        } else {
            std::printf("measured cost: none, every probe failed; the calibration floor above stands\n");
        }
    }

    return measured;
}

// Figures are drawn one at a time after the simulation: their time adds
// to the wall time, their PNGs to the disk. The cost is measured with
// the real renderer on a frame like the run's (about a second).
PartCost estimateFigures(const Experiment& e) {
    const FigureCount figures = countFigures(e);
    PartCost cost;
    if (figures.files() > 0) {
        try {
            const DrawCost draw = measureDrawCost(e);
            cost.seconds = draw.seconds(figures);
            cost.bytes = draw.bytes(figures);
            std::printf("figures: %.0f frame(s) and panel(s), %.0f plot file(s), up to %d x %d px, %.3g megapixels in "
                        "all: drawing and writing them takes about %s, one at a time after the simulation, and about "
                        "%s of PNG (measured on %d x %d and %d x %d px test frames: %.3g ms per file + %.3g ns per pixel, "
                        "%.0f B per file + %.3g B per pixel)\n",
                        figures.frames, figures.plots, figures.largest.width, figures.largest.height,
                        figures.pixels / 1e6, formatDuration(cost.seconds).c_str(), formatBytes(cost.bytes).c_str(),
                        draw.small.width, draw.small.height, draw.large.width, draw.large.height,
                        1e3 * draw.secondsPerFile, 1e9 * draw.secondsPerPixel, draw.bytesPerFile, draw.bytesPerPixel);
        } catch (const std::exception& err) {
            // The renderer's own error comes again, and stops, when a run starts.
            cost.seconds = kSlowestDraw.seconds(figures);
            cost.bytes = kSlowestDraw.bytes(figures);
            std::printf("figures: %.0f file(s), %.3g megapixels; not measured (%s): at most %s and %s\n",
                        figures.files(), figures.pixels / 1e6, err.what(), formatDuration(cost.seconds).c_str(),
                        formatBytes(cost.bytes).c_str());
        }
    }
    return cost;
}

// Trajectories are written by the sample threads while they run; their
// writing is measured with the real writer (milliseconds).
PartCost estimateTrajectories(const Experiment& e) {
    const TrajectoryCount trajectories = countTrajectories(e);
    PartCost cost;
    if (trajectories.files > 0) {
        const std::string format = trajectoryFormatName(e.outputs.trajectory->format);
        try {
            const TrajectoryCost measured = measureTrajectoryCost(e);
            cost.seconds = measured.seconds(trajectories);
            cost.bytes = measured.bytes(trajectories);
            std::printf("trajectories: %.0f %s file(s), %.0f frame(s), %.3g disc-frames: writing them takes about %s "
                        "during the simulation and about %s of disk (measured with the writer: %.3g ns and %.1f B per "
                        "disc-frame, %.3g ms and %.0f B per file)\n",
                        trajectories.files, format.c_str(), trajectories.frames, trajectories.discFrames,
                        formatDuration(cost.seconds).c_str(), formatBytes(cost.bytes).c_str(),
                        1e9 * measured.secondsPerDiscFrame, measured.bytesPerDiscFrame, 1e3 * measured.secondsPerFile,
                        measured.bytesPerFile);
        } catch (const std::exception& err) {
            cost.seconds = kSlowestTrajectory.seconds(trajectories);
            cost.bytes = kSlowestTrajectory.bytes(trajectories);
            std::printf("trajectories: %.0f %s file(s), %.3g disc-frames; not measured (%s): at most %s and %s\n",
                        trajectories.files, format.c_str(), trajectories.discFrames, err.what(),
                        formatDuration(cost.seconds).c_str(), formatBytes(cost.bytes).c_str());
        }
    }
    return cost;
}

// Why `hopperlab run` would refuse to write into `outDir`, or "": the
// folder (or the nearest one above it that exists, where the run would
// create it) is not writable by this user, or an output is in the way
// (RunOutputs.h). Nothing is created or written to find out.
std::string outputRefusal(const std::string& experimentFile, const std::string& outDir, const Experiment& e) {
    fs::path existing = fs::absolute(outDir);
    std::error_code ec;
    while (!fs::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path())
        existing = existing.parent_path();
    if (fs::exists(existing, ec) && !fs::is_directory(existing, ec))
        return outDir + ": --out: cannot create the output folder: " + existing.string() + " is a file, not a folder";
    if (::access(existing.c_str(), W_OK | X_OK) != 0)
        return outDir + ": --out: the output folder is not writable" +
               (existing == fs::absolute(outDir) ? std::string() : " (" + existing.string() + " is not, where it would be created)");
    try {
        runOutputPlan(experimentFile, outDir, e).check();
    } catch (const std::exception& err) {
        return err.what();
    }
    return "";
}

}  // namespace

int checkCommand(const CheckCommandArgs& args) {
    Experiment e;
    double budget = 0.0;
    try {
        e = loadExperimentArgument(args.experimentFile);
        applyOverrides(e, args.overrides);
        validateOutputNames(e);
        budget = budgetHours(args.budgetHours);
    } catch (const InputError& err) {
        std::fprintf(stderr, "error: %s\n", err.what());
        return kExitBadInput;
    }
    std::printf("# %s: valid\n# resolved experiment:\n%s\n", e.sourcePath.c_str(), resolvedYaml(e).c_str());
    const int labelWidth = printPoints(e);
    const int jobs = defaultJobs(args.jobs);
    const int workers = concurrentTasks(e, jobs);
    const double measured = estimateSimulation(e, args, labelWidth, jobs, workers);
    const PartCost figures = estimateFigures(e);
    const PartCost trajectories = estimateTrajectories(e);
    const std::string outDir = args.outDir.empty() ? "out/" + e.name : args.outDir;
    const double diskNeeded = resultsBytes(e) + figures.bytes + trajectories.bytes;
    const double diskFree = freeDiskBytes(outDir);
    std::printf("estimated disk: about %s (results and journal %s, figures %s, trajectories %s); free at %s: %s\n",
                formatBytes(diskNeeded).c_str(), formatBytes(resultsBytes(e)).c_str(), formatBytes(figures.bytes).c_str(),
                formatBytes(trajectories.bytes).c_str(), outDir.c_str(),
                diskFree > 0.0 ? formatBytes(diskFree).c_str() : "unknown");

    const MemoryEstimate m = estimateMemory(e, jobs);
    const double available = availableMemoryBytes();
    std::printf("estimated memory: about %s: discs and neighbour lists %s (%d sample(s) at once), band "
                "snapshots %s ([P, S, K] = [%d, %d, %d]), %.0f captured frame(s) %s, drawing %s; "
                "available: %s\n",
                formatBytes(m.total()).c_str(), formatBytes(m.particleBytes).c_str(), m.liveSamples,
                formatBytes(m.bandBytes).c_str(), e.pointCount(), e.run.samples, e.run.band.snapshots,
                m.frameCount, formatBytes(m.frameBytes).c_str(), formatBytes(m.imageBytes).c_str(),
                available > 0.0 ? formatBytes(available).c_str() : "unknown");
    const bool overTime = measured + figures.seconds + trajectories.seconds > budget * 3600.0;
    const bool overMemory = available > 0.0 && m.total() > available;
    const bool overDisk = diskFree > 0.0 && diskNeeded > diskFree;
    std::string exceeded;
    for (const auto& [over, what] : {std::pair{overTime, "time"}, std::pair{overMemory, "memory"},
                                     std::pair{overDisk, "disk"}})
        if (over) exceeded += std::string(exceeded.empty() ? "" : ", ") + what;
    // What the run would refuse in its output folder, it is told here:
    // "will start" is said only of a run that will.
    const std::string refusal = outputRefusal(args.experimentFile, outDir, e);
    std::printf("budget: %g h (--budget, HOPPERLAB_BUDGET_HOURS), simulation and figures %s: %s\n", budget,
                formatDuration(measured + figures.seconds + trajectories.seconds).c_str(),
                !refusal.empty()   ? "'hopperlab run' will not start it (its output folder, below)"
                : exceeded.empty() ? "within; 'hopperlab run' will start it"
                                   : ("exceeded (" + exceeded + "); 'hopperlab run' needs --yes to start it").c_str());
    if (!refusal.empty()) {
        std::fprintf(stderr, "error: %s\n", refusal.c_str());
        return kExitBadInput;
    }
    return kExitDone;
}

}  // namespace hopperlab
