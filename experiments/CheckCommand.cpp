#include <chrono>
#include <cstdio>

#include "Commands.h"
#include "ExperimentLoader.h"
#include "Hopper.h"
#include "Placement.h"
#include "Random.h"
#include "Sample.h"
#include "TimeStep.h"

namespace hopperlab {

int defaultJobs(int requested);

namespace {

// Particle-steps per second of point 0, measured on one simulated second of
// its first sample. The discs are still falling then, which is cheaper than
// steady flow (the default scene: about 1.6x), so the estimate is a floor.
double calibrate(const Experiment& e, double& calibrationWall) {
    const SceneDef scene = e.sceneAt(0);
    const Hopper hopper(scene.hopper);
    const double dt = resolveTimeStep(scene, e.run);
    World world = makeWorld(scene, hopper, dt, sampleSeed(e.run.seed, 0, 0));
    const long long steps = std::min<long long>(stepsFor(1.0, dt), 200000);
    const auto start = std::chrono::steady_clock::now();
    world.run(steps);
    calibrationWall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return double(steps) * scene.particles.count / calibrationWall;
}

}  // namespace

int checkCommand(const CheckCommandArgs& args) {
    Experiment e;
    try {
        e = loadExperiment(args.experimentFile);
        applyOverrides(e, {args.samples, args.duration});
    } catch (const InputError& err) {
        std::fprintf(stderr, "error: %s\n", err.what());
        return kExitBadInput;
    }
    std::printf("# %s: valid\n# resolved experiment:\n%s\n", e.sourcePath.c_str(), resolvedYaml(e).c_str());
    std::printf("%-40s %8s %7s %11s %11s %11s %9s\n", "point", "A (m)", "A/d", "t_c (s)", "dt (s)",
                "steps", "capacity");
    double particleSteps = 0.0;
    for (int k = 0; k < e.pointCount(); ++k) {
        const SceneDef s = e.sceneAt(k);
        const Hopper hopper(s.hopper);
        const double dt = resolveTimeStep(s, e.run);
        const long long steps = stepsFor(e.run.duration, dt);
        particleSteps += double(steps) * s.particles.count * e.run.samples;
        std::printf("%-40s %8.4f %7.3f %11.4g %11.4g %11lld %9d\n", e.pointLabel(k).c_str(),
                    hopper.aperture(), hopper.aperture() / s.particles.diameter, sceneCollisionTime(s),
                    dt, steps, placementCapacity(hopper, s.particles));
    }
    double calibrationWall = 0.0;
    const double rate = calibrate(e, calibrationWall);
    const int jobs = defaultJobs(args.jobs);
    const double seconds = particleSteps / rate / jobs;
    std::printf("\npoints: %d, samples per point: %d, particle-steps in all: %.3g\n", e.pointCount(),
                e.run.samples, particleSteps);
    std::printf("calibration: %.3g particle-steps/s on one thread (1 s of point 0, %.2f s wall)\n", rate,
                calibrationWall);
    std::printf("estimated cost: at least %.0f s wall on %d thread(s) (%.0f core-seconds); steady flow "
                "costs up to ~1.6x the calibration\n",
                seconds, jobs, seconds * jobs);
    return kExitDone;
}

}  // namespace hopperlab
