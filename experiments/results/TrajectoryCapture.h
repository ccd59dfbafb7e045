#pragma once
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "experiment/Experiment.h"
#include "execution/Provenance.h"
#include "sim/Sample.h"
#include "results/Trajectory.h"

namespace hopperlab {

// Writes outputs.trajectory as the samples run: each chosen (point,
// sample) gets a frame hook that appends the world's discs to its own file
// in `folder` every `every` seconds and closes the file at its last frame.
// The run writes them into its staging folder and moves them into place
// with the results, so a failed run replaces no earlier trajectory. A
// replay (`run --point P --sample S`) names its file after the sample it
// replays.
class TrajectoryCapture {
public:
    TrajectoryCapture(const Experiment& experiment, std::string folder, Provenance provenance);

    bool empty() const { return wanted_.empty(); }
    // Adds the writing hook for one task; thread-safe.
    void configure(int point, int sample, SampleHooks& hooks);
    // Closes the files of samples that stopped before their last frame (a
    // failed sample keeps the frames up to its failure) and returns every
    // file written, as "trajectories/<name>". Throws std::runtime_error with
    // the first write error any sample met (a full disk), after closing.
    std::vector<std::string> finish();

private:
    const Experiment& experiment_;
    std::string folder_;
    Provenance provenance_;
    std::map<std::pair<int, int>, std::vector<double>> wanted_;  // frame times per (point, sample)
    std::map<std::pair<int, int>, std::unique_ptr<TrajectoryWriter>> open_;
    std::vector<std::string> written_;
    std::exception_ptr firstError_;
    std::mutex mutex_;
};

}  // namespace hopperlab
