#include "experiment/EnumNames.h"

namespace hopperlab {

const std::vector<std::pair<std::string, Integrator>>& integratorNames() {
    static const std::vector<std::pair<std::string, Integrator>> names = {
        {"velocity_verlet", Integrator::VelocityVerlet}, {"gear5", Integrator::Gear5}};
    return names;
}

std::string integratorName(Integrator integrator) {
    for (const auto& [name, i] : integratorNames())
        if (i == integrator) return name;
    return "?";
}

const std::vector<std::pair<std::string, PlotType>>& plotTypeNames() {
    static const std::vector<std::pair<std::string, PlotType>> names = {
        {"flowrate_vs_parameter", PlotType::FlowrateVsParameter},
        {"flowrate_vs_aperture", PlotType::FlowrateVsAperture},
        {"band_vs_parameter", PlotType::BandVsParameter},
        {"velocity_density", PlotType::VelocityDensity},
        {"optimum_vs_parameter", PlotType::OptimumVsParameter},
    };
    return names;
}

std::string plotTypeName(PlotType type) {
    for (const auto& [name, t] : plotTypeNames())
        if (t == type) return name;
    return "?";
}

const std::vector<std::pair<std::string, TrajectoryFormat>>& trajectoryFormatNames() {
    static const std::vector<std::pair<std::string, TrajectoryFormat>> names = {
        {"h5md", TrajectoryFormat::H5md}, {"extxyz", TrajectoryFormat::Extxyz}, {"lammps", TrajectoryFormat::Lammps}};
    return names;
}

std::string trajectoryFormatName(TrajectoryFormat format) {
    for (const auto& [name, f] : trajectoryFormatNames())
        if (f == format) return name;
    return "?";
}

std::string integratorTitle(Integrator integrator) {
    return integrator == Integrator::Gear5 ? "Gear 5th order" : "velocity Verlet";
}

}  // namespace hopperlab
