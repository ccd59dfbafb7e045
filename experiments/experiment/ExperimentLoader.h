#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "experiment/Experiment.h"

namespace hopperlab {

// The only place that reads YAML. Every bad input throws InputError naming
// the file, line, column and field path, before any work starts.
Experiment loadExperiment(const std::string& path);
Experiment parseExperiment(const std::string& text, const std::string& sourceName);

// Command-line overrides, validated like the file's own values.
struct RunOverrides {
    std::optional<int> samples;
    std::optional<double> duration;
};
void applyOverrides(Experiment& experiment, const RunOverrides& overrides);

// Checks that need the whole scene at every sweep point: an obstacle that
// overlaps a wall, more particles than can be placed, a disc wider than the
// neck, an explicit dt above the stability limit, an overdamped contact.
void validatePoints(const Experiment& experiment);

// "velocity_verlet", "gear5": the names experiment files use.
const std::vector<std::pair<std::string, Integrator>>& integratorNames();
std::string integratorName(Integrator integrator);

// "flowrate_vs_parameter", ... as written in YAML.
std::string plotTypeName(PlotType type);
// "h5md" or "extxyz", as outputs.trajectory.format writes it.
std::string trajectoryFormatName(TrajectoryFormat format);

// The experiment with every default filled in, as YAML: what actually ran.
std::string resolvedYaml(const Experiment& experiment);

}  // namespace hopperlab
