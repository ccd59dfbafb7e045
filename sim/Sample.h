#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "Hopper.h"
#include "SceneDef.h"
#include "World.h"

namespace hopperlab {

// What one sample measured (sim/README.md, "Measurements"). A failed sample keeps only its
// failure message and cost; its measurements are not data.
struct SampleResult {
    bool failed = false;
    std::string failure;
    double flowrate = 0.0;        // refills per second over [warmup, duration]
    long long refills = 0;        // over the measured window
    std::vector<double> bandDensity, bandVelocity;  // one value per band snapshot
    // Net refills since t = 0 at each band snapshot: the discharge curve N(t),
    // whose slope over the window is the flowrate (a steady sample's is straight).
    std::vector<long long> refillsAtSnapshot;
    // Net refills since t = 0 at t = 1, 2, ... s: the flowrate over any
    // window of whole seconds, for the sampling-error study.
    std::vector<long long> refillsAtSecond;
    double wallSeconds = 0.0;
    long long steps = 0;
    double dt = 0.0;
};

// An observer of a running sample: called at each of `times` (s, simulated,
// each rounded to its step) with the world as it is after that step.
struct FrameHook {
    std::vector<double> times;
    std::function<void(const World&, const Hopper&)> onFrame;
};

// Optional hooks into a running sample; all may be left empty.
struct SampleHooks {
    // Each with its own times: the frames drawn as figures, the frames
    // written as trajectories.
    std::vector<FrameHook> frames;
    // Called every few thousand steps with the simulated seconds since the
    // last call, for progress reports.
    std::function<void(double simulatedSeconds)> onProgress;
};

// Builds the hopper, places the discs with `seed`, runs `run.duration`
// seconds and measures. Throws std::invalid_argument for a scene that cannot
// be set up (e.g. too many particles); a blow-up is reported as failed.
SampleResult runSample(const SceneDef& scene, const RunDef& run, std::uint64_t seed,
                       const SampleHooks& hooks = {});

// The World a sample starts from, for tests and benchmarks.
World makeWorld(const SceneDef& scene, const Hopper& hopper, double dt, std::uint64_t seed,
                Integrator integrator = Integrator::VelocityVerlet);

}  // namespace hopperlab
