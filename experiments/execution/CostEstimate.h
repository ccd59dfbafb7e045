#pragma once
#include <optional>
#include <string>
#include <vector>

#include "experiment/Experiment.h"

namespace hopperlab {

// What a run will cost, known before it starts, so that `check` can say it
// and `run` can refuse a mistake (a sweep too long, a count too large)
// instead of finding out hours later.

// Peak memory, from the sizes the experiment asks for. Approximate (a few
// hundred bytes per disc), but the terms that can reach gigabytes are exact
// counts: band snapshots and captured frames.
struct MemoryEstimate {
    int liveSamples = 0;          // samples running at once
    double particleBytes = 0.0;   // their discs, neighbour lists and contact history
    double bandBytes = 0.0;       // [P, S, K] density and velocity, kept and copied when written
    double frameCount = 0.0;      // frames captured for snapshots and panels
    double frameBytes = 0.0;
    double imageBytes = 0.0;      // the largest figure being drawn
    double total() const { return particleBytes + bandBytes + frameBytes + imageBytes; }
};
MemoryEstimate estimateMemory(const Experiment& experiment, int jobs);

// Particle-steps over every point and sample, and how many tasks can run at once.
double totalParticleSteps(const Experiment& experiment);
int concurrentTasks(const Experiment& experiment, int jobs);

// Particle-steps per second on one thread, measured on the first sample of
// point 0 for one simulated second or `maxWallSeconds`, whichever is first.
// The discs are still falling then, which is cheaper than steady flow (the
// default scene: about 1.6x), so a time from it is a floor.
double calibrateRate(const Experiment& experiment, double maxWallSeconds, double& wallUsed);

// The cost of the whole experiment measured, not extrapolated from a
// falling start: sample 0 of `probes` points spread over the sweep (one in
// each block of P/probes consecutive points, so each value of an outer axis
// gets its share, at offsets that vary from block to block, so the inner
// axis is covered too), each run in full on `jobs` threads as `run` would. The
// cost of a particle-step differs between points (denser heaps have more
// contacts), so the estimate is the particle-steps of every point and
// sample times the probes' cost of one (their wall over their particle-
// steps), with the standard error of that ratio over the probes.
struct ProbeSample {
    int point = 0;
    double wallSeconds = 0.0;
    double particleSteps = 0.0;
    double flowrate = 0.0;
    std::string failure;  // empty when the sample ran
};
struct ProbeEstimate {
    std::vector<ProbeSample> probes;
    double nsPerParticleStep = 0.0, nsError = 0.0;  // probes' wall / particle-steps, standard error
    double coreSeconds = 0.0, coreSecondsError = 0.0;  // the whole experiment, one thread
    double wallSeconds = 0.0;                          // the probes themselves
};
ProbeEstimate probeCost(const Experiment& experiment, int probes, int jobs);
// The points probeCost picks: `probes` of `points`, one per block, distinct, increasing.
std::vector<int> probePoints(int points, int probes);

// Slower than any machine this runs on (the default scene does ~1e7 per
// second per thread): a run that fits the budget even at this rate needs no
// calibration.
constexpr double kSlowestRate = 1e5;

// Bytes this process may still allocate: MemAvailable, the cgroup limit and
// RLIMIT_AS, whichever is least; 0 when unknown.
double availableMemoryBytes();

// Every PNG a run draws, counted from the outputs it asks for: snapshot
// frames (points x samples x times), panels and plot files. They are drawn
// one at a time after the simulation, so their time adds to its wall time.
struct FigureCount {
    double frames = 0.0;  // snapshot frames and panels
    double plots = 0.0;   // plot files
    double files() const { return frames + plots; }
    double pixels = 0.0;  // of every file
    ImageSize largest;    // the largest frame or plot
};
FigureCount countFigures(const Experiment& experiment);

// What one figure costs to draw and write as PNG: `perFile` + `perPixel` x
// its pixels, for both the time and the bytes.
struct DrawCost {
    double secondsPerFile = 0.0, secondsPerPixel = 0.0;
    double bytesPerFile = 0.0, bytesPerPixel = 0.0;
    ImageSize small, large;  // the test frames it was measured on (0 x 0: not measured)
    double seconds(const FigureCount& f) const { return f.files() * secondsPerFile + f.pixels * secondsPerPixel; }
    double bytes(const FigureCount& f) const { return f.files() * bytesPerFile + f.pixels * bytesPerPixel; }
};
// Slower and larger than any drawing here can be: a second per file and
// 2 us per pixel (about 2000 and 70 times what drawing and writing took on
// the 2-core development machine, loaded, experiments/README.md, "Command line"), and PNG stored
// without compression (4 bytes of RGBA per pixel, a filter byte per row,
// headers). The writer stores a block that would not compress
// (render/ScanlineDeflate.h), so a file is never more than its raw scanlines
// (3 bytes a pixel when opaque, as every figure is; 4 with alpha), 5 bytes
// per stored piece of up to 65535 of them, 12 per IDAT chunk (one per 256 KiB
// or more) and 51 for signature, header, zlib framing and end. A run that
// fits even at these needs no measurement.
constexpr DrawCost kSlowestDraw{1.0, 2e-6, 4096.0, 4.01, {}, {}};
// Measured with the real renderer (DrawCost.cpp): the first swept point's
// starting discs, coloured by varied speeds as a flowing heap is, drawn as a
// snapshot and written as PNG at two sizes of the largest frame's shape
// (at most 0.5 megapixel), after one drawing that creates the GL context.
// A plot costs less per pixel than a frame (mostly white), so using the
// frames' cost for plots overestimates a little. Throws std::runtime_error
// when the renderer cannot be loaded or draw.
DrawCost measureDrawCost(const Experiment& experiment);

// The results file and its journal: every band entry (density and
// velocity) and a few hundred bytes per sample, each written twice.
double resultsBytes(const Experiment& experiment);

// Bytes an unprivileged process may still write in `dir` (statvfs: f_bavail x
// f_frsize) or, when it does not exist yet, in its nearest existing parent;
// 0 when unknown.
double freeDiskBytes(const std::string& dir);

// The time budget in hours: `flag` (--budget), else HOPPERLAB_BUDGET_HOURS,
// else 24. Throws InputError for a malformed environment value.
constexpr double kDefaultBudgetHours = 24.0;
double budgetHours(const std::optional<double>& flag);

// A run over its time or memory budget: on a terminal, asks "Start it
// anyway?" and returns the answer; in a script or batch job, prints
// "error: <what>; not started" with --yes and `howToLower` as the ways on,
// and returns false.
bool askToStartAnyway(const std::string& what, const std::string& howToLower);

std::string formatBytes(double bytes);      // "12.3 MiB"
std::string formatDuration(double seconds); // "3.2 h", "12 min", "40 s"

}  // namespace hopperlab
