#include <chrono>
#include <cstdio>

#include "Commands.h"
#include "Hopper.h"
#include "Random.h"
#include "Sample.h"
#include "TimeStep.h"

namespace hopperlab {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

// One default sample on one thread: the throughput in steady flow (after the
// 5 s warm-up, when the heap has formed) and the wall time of the sample.
int benchCommand(const BenchCommandArgs& args) {
    const SceneDef scene;  // the published defaults: theta 30, D 2, H 3, N 414
    RunDef run;
    run.duration = args.duration;
    const Hopper hopper(scene.hopper);
    const double dt = resolveTimeStep(scene, run);
    World world = makeWorld(scene, hopper, dt, sampleSeed(run.seed, 0, 0));
    const long long warmupSteps = stepsFor(std::min(run.warmup, run.duration), dt);
    const long long totalSteps = stepsFor(run.duration, dt);
    const int n = scene.particles.count;

    const auto start = std::chrono::steady_clock::now();
    world.run(warmupSteps);
    const double warmupWall = secondsSince(start);
    const auto flowStart = std::chrono::steady_clock::now();
    world.run(totalSteps - warmupSteps);
    const double flowWall = secondsSince(flowStart);
    const double total = secondsSince(start);

    std::printf("default scene (theta 30 deg, D 2 m, H 3 m, N %d), dt = %.4g s, one thread\n", n, dt);
    std::printf("warm-up  %6.1f s simulated: %8.2f s wall, %.3g particle-steps/s\n", run.warmup, warmupWall,
                double(warmupSteps) * n / warmupWall);
    std::printf("flow     %6.1f s simulated: %8.2f s wall, %.3g particle-steps/s\n",
                run.duration - run.warmup, flowWall, double(totalSteps - warmupSteps) * n / flowWall);
    std::printf("sample   %6.1f s simulated: %8.2f s wall, %.3g particle-steps/s, %lld steps, %lld neighbour rebuilds\n",
                run.duration, total, double(totalSteps) * n / total, totalSteps, world.neighbors().rebuilds());
    return kExitDone;
}

}  // namespace hopperlab
