#include "results/ResultsFile.h"

#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "results/Hdf5Writing.h"
#include "experiment/ExperimentLoader.h"

// readResults: results.h5 back into StoredResults, for `plot` and `export`.
namespace hopperlab {

namespace {

using namespace hdf5;

std::vector<double> readDoubles(hid_t file, const std::string& path, const std::string& fileName,
                                std::size_t expected) {
    const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    if (set < 0) throw std::runtime_error(fileName + ": missing dataset " + path);
    Handle closeSet(set, H5Dclose, path.c_str());
    Handle space(H5Dget_space(set), H5Sclose, path.c_str());
    const hssize_t n = H5Sget_simple_extent_npoints(space.id);
    if (n < 0 || std::size_t(n) != expected)
        throw std::runtime_error(fileName + ": " + path + " has " + std::to_string(n) + " values, expected " +
                                 std::to_string(expected));
    std::vector<double> v(expected);
    if (expected) check(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), path);
    return v;
}

std::vector<std::string> readStrings(hid_t file, const std::string& path, const std::string& fileName,
                                     std::size_t expected) {
    const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    if (set < 0) throw std::runtime_error(fileName + ": missing dataset " + path);
    Handle closeSet(set, H5Dclose, path.c_str());
    Handle space(H5Dget_space(set), H5Sclose, path.c_str());
    Handle type(H5Dget_type(set), H5Tclose, path.c_str());
    const hssize_t n = H5Sget_simple_extent_npoints(space.id);
    if (n < 0 || std::size_t(n) != expected || H5Tget_class(type.id) != H5T_STRING || H5Tis_variable_str(type.id) <= 0)
        throw std::runtime_error(fileName + ": " + path + " is not " + std::to_string(expected) + " strings");
    std::vector<char*> text(expected, nullptr);
    Handle memType(H5Tcopy(H5T_C_S1), H5Tclose, path.c_str());
    check(H5Tset_size(memType.id, H5T_VARIABLE), path);
    check(H5Tset_cset(memType.id, H5Tget_cset(type.id)), path);  // HDF5 converts no character set
    if (expected) check(H5Dread(set, memType.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), path);
    std::vector<std::string> v;
    for (char* t : text) v.emplace_back(t ? t : "");
    H5Dvlen_reclaim(memType.id, space.id, H5P_DEFAULT, text.data());
    return v;
}

// An optional dataset of 64-bit integers, read as `memType` (empty when
// the file predates it): the seeds, the discharge curves.
template <typename T>
std::vector<T> readOptionalIntegers(hid_t file, const std::string& path, const std::string& fileName,
                                    std::size_t expected, hid_t memType) {
    if (H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) return {};
    Handle set(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, path.c_str());
    Handle space(H5Dget_space(set.id), H5Sclose, path.c_str());
    const hssize_t n = H5Sget_simple_extent_npoints(space.id);
    if (n < 0 || std::size_t(n) != expected)
        throw std::runtime_error(fileName + ": " + path + " has " + std::to_string(n) + " values, expected " +
                                 std::to_string(expected));
    std::vector<T> v(expected);
    if (expected) check(H5Dread(set.id, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), path);
    return v;
}

// A number attribute, or `missing` when the file has none of that name.
double readOptionalNumberAttribute(hid_t object, const char* name, double missing) {
    if (H5Aexists(object, name) <= 0) return missing;
    Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, name);
    double value = missing;
    check(H5Aread(attr.id, H5T_NATIVE_DOUBLE, &value), name);
    return value;
}

std::string readStringAttribute(hid_t object, const char* name, const std::string& fileName) {
    if (H5Aexists(object, name) <= 0) throw std::runtime_error(fileName + ": missing attribute " + name);
    Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, name);
    Handle type(H5Aget_type(attr.id), H5Tclose, name);
    if (H5Tget_class(type.id) != H5T_STRING) throw std::runtime_error(fileName + ": attribute " + name + " is not text");
    Handle memType(H5Tcopy(H5T_C_S1), H5Tclose, name);
    check(H5Tset_cset(memType.id, H5Tget_cset(type.id)), name);
    if (H5Tis_variable_str(type.id) > 0) {  // format 2
        check(H5Tset_size(memType.id, H5T_VARIABLE), name);
        char* text = nullptr;
        check(H5Aread(attr.id, memType.id, &text), name);
        std::string value = text ? text : "";
        H5free_memory(text);
        return value;
    }
    // Format 1 wrote fixed-length ASCII.
    std::string value(H5Tget_size(type.id), '\0');
    check(H5Tset_size(memType.id, value.size()), name);
    check(H5Aread(attr.id, memType.id, value.data()), name);
    value.resize(std::strlen(value.c_str()));
    return value;
}

}  // namespace

StoredResults readResults(const std::string& path) {
    initHdf5();
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) throw std::runtime_error(path + ": cannot open as an HDF5 results file");
    Handle file(id, H5Fclose, path.c_str());
    if (H5Aexists(file.id, "complete") <= 0)
        throw std::runtime_error(path + ": not a complete hopperlab results file (no 'complete' attribute)");
    StoredResults r;
    try {
        r.experiment = parseExperiment(readStringAttribute(file.id, "experiment", path), path + " (experiment)");
    } catch (const InputError& e) {
        throw std::runtime_error(std::string("stored experiment does not load: ") + e.what());
    }
    const Experiment& e = r.experiment;
    r.points = e.pointCount();
    r.samples = e.run.samples;
    r.snapshots = e.run.band.snapshots;
    const std::size_t P = r.points, PS = P * r.samples, PSK = PS * r.snapshots;
    r.flowrateMean = readDoubles(file.id, "/flowrate/mean", path, P);
    r.flowrateStderr = readDoubles(file.id, "/flowrate/stderr", path, P);
    r.flowrateSamples = readDoubles(file.id, "/flowrate/samples", path, PS);
    r.aperture = readDoubles(file.id, "/aperture", path, P);
    // Files written before thick walls have no clear aperture: NaN there.
    r.clearAperture = H5Lexists(file.id, "/aperture_clear", H5P_DEFAULT) > 0
                          ? readDoubles(file.id, "/aperture_clear", path, P)
                          : std::vector<double>(P, NAN);
    r.apertureOverD = readDoubles(file.id, "/aperture_over_d", path, P);
    r.bandDensity = readDoubles(file.id, "/band/density", path, PSK);
    r.bandVelocity = readDoubles(file.id, "/band/velocity", path, PSK);
    r.bandDensityMean = readDoubles(file.id, "/band/density_mean", path, P);
    r.bandVelocityMean = readDoubles(file.id, "/band/velocity_mean", path, P);
    r.hydrodynamicFlowrate = readDoubles(file.id, "/band/J", path, P);
    for (double f : readDoubles(file.id, "/samples/failed", path, PS)) r.failed.push_back(f != 0.0 ? 1 : 0);
    r.failure = readStrings(file.id, "/samples/failure", path, PS);
    r.seeds = readOptionalIntegers<std::uint64_t>(file.id, "/samples/seed", path, PS, H5T_NATIVE_UINT64);
    if (H5Lexists(file.id, "/snapshot", H5P_DEFAULT) > 0)
        r.snapshotTimes = readDoubles(file.id, "/snapshot", path, r.snapshots);
    r.refillsAtSnapshot = readOptionalIntegers<long long>(file.id, "/samples/refills", path, PSK, H5T_NATIVE_LLONG);
    r.wallSeconds = readOptionalNumberAttribute(file.id, "wall_seconds", NAN);
    r.jobs = int(readOptionalNumberAttribute(file.id, "jobs", 0.0));
    if (H5Lexists(file.id, "/timing", H5P_DEFAULT) > 0 && H5Lexists(file.id, "/timing/wall_seconds", H5P_DEFAULT) > 0)
        r.sampleWallSeconds = readDoubles(file.id, "/timing/wall_seconds", path, PS);
    return r;
}

}  // namespace hopperlab
