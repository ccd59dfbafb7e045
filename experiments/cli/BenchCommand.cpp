#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cli/Commands.h"
#include "sim/Hopper.h"
#include "sim/Random.h"
#include "sim/Sample.h"
#include "sim/TimeStep.h"

namespace hopperlab {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

// The force stage alone on one frozen state of the default scene (t = 10 s,
// flowing), with the scene's options switched off one at a time: the same
// discs in the same places, so the difference is the work each option costs.
void benchForceStage() {
    const SceneDef scene;
    const Hopper hopper(scene.hopper);
    const double dt = resolveTimeStep(scene, RunDef{});
    World flowing = makeWorld(scene, hopper, dt, sampleSeed(1, 0, 0));
    flowing.run(stepsFor(10.0, dt));
    struct Variant {
        const char* name;
        bool obstacle, friction;
    };
    std::printf("\nforce stage on one state of the default scene at t = 10 s (%d discs), one thread:\n",
                flowing.particles().size());
    std::printf("%-28s %12s\n", "variant", "ns per disc");
    const std::vector<Variant> variants = {{"default", true, true},
                                           {"without the obstacle", false, true},
                                           {"without friction", true, false}};
    std::vector<World> worlds;
    for (const Variant& v : variants) {
        WorldDef def = flowing.def();
        if (!v.friction) def.contact.friction = 0.0;
        Boundary boundary = flowing.boundary();
        if (!v.obstacle) boundary.obstacle.reset();
        worlds.emplace_back(def, boundary, flowing.particles());
    }
    // Interleaved rounds, best of five: other load on the machine shows up
    // as slow rounds, not as a difference between variants.
    std::vector<double> best(variants.size(), INFINITY);
    for (int round = 0; round < 5; ++round)
        for (std::size_t k = 0; k < variants.size(); ++k) {
            const int repeats = 4000;
            const auto start = std::chrono::steady_clock::now();
            for (int r = 0; r < repeats; ++r) worlds[k].evaluateForces();
            best[k] = std::min(best[k], secondsSince(start) * 1e9 / repeats / worlds[k].particles().size());
        }
    for (std::size_t k = 0; k < variants.size(); ++k) std::printf("%-28s %12.2f\n", variants[k].name, best[k]);
}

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
    benchForceStage();
    return kExitDone;
}

}  // namespace hopperlab
