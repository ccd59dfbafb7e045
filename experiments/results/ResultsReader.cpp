#include "results/ResultsFile.h"

#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "results/Hdf5Writing.h"
#include "experiment/ExperimentLoader.h"

// readResults: results.h5 back into StoredResults, for `plot`, `export` and
// `factorial`. What the file holds is checked before it is believed: that
// it is a run's results file (not optimize.h5 or a trajectory), of a
// format this reader knows, complete, and that every dataset has the type
// and shape the experiment implies; a read HDF5 refuses (a checksum that
// does not match) is an error naming the file and the dataset.
namespace hopperlab {

namespace {

using namespace hdf5;

// Why the HDF5 call that just failed did, from HDF5's error stack (its
// innermost entry): a Fletcher32 checksum (format 3) or a metadata checksum
// that does not match means the bytes on the disk changed.
std::string readFailure() {
    std::vector<std::string> descriptions;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
            static_cast<std::vector<std::string>*>(data)->push_back(e->desc ? e->desc : "");
            return 0;
        },
        &descriptions);
    for (std::string d : descriptions) {
        std::transform(d.begin(), d.end(), d.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (d.find("checksum") != std::string::npos) return "checksum mismatch (the file is damaged)";
    }
    return descriptions.empty() ? "HDF5 cannot read it" : "HDF5 cannot read it (" + descriptions.front() + ")";
}

// Every error about one object of the file: "cannot read FILE: OBJECT: reason".
[[noreturn]] void refuse(const std::string& fileName, const std::string& object, const std::string& reason) {
    throw std::runtime_error("cannot read " + fileName + ": " + object + ": " + reason);
}

void readChecked(herr_t status, const std::string& fileName, const std::string& object) {
    if (status < 0) refuse(fileName, object, readFailure());
}

// An HDF5 handle the reader opened, closed on scope exit; a failure to open
// names the file and the object.
Handle opened(hid_t id, herr_t (*close)(hid_t), const std::string& fileName, const std::string& object) {
    if (id < 0) refuse(fileName, object, readFailure());
    return Handle(id, close, object.c_str());
}

std::string shapeText(const std::vector<hsize_t>& shape) {
    std::string text = "[";
    for (std::size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
    return text + "]";
}

const char* classText(H5T_class_t c) {
    switch (c) {
        case H5T_INTEGER: return "integers";
        case H5T_FLOAT: return "floating-point numbers";
        case H5T_STRING: return "text";
        default: return "neither numbers nor text";
    }
}

// Opens the dataset at `path` and checks that it has `shape` (the points,
// samples and snapshots of the stored experiment) and holds numbers
// (`text` false: integers or floating point, which HDF5 converts) or
// variable-length text.
Handle openDataset(hid_t file, const std::string& path, const std::string& fileName,
                   const std::vector<hsize_t>& shape, bool text) {
    if (H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0)
        refuse(fileName, path, "missing (an incomplete file, or not a hopperlab results file)");
    Handle set = opened(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, fileName, path);
    Handle space = opened(H5Dget_space(set.id), H5Sclose, fileName, path);
    std::vector<hsize_t> dims(std::size_t(std::max(0, H5Sget_simple_extent_ndims(space.id))));
    H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
    if (dims != shape)
        refuse(fileName, path, "shape " + shapeText(dims) + ", expected " + shapeText(shape) +
                                   " (from the points, samples and snapshots of the stored experiment)");
    Handle type = opened(H5Dget_type(set.id), H5Tclose, fileName, path);
    const H5T_class_t c = H5Tget_class(type.id);
    if (text && (c != H5T_STRING || H5Tis_variable_str(type.id) <= 0))
        refuse(fileName, path, std::string("holds ") + classText(c) + ", expected variable-length text");
    if (!text && c != H5T_INTEGER && c != H5T_FLOAT)
        refuse(fileName, path, std::string("holds ") + classText(c) + ", expected numbers");
    return set;
}

std::size_t countOf(const std::vector<hsize_t>& shape) {
    std::size_t n = 1;
    for (hsize_t d : shape) n *= std::size_t(d);
    return n;
}

// A dataset of numbers read as `memType` into T (double, long long, uint64).
template <typename T>
std::vector<T> readNumbers(hid_t file, const std::string& path, const std::string& fileName,
                           const std::vector<hsize_t>& shape, hid_t memType) {
    Handle set = openDataset(file, path, fileName, shape, false);
    std::vector<T> v(countOf(shape));
    if (!v.empty()) readChecked(H5Dread(set.id, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), fileName, path);
    return v;
}

std::vector<double> readDoubles(hid_t file, const std::string& path, const std::string& fileName,
                                const std::vector<hsize_t>& shape) {
    return readNumbers<double>(file, path, fileName, shape, H5T_NATIVE_DOUBLE);
}

std::vector<std::string> readStrings(hid_t file, const std::string& path, const std::string& fileName,
                                     const std::vector<hsize_t>& shape) {
    Handle set = openDataset(file, path, fileName, shape, true);
    Handle type = opened(H5Dget_type(set.id), H5Tclose, fileName, path);
    Handle space = opened(H5Dget_space(set.id), H5Sclose, fileName, path);
    std::vector<char*> text(countOf(shape), nullptr);
    Handle memType(H5Tcopy(H5T_C_S1), H5Tclose, path.c_str());
    check(H5Tset_size(memType.id, H5T_VARIABLE), path);
    check(H5Tset_cset(memType.id, H5Tget_cset(type.id)), path);  // HDF5 converts no character set
    if (!text.empty())
        readChecked(H5Dread(set.id, memType.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), fileName, path);
    std::vector<std::string> v;
    for (char* t : text) v.emplace_back(t ? t : "");
    H5Dvlen_reclaim(memType.id, space.id, H5P_DEFAULT, text.data());
    return v;
}

// A dataset of format 2 and later that format 1 may lack: required from
// format 2 on, else read when present (empty when not).
template <typename T>
std::vector<T> readSince2(hid_t file, const std::string& path, const std::string& fileName,
                          const std::vector<hsize_t>& shape, hid_t memType, long long format) {
    if (format < 2 && H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) return {};
    return readNumbers<T>(file, path, fileName, shape, memType);
}

// A root attribute of numbers (int64 or double in the file), or `missing`
// when there is none of that name.
double readOptionalNumberAttribute(hid_t object, const char* name, double missing, const std::string& fileName) {
    if (H5Aexists(object, name) <= 0) return missing;
    const std::string what = std::string("attribute ") + name;
    Handle attr = opened(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, fileName, what);
    Handle type = opened(H5Aget_type(attr.id), H5Tclose, fileName, what);
    Handle space = opened(H5Aget_space(attr.id), H5Sclose, fileName, what);
    const H5T_class_t c = H5Tget_class(type.id);
    if ((c != H5T_INTEGER && c != H5T_FLOAT) || H5Sget_simple_extent_npoints(space.id) != 1)
        refuse(fileName, what, std::string("holds ") + classText(c) + ", expected one number");
    double value = missing;
    readChecked(H5Aread(attr.id, H5T_NATIVE_DOUBLE, &value), fileName, what);
    return value;
}

std::string readStringAttribute(hid_t object, const char* name, const std::string& fileName) {
    const std::string what = std::string("attribute ") + name;
    if (H5Aexists(object, name) <= 0) refuse(fileName, what, "missing");
    Handle attr = opened(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, fileName, what);
    Handle type = opened(H5Aget_type(attr.id), H5Tclose, fileName, what);
    if (H5Tget_class(type.id) != H5T_STRING)
        refuse(fileName, what, std::string("holds ") + classText(H5Tget_class(type.id)) + ", expected text");
    Handle memType(H5Tcopy(H5T_C_S1), H5Tclose, name);
    check(H5Tset_cset(memType.id, H5Tget_cset(type.id)), name);
    if (H5Tis_variable_str(type.id) > 0) {  // format 2
        check(H5Tset_size(memType.id, H5T_VARIABLE), name);
        char* text = nullptr;
        readChecked(H5Aread(attr.id, memType.id, &text), fileName, what);
        std::string value = text ? text : "";
        H5free_memory(text);
        return value;
    }
    // Format 1 wrote fixed-length ASCII.
    std::string value(H5Tget_size(type.id), '\0');
    check(H5Tset_size(memType.id, value.size()), name);
    readChecked(H5Aread(attr.id, memType.id, value.data()), fileName, what);
    value.resize(std::strlen(value.c_str()));
    return value;
}

// What the root says the file is. optimize.h5 shares most of the layout
// (format_version, complete, experiment, /flowrate/samples) but not its
// meaning, and an H5MD trajectory holds no run's numbers: each is named.
void refuseOtherFiles(hid_t file, const std::string& path) {
    if (H5Aexists(file, "verdict") > 0 && H5Aexists(file, "budget") > 0)
        throw std::runtime_error(path + ": is an optimize file written by hopperlab optimize, not a run's results file");
    if (H5Lexists(file, "h5md", H5P_DEFAULT) > 0)
        throw std::runtime_error(path + ": is an H5MD trajectory written by hopperlab, not a run's results file");
    if (H5Aexists(file, "experiment") <= 0)
        throw std::runtime_error(path + ": is not a hopperlab results file (it has no root attribute 'experiment')");
}

// The file's format: 1 (no `format_version`; hopperlab 0.15 and earlier)
// up to kResultsFormatVersion; a later one, written by a newer hopperlab,
// may mean something this one would misread.
long long formatVersion(hid_t file, const std::string& path) {
    const double version = readOptionalNumberAttribute(file, "format_version", 1.0, path);
    if (version != std::floor(version) || version < 2.0 || version > double(kResultsFormatVersion)) {
        char text[32];
        std::snprintf(text, sizeof text, "%g", version);
        throw std::runtime_error(path + ": format_version " + text + " is not one this hopperlab reads (it reads 2 to " +
                                 std::to_string(kResultsFormatVersion) +
                                 " and format 1, which has no format_version; a newer hopperlab may read it)");
    }
    return (long long)version;
}

// `complete` = 1 is the writer's last attribute: without it the run that
// wrote the file did not finish it.
void refuseIncomplete(hid_t file, const std::string& path) {
    if (readOptionalNumberAttribute(file, "complete", 0.0, path) != 1.0)
        throw std::runtime_error(path + ": not a complete hopperlab results file (no root attribute 'complete' = 1: "
                                        "the run that wrote it did not finish)");
}

}  // namespace

StoredResults readResults(const std::string& path) {
    initHdf5();
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) throw std::runtime_error(path + ": cannot open as an HDF5 results file");
    Handle file(id, H5Fclose, path.c_str());
    refuseOtherFiles(file.id, path);
    const long long format = H5Aexists(file.id, "format_version") > 0 ? formatVersion(file.id, path) : 1;
    refuseIncomplete(file.id, path);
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
    // The shapes the stored experiment implies: [P], [P, S], [P, S, K] and [K].
    const hsize_t points = hsize_t(r.points), samples = hsize_t(r.samples), snapshots = hsize_t(r.snapshots);
    const std::vector<hsize_t> P{points}, PS{points, samples}, PSK{points, samples, snapshots}, K{snapshots};
    r.flowrateMean = readDoubles(file.id, "/flowrate/mean", path, P);
    r.flowrateStderr = readDoubles(file.id, "/flowrate/stderr", path, P);
    r.flowrateSamples = readDoubles(file.id, "/flowrate/samples", path, PS);
    r.aperture = readDoubles(file.id, "/aperture", path, P);
    // Files written before thick walls have no clear aperture: NaN there.
    r.clearAperture = readSince2<double>(file.id, "/aperture_clear", path, P, H5T_NATIVE_DOUBLE, format);
    if (r.clearAperture.empty()) r.clearAperture.assign(P[0], NAN);
    r.apertureOverD = readDoubles(file.id, "/aperture_over_d", path, P);
    r.bandDensity = readDoubles(file.id, "/band/density", path, PSK);
    r.bandVelocity = readDoubles(file.id, "/band/velocity", path, PSK);
    r.bandDensityMean = readDoubles(file.id, "/band/density_mean", path, P);
    r.bandVelocityMean = readDoubles(file.id, "/band/velocity_mean", path, P);
    r.hydrodynamicFlowrate = readDoubles(file.id, "/band/J", path, P);
    for (double f : readDoubles(file.id, "/samples/failed", path, PS)) r.failed.push_back(f != 0.0 ? 1 : 0);
    r.failure = readStrings(file.id, "/samples/failure", path, PS);
    r.seeds = readSince2<std::uint64_t>(file.id, "/samples/seed", path, PS, H5T_NATIVE_UINT64, format);
    r.snapshotTimes = readSince2<double>(file.id, "/snapshot", path, K, H5T_NATIVE_DOUBLE, format);
    r.refillsAtSnapshot = readSince2<long long>(file.id, "/samples/refills", path, PSK, H5T_NATIVE_LLONG, format);
    r.wallSeconds = readOptionalNumberAttribute(file.id, "wall_seconds", NAN, path);
    r.jobs = int(readOptionalNumberAttribute(file.id, "jobs", 0.0, path));
    r.sampleWallSeconds = readSince2<double>(file.id, "/timing/wall_seconds", path, PS, H5T_NATIVE_DOUBLE, format);
    return r;
}

}  // namespace hopperlab
