#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "experiment/Experiment.h"
#include "execution/Provenance.h"
#include "sim/World.h"

namespace hopperlab {

// Every disc of a running sample at one step, as a trajectory file stores
// it (experiments/README.md, "Trajectories"). The engine renumbers its
// discs to keep neighbours close in memory, so the order changes from frame
// to frame; `id` (the disc's index when it was placed) does not.
struct TrajectoryFrame {
    long long step = 0;
    double time = 0.0;  // s, step x dt
    std::vector<std::int64_t> id;
    std::vector<double> x, y;    // m
    std::vector<double> vx, vy;  // m/s
    std::vector<double> omega;   // rad/s, counter-clockwise
    std::vector<double> radius;  // m
    // Periods of Ly crossed in y, net: the unwrapped height is y + image Ly.
    std::vector<std::int32_t> image;
    std::size_t size() const { return id.size(); }
};

// The world's discs as they are now, in the engine's order.
TrajectoryFrame trajectoryFrameOf(const World& world);

// What a trajectory file says about itself and where it comes from.
struct TrajectoryHeader {
    Provenance provenance;
    double boxWidth = 0.0;   // m: side walls' box, x in [0, Lx], not periodic
    double boxHeight = 0.0;  // m: y in [0, Ly), periodic
    double largestDiameter = 0.0;  // m: the slab thickness extended XYZ's 3-D cell is given
    int point = 0, sample = 0;
    std::uint64_t seed = 0;
    std::string pointLabel;       // "obstacle.diameter = 2" or "base scene"
    double dt = 0.0;              // s
    std::string experimentYaml;   // the resolved experiment (what ran)
};

// Writes frames one after another to one file. Not thread-safe on its
// own; H5MD writers take a lock of their own around every HDF5 call, so
// several may run on different threads.
class TrajectoryWriter {
public:
    virtual ~TrajectoryWriter() = default;
    virtual void write(const TrajectoryFrame& frame) = 0;
    // Flushes the file to disk and closes it; throws std::runtime_error
    // naming the path when it cannot. A writer destroyed without close()
    // leaves an incomplete file behind (its caller removes it).
    virtual void close() = 0;
};

// A new file at `path` (which must not exist) in `format`.
std::unique_ptr<TrajectoryWriter> openTrajectory(TrajectoryFormat format, const std::string& path,
                                                 const TrajectoryHeader& header);
std::unique_ptr<TrajectoryWriter> openH5mdTrajectory(const std::string& path, const TrajectoryHeader& header);
std::unique_ptr<TrajectoryWriter> openExtxyzTrajectory(const std::string& path, const TrajectoryHeader& header);

// "point003_sample001.h5" / ".xyz": the file of one sample in trajectories/.
std::string trajectoryFileName(TrajectoryFormat format, int point, int sample);
// The sample task (point, sample) of `experiment` writes its trajectory as:
// itself, or for a replay (`run --point P --sample S`) the replayed sample.
SampleOrigin trajectoryNameOf(const Experiment& experiment, int point, int sample);
// "trajectories/<name>": that task's file, relative to the output folder.
std::string trajectoryPath(const Experiment& experiment, int point, int sample);

}  // namespace hopperlab
