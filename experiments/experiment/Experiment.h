#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/SceneDef.h"

namespace hopperlab {

// A place in an experiment file, for error messages (1-based).
struct SourceMark {
    int line = 0;
    int column = 0;
};

// One swept value: a number, or "none" (no obstacle) for obstacle.* axes.
using SweepValue = std::optional<double>;

// One axis of a sweep: a parameter over a list of values, or a union of
// such axes. A union's points are those of each member in turn, each member
// varying its own parameter with the others at their base-scene values
// (e.g. D at the base H, then H at the base D), so one file can hold scans
// that a product of axes would multiply.
struct SweepAxis {
    std::string parameter;  // a scene path, e.g. "obstacle.diameter"; empty for a union
    std::vector<SweepValue> values;
    SourceMark mark;        // where the axis is written, for errors at its points
    std::vector<SweepAxis> members;  // a union's axes (plain ones); empty otherwise

    bool isUnion() const { return !members.empty(); }
    int size() const;  // points along this axis
    // This axis is `parameter`'s, or one of its members is.
    bool sweeps(const std::string& parameter) const;
};

// What one axis sets at one point.
struct SweepSetting {
    std::string parameter;  // the axis's, or for a union its member's
    SweepValue value;
    int member = -1;        // the union member it comes from; -1 for a plain axis
};

// Image size in pixels.
struct ImageSize {
    int width = 0;
    int height = 0;
};

// PNG snapshots of chosen samples at chosen times, coloured by speed.
struct SnapshotOutputs {
    std::vector<double> times;          // s, simulated, from `times: [...]`
    std::optional<double> every;        // or every this many seconds from t = 0
    std::vector<int> samples = {0};     // which samples of each point
    std::vector<int> points;            // empty: every point
    ImageSize size{800, 1400};
    // Speed range of the colour bar, fixed for the whole run so frames compare
    // and play as a film; unset: 0 to a round number above the fastest disc
    // of every frame drawn.
    std::optional<double> speedMax;

    std::vector<double> resolvedTimes(double duration) const;
};

// Several sweep points side by side at one time (one sample each).
struct PanelOutputs {
    double time = 20.0;
    int sample = 0;
    std::vector<int> points;            // empty: every point
    ImageSize size{2000, 1200};
    std::optional<double> speedMax;
};

enum class PlotType {
    FlowrateVsParameter,  // Q +- stderr against a swept parameter, one curve per `curves` value
    FlowrateVsAperture,   // the same data against A/d
    BandVsParameter,      // band V and rho against a parameter, and counted Q beside J
    VelocityDensity,      // V against rho: one dot per snapshot, time averages as circles
    OptimumVsParameter,   // best Q over D and over H, and Q without obstacle, against x; where the best lies
};

// A flowrate from elsewhere (a published study, another code) drawn beside
// the measured ones, so a reader sets them side by side on the figure:
// with an x, a marker at (x, flowrate) +- error; without, a dotted line at
// that flowrate across the axes.
struct ReferenceFlowrate {
    std::string label;             // the legend's words: "published, no obstacle (theta 26 deg)"
    double flowrate = 0.0;         // 1/s
    double error = 0.0;            // 1/s, its standard error; 0: none drawn
    std::optional<double> x;       // on the plot's x axis
};

struct PlotOutputs {
    PlotType type = PlotType::FlowrateVsParameter;
    std::string x;        // a swept parameter (not for velocity_density / aperture)
    std::string curves;   // optional second swept parameter: one curve per value
    std::string file;     // PNG name; empty: derived from type and x
    ImageSize size{1000, 700};
    // Flowrate plots only (flowrate_vs_parameter, flowrate_vs_aperture and
    // the flowrate figure of optimum_vs_parameter).
    std::vector<ReferenceFlowrate> references;
};

// Particle trajectories of chosen samples, for OVITO, ASE or one's own
// analysis: every disc's id, position, velocity, angular velocity, radius
// and mass every `every` seconds from t = 0, one file per (point, sample) in
// trajectories/ (experiments/README.md, "Trajectories").
enum class TrajectoryFormat {
    H5md,    // H5MD 1.1 (HDF5): trajectories/point<P>_sample<S>.h5
    Extxyz,  // extended XYZ (text): trajectories/point<P>_sample<S>.xyz
    Lammps,  // LAMMPS text dump: trajectories/point<P>_sample<S>.lammpstrj
};

struct TrajectoryOutputs {
    double every = 0.05;                // s, simulated
    std::vector<int> samples = {0};     // which samples of each point
    std::vector<int> points;            // empty: every point
    TrajectoryFormat format = TrajectoryFormat::H5md;

    // 0, every, 2 every, ... up to the duration.
    std::vector<double> resolvedTimes(double duration) const;
    // The (point, sample) pairs written, for an experiment of `points` points.
    std::vector<std::pair<int, int>> tasks(int points) const;
};

struct OutputsDef {
    std::string resultsFile = "results.h5";
    std::optional<SnapshotOutputs> snapshots;
    std::optional<TrajectoryOutputs> trajectory;
    std::vector<PanelOutputs> panels;
    std::vector<PlotOutputs> plots;

    bool wantsFigures() const { return snapshots || !panels.empty() || !plots.empty(); }
};

// The error-against-cost study (experiments/compare/README.md, "Accuracy and cost"): the same scene and seeds at
// several dt and integrators, against the finest velocity-Verlet run; and
// the sampling error against the number of samples and the duration.
struct AccuracyDef {
    std::vector<double> dtFractions = {0.1, 0.05, 0.02, 0.01, 0.005};
    std::vector<Integrator> integrators = {Integrator::VelocityVerlet, Integrator::Gear5};
    std::vector<int> sampleCounts = {2, 4, 8};
    std::vector<double> durations = {10, 20};
};

// The sample of an experiment file's sweep that a one-sample rerun
// (`hopperlab run FILE --point P --sample S`) replays.
struct SampleOrigin {
    int point = 0;
    int sample = 0;
};

// A validated experiment: a base scene, how each sample runs, the sweep
// (outer axis first; two or more axes nest) and what to write.
struct Experiment {
    std::string sourcePath;
    std::string sourceText;
    std::string name = "experiment";
    SceneDef scene;
    RunDef run;
    bool dtAuto = true;
    std::vector<SweepAxis> sweep;
    OutputsDef outputs;
    std::optional<AccuracyDef> accuracy;
    // Where each field was written ("scene.particles.count" -> line, column),
    // for errors found after parsing, at a sweep point.
    std::map<std::string, SourceMark> marks;
    // Set for a one-sample rerun (replaySample): its only task takes this
    // sample's seed, so it reproduces that sample bit for bit.
    std::optional<SampleOrigin> replayOf;

    int pointCount() const;
    // The seed of task (point, sample): sampleSeed(run.seed, point, sample),
    // for a replay the replayed sample's.
    std::uint64_t seedOf(int point, int sample) const;
    // What every axis sets at point `index`, one setting per axis (outer
    // axis varies slowest; along a union, its members one after the other).
    std::vector<SweepSetting> pointSettings(int index) const;
    // Every parameter an axis or a union member sweeps, in file order.
    std::vector<std::string> sweptParameters() const;
    // The axis that sweeps `parameter` (itself or through a member), or -1.
    int axisOf(const std::string& parameter) const;
    // A swept parameter's value at point `index` as results.h5 stores it
    // under /sweep/: the point's own value where its axis or union member
    // sets it, else the scene's there (nullopt: no obstacle).
    SweepValue parameterValue(int index, const std::string& parameter) const;
    // The base scene with point `index`'s values applied.
    SceneDef sceneAt(int index) const;
    // "obstacle.diameter = 2, hopper.angle = 30" (or "base scene").
    std::string pointLabel(int index) const;
};

// Sample `sample` of point `point` alone: one point (each axis held at that
// point's value, a union at its member's), one sample with that sample's
// seed, results.h5 and report.md but no figures (their points and samples
// name the whole sweep's). The caller checks that both indices exist.
Experiment replaySample(const Experiment& experiment, int point, int sample);

// A bad input: what() reads "file:line:column: field.path: what was expected".
class InputError : public std::exception {
public:
    InputError(std::string file, SourceMark mark, std::string path, std::string message);
    const char* what() const noexcept override { return text_.c_str(); }
    const std::string& field() const { return path_; }
    SourceMark mark() const { return mark_; }

private:
    std::string file_, path_, message_, text_;
    SourceMark mark_;
};

}  // namespace hopperlab
