#pragma once
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "execution/Runner.h"
#include "execution/SampleJournal.h"
#include "results/OptimizeStudy.h"
#include "studies/Optimize.h"

// The optimize search (Optimize.h) on the common runner (Runner.h): one
// experiment per round of the search, one journal for the whole search.
namespace hopperlab {

// The search's points so far as one experiment: point p (the seed index;
// 0 is no obstacle) a sweep value of the searched parameter, run.samples
// reaching a round's last sample. Sample s of point p then has the seed
// sampleSeed(run.seed, p, s), as the search expects, and a round's samples
// are runner tasks (RunOptions::tasks).
Experiment roundExperiment(const OptimizeStudy& study, const std::vector<SweepValue>& values, int samples);

// A round as MPI workers receive it (Session::broadcast): the samples per
// point, then each point's value ("none", or the double in hexadecimal, exact).
std::string describeRound(const std::vector<SweepValue>& values, int samples);
// The worker's side: the same experiment as roundExperiment on rank 0.
Experiment roundFromDescription(const OptimizeStudy& study, const std::string& description);

// The journal of a whole search: its header is the base experiment and the
// search's command (range, budget, samples per point, duration), which
// decide every point's value, so its (seed index, sample) records belong
// to this search alone.
std::string journalHeader(const OptimizeStudy& study);

// The search's Evaluator: each round is one experiment on the common
// runner; journalled samples are restored, the others run (here, and on
// the other ranks when `coordinate` gives them the round) and journalled.
// Every sample lands in the study, for optimize.h5.
class RoundRunner {
public:
    // `jobs` threads here; `progress`: the runner's progress line, per round.
    RoundRunner(OptimizeStudy& study, SampleJournal& journal, int jobs, bool progress)
        : st_(study), journal_(journal), jobs_(jobs), progress_(progress) {}
    // Called with each round's experiment and its description before it runs;
    // returns the remote workers to share it with (or nullptr).
    std::function<RemoteWorkers*(const Experiment& round, const std::string& description)> coordinate;

    // Samples simulated (not restored), by this rank and every other.
    int computed() const { return computed_; }

    std::vector<std::vector<double>> operator()(const std::vector<EvaluationRequest>& requests);

private:
    OptimizeStudy& st_;
    SampleJournal& journal_;
    int jobs_;
    bool progress_;
    std::vector<SweepValue> values_;  // by seed index
    std::atomic<int> computed_{0};
};

}  // namespace hopperlab
