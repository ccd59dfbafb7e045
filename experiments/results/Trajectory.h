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
// discs to keep neighbours close in memory, so its order changes from step
// to step; a frame's rows are in the order of `id` (the disc's index when it
// was placed, 0 to N-1), which does not, as LAMMPS sorts its dumps: row k
// of every frame is the same disc, in every format.
struct TrajectoryFrame {
    long long step = 0;
    double time = 0.0;  // s, step x dt
    std::vector<std::int64_t> id;
    std::vector<double> x, y;    // m
    std::vector<double> vx, vy;  // m/s
    std::vector<double> omega;   // rad/s, counter-clockwise
    std::vector<double> radius;  // m
    std::vector<double> mass;    // kg
    // Periods of Ly crossed in y, net: the unwrapped height is y + image Ly.
    std::vector<std::int32_t> image;
    std::size_t size() const { return id.size(); }
};

// The world's discs as they are now, in the order of their ids.
TrajectoryFrame trajectoryFrameOf(const World& world);

// What a trajectory file says about itself and where it comes from.
struct TrajectoryHeader {
    Provenance provenance;
    double boxWidth = 0.0;   // m: side walls' box, x in [0, Lx], not periodic
    double boxHeight = 0.0;  // m: y in [0, Ly), periodic
    double largestDiameter = 0.0;  // m: the slab thickness the text formats' 3-D box is given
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

// The text formats' file: created new at `path` (never over an existing
// file or through a symbolic link), appended to frame by frame, synced to
// disk at close(). Throws std::runtime_error naming the path.
class TextTrajectoryFile {
public:
    explicit TextTrajectoryFile(const std::string& path);
    ~TextTrajectoryFile();
    TextTrajectoryFile(const TextTrajectoryFile&) = delete;
    TextTrajectoryFile& operator=(const TextTrajectoryFile&) = delete;
    void append(const std::string& text);
    void close();

private:
    std::string path_;
    int fd_ = -1;
};

// The fewest digits that read back to the same double (std::to_chars): a
// frame read back is the engine's state bit for bit, at about half the
// bytes of %.17g.
std::string numberText(double value);
// The same, followed by a space, at the end of `out`.
void appendNumber(std::string& out, double value);

// A new file at `path` (which must not exist) in `format`.
std::unique_ptr<TrajectoryWriter> openTrajectory(TrajectoryFormat format, const std::string& path,
                                                 const TrajectoryHeader& header);
std::unique_ptr<TrajectoryWriter> openH5mdTrajectory(const std::string& path, const TrajectoryHeader& header);
std::unique_ptr<TrajectoryWriter> openExtxyzTrajectory(const std::string& path, const TrajectoryHeader& header);
std::unique_ptr<TrajectoryWriter> openLammpsDumpTrajectory(const std::string& path, const TrajectoryHeader& header);

// The thickness of the slab the text formats put the 2-D discs in (z = 0 at
// its middle): one largest diameter, as 3-D readers need a box.
double slabThickness(const TrajectoryHeader& header);

// "point003_sample001.h5" / ".xyz" / ".lammpstrj": the file of one sample in trajectories/.
std::string trajectoryFileName(TrajectoryFormat format, int point, int sample);
// The sample task (point, sample) of `experiment` writes its trajectory as:
// itself, or for a replay (`run --point P --sample S`) the replayed sample.
SampleOrigin trajectoryNameOf(const Experiment& experiment, int point, int sample);
// "trajectories/<name>": that task's file, relative to the output folder.
std::string trajectoryPath(const Experiment& experiment, int point, int sample);

}  // namespace hopperlab
