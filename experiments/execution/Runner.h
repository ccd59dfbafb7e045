#pragma once
#include <functional>
#include <utility>
#include <vector>

#include "experiment/Experiment.h"
#include "execution/Provenance.h"
#include "sim/Sample.h"

namespace hopperlab {

struct PointResult {
    SceneDef scene;
    std::string label;
    double aperture = 0.0;       // nominal A (to the walls' core lines), m
    double clearAperture = 0.0;  // to the walls' surface (A - r_w), m
    double dt = 0.0;        // s
    std::vector<SampleResult> samples;
};

struct ExperimentResult {
    std::vector<PointResult> points;
    double wallSeconds = 0.0;
    int jobs = 1;
    Provenance provenance;  // filled in by the command that writes the results
};

// Other processes (MPI ranks) that take tasks while this one's threads
// work: serve() runs on the calling thread, asks `take` for the next task
// that may run elsewhere (-1: none left) and hands each result to `finish`.
class RemoteWorkers {
public:
    virtual ~RemoteWorkers() = default;
    virtual void serve(const std::function<int()>& take,
                       const std::function<void(int task, SampleResult&& result)>& finish) = 0;
};

struct RunOptions {
    int jobs = 1;
    bool progress = true;  // a progress line on stderr
    // Lets figures add frame hooks to chosen (point, sample) tasks.
    std::function<void(int point, int sample, SampleHooks& hooks)> configureHooks = {};
    // A sample finished earlier (e.g. read back from a journal): true and
    // filled in, and the task is not run again. Tasks with frame hooks are
    // always run, since their frames are not stored.
    std::function<bool(int point, int sample, SampleResult& out)> restore = {};
    // Called once per computed sample, from the thread that ran it.
    std::function<void(int point, int sample, const SampleResult& result)> onSampleDone = {};
    // With remote workers, `jobs` threads work here and the calling thread serves them.
    RemoteWorkers* remote = nullptr;
    // Only these (point, sample) tasks, in this order; empty: every task.
    // A search runs a batch at a time (optimize: the samples a round asks
    // for), each with its own seed experiment.seedOf(point, sample); the
    // samples not listed stay SampleResult{} in the result.
    std::vector<std::pair<int, int>> tasks = {};
};

// A wall-clock span as a progress line shows it: "42s", "3m05s", "2h10m"; "?" if unknown.
std::string formatClock(double seconds);

// Runs every (point, sample) task (or options.tasks) on `jobs` threads. Each task's seed is
// experiment.seedOf(point, sample) and tasks share nothing, so the
// numbers are the same for every `jobs`.
ExperimentResult runExperiment(const Experiment& experiment, const RunOptions& options);

}  // namespace hopperlab
