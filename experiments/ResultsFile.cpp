#include "ResultsFile.h"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "ExperimentLoader.h"
#include "Statistics.h"

namespace hopperlab {

namespace {

// Once per process, before any other HDF5 call: errors become exceptions
// with our text, and HDF5 does not close files at exit. A write that failed
// (a full disk) can leave a dataset HDF5 cannot close; its exit-time
// cleanup then crashes (HDF5 1.10), turning exit code 1 into a segfault.
void initHdf5() {
    static const bool done = [] {
        H5dont_atexit();
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        return true;
    }();
    (void)done;
}

// The system's reason for the HDF5 call that just failed ("File too large",
// "No space left on device"), which HDF5 keeps on its error stack as
// "... error message = '...'"; empty when it failed for another reason.
std::string systemReason() {
    std::string reason;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_DOWNWARD,
        [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
            const std::string desc = e->desc ? e->desc : "";
            const std::string key = "error message = '";
            const auto at = desc.find(key);
            auto& found = *static_cast<std::string*>(data);
            if (at != std::string::npos && found.empty())
                found = desc.substr(at + key.size(), desc.find('\'', at + key.size()) - at - key.size());
            return 0;
        },
        &reason);
    return reason.empty() ? "" : " (" + reason + ")";
}

// Closes an HDF5 handle on scope exit.
struct Handle {
    hid_t id;
    herr_t (*close)(hid_t);
    Handle(hid_t i, herr_t (*c)(hid_t), const char* what) : id(i), close(c) {
        if (id < 0) throw std::runtime_error(std::string("HDF5: cannot create ") + what + systemReason());
    }
    ~Handle() {
        if (id >= 0) close(id);
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
};

void check(herr_t status, const std::string& what) {
    if (status < 0) throw std::runtime_error("HDF5: cannot write " + what + systemReason());
}

void stringAttribute(hid_t object, const char* name, const std::string& value) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    check(H5Tset_size(type.id, value.empty() ? 1 : value.size()), name);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    Handle attr(H5Acreate2(object, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    check(H5Awrite(attr.id, type.id, value.empty() ? "" : value.c_str()), name);
}

void numberAttribute(hid_t object, const char* name, double value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    Handle attr(H5Acreate2(object, name, H5T_IEEE_F64LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    check(H5Awrite(attr.id, H5T_NATIVE_DOUBLE, &value), name);
}

// A dataset of doubles with the given shape, created with intermediate groups.
void doubles(hid_t file, const std::string& path, const std::vector<hsize_t>& shape,
             const std::vector<double>& data, const char* units, const char* description) {
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property");
    check(H5Pset_create_intermediate_group(lcpl.id, 1), path);
    Handle space(H5Screate_simple(int(shape.size()), shape.data(), nullptr), H5Sclose, path.c_str());
    Handle set(H5Dcreate2(file, path.c_str(), H5T_IEEE_F64LE, space.id, lcpl.id, H5P_DEFAULT, H5P_DEFAULT),
               H5Dclose, path.c_str());
    if (!data.empty()) check(H5Dwrite(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), path);
    stringAttribute(set.id, "units", units);
    stringAttribute(set.id, "description", description);
}

void strings(hid_t file, const std::string& path, const std::vector<hsize_t>& shape,
             const std::vector<std::string>& values, const char* description) {
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property");
    check(H5Pset_create_intermediate_group(lcpl.id, 1), path);
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    check(H5Tset_size(type.id, H5T_VARIABLE), path);
    check(H5Tset_cset(type.id, H5T_CSET_UTF8), path);
    Handle space(H5Screate_simple(int(shape.size()), shape.data(), nullptr), H5Sclose, path.c_str());
    Handle set(H5Dcreate2(file, path.c_str(), type.id, space.id, lcpl.id, H5P_DEFAULT, H5P_DEFAULT),
               H5Dclose, path.c_str());
    std::vector<const char*> ptrs;
    for (const std::string& s : values) ptrs.push_back(s.c_str());
    if (!ptrs.empty()) check(H5Dwrite(set.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), path);
    stringAttribute(set.id, "description", description);
}

void writeAll(hid_t file, const Experiment& e, const ExperimentResult& r) {
    const hsize_t P = r.points.size(), S = hsize_t(e.run.samples), K = hsize_t(e.run.band.snapshots);
    stringAttribute(file, "experiment", resolvedYaml(e));
    stringAttribute(file, "experiment_source", e.sourceText);
    stringAttribute(file, "experiment_file", e.sourcePath);
    stringAttribute(file, "name", e.name);
    numberAttribute(file, "dt", r.points.empty() ? NAN : r.points[0].dt);
    numberAttribute(file, "duration", e.run.duration);
    numberAttribute(file, "warmup", e.run.warmup);
    numberAttribute(file, "samples", double(S));
    numberAttribute(file, "jobs", r.jobs);
    numberAttribute(file, "wall_seconds", r.wallSeconds);

    for (std::size_t a = 0; a < e.sweep.size(); ++a) {
        std::vector<double> v;
        for (hsize_t k = 0; k < P; ++k) {
            const SweepValue x = e.pointValues(int(k))[a];
            v.push_back(x ? *x : NAN);
        }
        doubles(file, "/sweep/" + e.sweep[a].parameter, {P}, v, "as in the scene",
                "value of this parameter at each point; NaN means no obstacle");
    }
    std::vector<std::string> labels;
    std::vector<double> dt, aperture, apertureOverD, mean, stderror, valid, density, velocity, J;
    std::vector<double> qs(P * S, NAN), wall(P * S, NAN), failed(P * S, 0.0);
    std::vector<double> bandRho(P * S * K, NAN), bandV(P * S * K, NAN);
    std::vector<std::string> failure(P * S);
    for (hsize_t k = 0; k < P; ++k) {
        const PointResult& p = r.points[k];
        const PointSummary s = summarize(p.samples, p.scene.hopper.neckWidth);
        labels.push_back(p.label);
        dt.push_back(p.dt);
        aperture.push_back(p.aperture);
        apertureOverD.push_back(p.aperture / p.scene.particles.diameter);
        mean.push_back(s.flowrate.mean);
        stderror.push_back(s.flowrate.stderror);
        valid.push_back(s.flowrate.count);
        density.push_back(s.bandDensity);
        velocity.push_back(s.bandVelocity);
        J.push_back(s.hydrodynamicFlowrate);
        for (hsize_t j = 0; j < S; ++j) {
            const SampleResult& sr = p.samples[j];
            wall[k * S + j] = sr.wallSeconds;
            failed[k * S + j] = sr.failed ? 1.0 : 0.0;
            failure[k * S + j] = sr.failure;
            if (sr.failed) continue;
            qs[k * S + j] = sr.flowrate;
            for (hsize_t b = 0; b < K && b < sr.bandDensity.size(); ++b) {
                bandRho[(k * S + j) * K + b] = sr.bandDensity[b];
                bandV[(k * S + j) * K + b] = sr.bandVelocity[b];
            }
        }
    }
    strings(file, "/points/label", {P}, labels, "the swept values of each point");
    doubles(file, "/dt", {P}, dt, "s", "time step of each point");
    doubles(file, "/aperture", {P}, aperture, "m", "smallest gap between obstacle and wall (neck width without obstacle)");
    doubles(file, "/aperture_over_d", {P}, apertureOverD, "1", "aperture divided by the particle diameter");
    doubles(file, "/flowrate/samples", {P, S}, qs, "1/s", "refills per second over the measured window; NaN for a failed sample");
    doubles(file, "/flowrate/mean", {P}, mean, "1/s", "mean flowrate over the valid samples");
    doubles(file, "/flowrate/stderr", {P}, stderror, "1/s", "standard error sigma/sqrt(s) of the mean");
    doubles(file, "/flowrate/valid_samples", {P}, valid, "1", "samples that did not fail");
    doubles(file, "/band/density", {P, S, K}, bandRho, "1/m^2", "particle centres in the neck band per area, per snapshot");
    doubles(file, "/band/velocity", {P, S, K}, bandV, "m/s", "mean downward velocity in the band per snapshot; NaN when empty");
    doubles(file, "/band/density_mean", {P}, density, "1/m^2", "time and sample average of the band density");
    doubles(file, "/band/velocity_mean", {P}, velocity, "m/s", "time and sample average of the band velocity (positive downward)");
    doubles(file, "/band/J", {P}, J, "1/s", "hydrodynamic flowrate rho V W");
    doubles(file, "/timing/wall_seconds", {P, S}, wall, "s", "wall time of each sample on one thread");
    doubles(file, "/samples/failed", {P, S}, failed, "1", "1 where a guard stopped the sample");
    strings(file, "/samples/failure", {P, S}, failure, "the guard's message for a failed sample, else empty");
}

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

std::string readStringAttribute(hid_t object, const char* name, const std::string& fileName) {
    if (H5Aexists(object, name) <= 0) throw std::runtime_error(fileName + ": missing attribute " + name);
    Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, name);
    Handle type(H5Aget_type(attr.id), H5Tclose, name);
    std::string value(H5Tget_size(type.id), '\0');
    Handle memType(H5Tcopy(H5T_C_S1), H5Tclose, name);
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
    r.apertureOverD = readDoubles(file.id, "/aperture_over_d", path, P);
    r.bandDensity = readDoubles(file.id, "/band/density", path, PSK);
    r.bandVelocity = readDoubles(file.id, "/band/velocity", path, PSK);
    r.bandDensityMean = readDoubles(file.id, "/band/density_mean", path, P);
    r.bandVelocityMean = readDoubles(file.id, "/band/velocity_mean", path, P);
    r.hydrodynamicFlowrate = readDoubles(file.id, "/band/J", path, P);
    return r;
}

namespace {

// Data on the disk before the name points at it: without this a crash or
// power cut just after the rename can leave an empty file under the final name.
void syncFile(const std::string& path, int flags) {
    const int fd = ::open(path.c_str(), flags);
    if (fd < 0 || ::fsync(fd) != 0) {
        const int error = errno;
        if (fd >= 0) ::close(fd);
        throw std::runtime_error("cannot sync " + path + " to disk: " + std::strerror(error));
    }
    ::close(fd);
}

std::string folderOf(const std::string& path) {
    const auto slash = path.rfind('/');
    return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

std::string writeResultsPartial(const std::string& path, const Experiment& e, const ExperimentResult& r) {
    const std::string partial = path + ".partial";
    std::remove(partial.c_str());
    initHdf5();
    const std::string untouched = "; " + path + " is left as it was";
    try {
        Handle file(H5Fcreate(partial.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                    partial.c_str());
        try {
            writeAll(file.id, e, r);
            numberAttribute(file.id, "complete", 1.0);
            check(H5Fflush(file.id, H5F_SCOPE_GLOBAL), partial);
        } catch (...) {
            H5Fclose(file.id);
            file.id = -1;
            throw;
        }
        const herr_t closed = H5Fclose(file.id);
        file.id = -1;
        if (closed < 0) throw std::runtime_error("HDF5: cannot close the file" + systemReason());
        syncFile(partial, O_RDONLY);
    } catch (const std::exception& ex) {
        std::remove(partial.c_str());
        throw std::runtime_error("cannot write " + path + ": " + ex.what() + untouched);
    }
    return partial;
}

void commitResults(const std::string& partial, const std::string& path) {
    if (std::rename(partial.c_str(), path.c_str()) != 0) {
        const int error = errno;
        std::remove(partial.c_str());
        throw std::runtime_error("cannot rename " + partial + " to " + path + ": " + std::strerror(error));
    }
    // The rename itself, on the disk.
    try {
        syncFile(folderOf(path), O_RDONLY | O_DIRECTORY);
    } catch (const std::exception&) {
        // The file is complete and in place; only its durability is unconfirmed.
    }
}

void writeResults(const std::string& path, const Experiment& e, const ExperimentResult& r) {
    commitResults(writeResultsPartial(path, e, r), path);
}

}  // namespace hopperlab
