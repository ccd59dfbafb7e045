#include <chrono>
#include <algorithm>
#include <cstdio>
#include <vector>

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

struct BenchScene {
    const char* name;
    SceneDef scene;
};

std::vector<BenchScene> benchScenes() {
    SceneDef noObstacle, frictionless;
    noObstacle.hopper.obstacle.reset();
    frictionless.contact.friction = 0.0;
    return {{"default", SceneDef{}}, {"no obstacle", noObstacle}, {"frictionless", frictionless}};
}

// One sample of each scene on one thread: the throughput in steady flow
// (after the 5 s warm-up, when the heap has formed) and the sample's wall
// time. The obstacle-free and frictionless scenes skip the obstacle loop and
// the tangential history, so they must come out cheaper.
int benchCommand(const BenchCommandArgs& args) {
    RunDef run;
    run.duration = args.duration;
    std::printf("one sample of %g s per scene, one thread (theta 30 deg, N 414, D 2 m, H 3 m unless said)\n",
                run.duration);
    std::printf("%-14s %10s %14s %14s %14s %10s\n", "scene", "dt (s)", "warm-up (1/s)", "flow (1/s)",
                "sample (1/s)", "wall (s)");
    for (const BenchScene& b : benchScenes()) {
        const Hopper hopper(b.scene.hopper);
        const double dt = resolveTimeStep(b.scene, run);
        World world = makeWorld(b.scene, hopper, dt, sampleSeed(run.seed, 0, 0));
        const long long warmupSteps = stepsFor(std::min(run.warmup, run.duration), dt);
        const long long totalSteps = stepsFor(run.duration, dt);
        const double n = b.scene.particles.count;
        const auto start = std::chrono::steady_clock::now();
        world.run(warmupSteps);
        const double warmupWall = secondsSince(start);
        const auto flowStart = std::chrono::steady_clock::now();
        world.run(totalSteps - warmupSteps);
        const double flowWall = secondsSince(flowStart), total = secondsSince(start);
        std::printf("%-14s %10.4g %14.3g %14.3g %14.3g %10.2f\n", b.name, dt, warmupSteps * n / warmupWall,
                    (totalSteps - warmupSteps) * n / flowWall, totalSteps * n / total, total);
        std::fflush(stdout);
    }
    std::printf("(columns: particle-steps per second in the warm-up, in steady flow and over the whole sample)\n");
    return kExitDone;
}

}  // namespace hopperlab
