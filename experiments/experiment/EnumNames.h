#pragma once
#include <string>
#include <utility>
#include <vector>

#include "experiment/Experiment.h"

// The words experiment files use for the model's enums, one table each, so
// the reader and the resolved YAML spell them alike.
namespace hopperlab {

// "velocity_verlet", "gear5": the names experiment files use.
const std::vector<std::pair<std::string, Integrator>>& integratorNames();
std::string integratorName(Integrator integrator);
// "velocity Verlet", "Gear 5th order": as tables and progress lines title them.
std::string integratorTitle(Integrator integrator);

// "flowrate_vs_parameter", ... as written in YAML.
const std::vector<std::pair<std::string, PlotType>>& plotTypeNames();
std::string plotTypeName(PlotType type);

// "h5md", "extxyz" or "lammps", as outputs.trajectory.format writes it.
const std::vector<std::pair<std::string, TrajectoryFormat>>& trajectoryFormatNames();
std::string trajectoryFormatName(TrajectoryFormat format);

}  // namespace hopperlab
