#pragma once
#include "experiment/Experiment.h"

namespace hopperlab {

// What outputs.trajectory costs, known before the run: `check` says it and
// `run`'s budget and disk gate counts it (cli/CommandSkeleton.cpp, checkBudget).

// The files and frames asked for: one file per chosen (point, sample), a
// frame every `every` seconds; a disc-frame is one disc in one frame.
struct TrajectoryCount {
    double files = 0.0;
    double frames = 0.0;
    double discFrames = 0.0;
};
TrajectoryCount countTrajectories(const Experiment& experiment);

// Time and bytes of writing them: per disc-frame, plus a file's headers.
struct TrajectoryCost {
    double secondsPerDiscFrame = 0.0, secondsPerFile = 0.0;
    double bytesPerDiscFrame = 0.0, bytesPerFile = 0.0;
    double seconds(const TrajectoryCount& c) const { return c.discFrames * secondsPerDiscFrame + c.files * secondsPerFile; }
    double bytes(const TrajectoryCount& c) const { return c.discFrames * bytesPerDiscFrame + c.files * bytesPerFile; }
};
// Above what any format takes: the text formats' at most 9 numbers that
// are not 0 at up to 25 characters each and some 30 more bytes (extended
// XYZ's: x, y, vx, vy, px, py, m, omega, r; the LAMMPS dump's 7), HDF5's
// 48 bytes of data; a microsecond a disc-frame (all write about 20-100 ns
// here), and a tenth of a second to create, sync and close a file.
constexpr TrajectoryCost kSlowestTrajectory{1e-6, 0.1, 300.0, 65536.0};
// Measured with the real writer: a file of one frame, then one of 20 to
// 1000 frames (the difference in bytes is a frame's; opening and closing
// are timed apart from the frames), of point 0's starting discs,
// given full-precision velocities as a flowing sample has (zeros would
// print shorter), written to a private temporary folder and removed.
// Throws std::runtime_error when the folder cannot be written.
TrajectoryCost measureTrajectoryCost(const Experiment& experiment);

}  // namespace hopperlab
