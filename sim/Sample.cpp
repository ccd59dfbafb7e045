#include "Sample.h"

#include <algorithm>
#include <chrono>

#include "Guards.h"
#include "Placement.h"
#include "Probes.h"
#include "TimeStep.h"

namespace hopperlab {

namespace {
// Guards look at the state this often: a blow-up grows over many steps, and
// checking every step would cost ~10% of a step.
constexpr long long kGuardInterval = 100;
constexpr long long kProgressInterval = 4096;
}  // namespace

World makeWorld(const SceneDef& scene, const Hopper& hopper, double dt, std::uint64_t seed,
                Integrator integrator) {
    WorldDef def;
    def.boxWidth = scene.hopper.boxWidth;
    def.periodY = scene.hopper.boxHeight;
    def.gravityY = -scene.gravity;
    def.contact = scene.contact;
    def.dt = dt;
    def.refill = scene.refill;
    def.integrator = integrator;
    return World(def, hopper.boundary(), placeParticles(hopper, scene.particles, seed));
}

SampleResult runSample(const SceneDef& scene, const RunDef& run, std::uint64_t seed,
                       const SampleHooks& hooks) {
    const auto start = std::chrono::steady_clock::now();
    const Hopper hopper(scene.hopper);
    SampleResult result;
    result.dt = resolveTimeStep(scene, run);
    World world = makeWorld(scene, hopper, result.dt, seed, run.integrator);

    const long long totalSteps = stepsFor(run.duration, result.dt);
    const long long warmupSteps = stepsFor(run.warmup, result.dt);
    const std::vector<long long> bandSteps = bandSnapshotSteps(run, result.dt);
    // Each frame hook's steps in order, and the next one due.
    std::vector<std::vector<long long>> frameSteps;
    for (const FrameHook& hook : hooks.frames) {
        std::vector<long long>& steps = frameSteps.emplace_back();
        for (double t : hook.times) steps.push_back(stepsFor(t, result.dt));
        std::sort(steps.begin(), steps.end());
    }
    std::vector<std::size_t> nextFrame(hooks.frames.size(), 0);

    std::size_t nextBand = 0;
    long long nextSecond = 1;
    long long refillsAtWarmup = 0, lastProgress = 0;
    auto observe = [&](long long step) {
        if (step == warmupSteps) refillsAtWarmup = world.refills();
        if (step == stepsFor(double(nextSecond), result.dt)) {
            result.refillsAtSecond.push_back(world.refills());
            ++nextSecond;
        }
        while (nextBand < bandSteps.size() && bandSteps[nextBand] == step) {
            const BandSnapshot b = observeBand(world.particles(), hopper, run.band);
            result.bandDensity.push_back(b.density);
            result.bandVelocity.push_back(b.velocity);
            result.refillsAtSnapshot.push_back(world.refills());
            ++nextBand;
        }
        for (std::size_t h = 0; h < hooks.frames.size(); ++h)
            while (nextFrame[h] < frameSteps[h].size() && frameSteps[h][nextFrame[h]] == step) {
                if (hooks.frames[h].onFrame) hooks.frames[h].onFrame(world, hopper);
                ++nextFrame[h];
            }
    };
    const EnergyGuard energyGuard(world);
    auto guardsTrip = [&] {
        std::optional<GuardFailure> f = checkGuards(world, hopper);
        if (!f) f = energyGuard.check(world);
        if (f) {
            result.failed = true;
            result.failure = f->message;
        }
        return result.failed;
    };
    // Discs placed (or given) overlapping too deeply stop the sample at t = 0.
    if (guardsTrip()) {
        result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return result;
    }
    observe(0);
    for (long long step = 1; step <= totalSteps; ++step) {
        world.step();
        observe(step);
        if ((step % kGuardInterval == 0 || step == totalSteps) && guardsTrip()) break;
        if (hooks.onProgress && step % kProgressInterval == 0) {
            hooks.onProgress(double(step - lastProgress) * result.dt);
            lastProgress = step;
        }
    }
    result.steps = world.steps();
    if (hooks.onProgress) hooks.onProgress(double(result.steps - lastProgress) * result.dt);
    if (!result.failed) {
        result.refills = world.refills() - refillsAtWarmup;
        const double window = double(totalSteps - warmupSteps) * result.dt;
        result.flowrate = window > 0.0 ? double(result.refills) / window : 0.0;
    } else {
        result.bandDensity.clear();
        result.bandVelocity.clear();
    }
    result.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace hopperlab
