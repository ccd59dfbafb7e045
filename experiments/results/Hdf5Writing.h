#pragma once
// Writing HDF5 files: the handful of helpers results.h5 (ResultsFile.cpp),
// optimize.h5 (OptimizeFile.cpp) and the H5MD trajectories
// (H5mdTrajectory.cpp) share. Only results/ includes it (the layering
// check says so): everything else in hopperlab stays free of HDF5.
#include <hdf5.h>
#include <hdf5_hl.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "execution/Provenance.h"

namespace hopperlab::hdf5 {

// Once per process, before any other HDF5 call: errors become exceptions
// with our text, and HDF5 does not close files at exit. A write that failed
// (a full disk) can leave a dataset HDF5 cannot close; its exit-time
// cleanup then crashes (HDF5 1.10), turning exit code 1 into a segfault.
inline void initHdf5() {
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
inline std::string systemReason() {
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
    Handle(Handle&& other) noexcept : id(other.id), close(other.close) { other.id = -1; }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
};

// Closes `handle` now and throws if closing failed: closing a file is
// HDF5's last write, whose failure the destructor would swallow.
inline void closeChecked(Handle& handle) {
    const herr_t closed = handle.close(handle.id);
    handle.id = -1;
    if (closed < 0) throw std::runtime_error("HDF5: cannot close the file" + systemReason());
}

inline void check(herr_t status, const std::string& what) {
    if (status < 0) throw std::runtime_error("HDF5: cannot write " + what + systemReason());
}

// Every text is a variable-length UTF-8 string (what xarray and pandas
// read as str; h5py as str for an attribute, bytes for a dataset's values
// unless read through .asstr()).
inline Handle utf8StringType() {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    check(H5Tset_size(type.id, H5T_VARIABLE), "string type");
    check(H5Tset_cset(type.id, H5T_CSET_UTF8), "string type");
    return type;
}

inline void stringAttribute(hid_t object, const char* name, const std::string& value) {
    Handle type = utf8StringType();
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    Handle attr(H5Acreate2(object, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    const char* text = value.c_str();
    check(H5Awrite(attr.id, type.id, &text), name);
}

inline void numberAttribute(hid_t object, const char* name, double value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    Handle attr(H5Acreate2(object, name, H5T_IEEE_F64LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    check(H5Awrite(attr.id, H5T_NATIVE_DOUBLE, &value), name);
}

// Counts and flags (samples, jobs, complete, git_dirty) as 64-bit integers.
inline void integerAttribute(hid_t object, const char* name, long long value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    Handle attr(H5Acreate2(object, name, H5T_STD_I64LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    check(H5Awrite(attr.id, H5T_NATIVE_LLONG, &value), name);
}

// A 64-bit unsigned integer (a seed).
inline void unsignedAttribute(hid_t object, const char* name, std::uint64_t value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    Handle attr(H5Acreate2(object, name, H5T_STD_U64LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    check(H5Awrite(attr.id, H5T_NATIVE_UINT64, &value), name);
}

// One dimension of a dataset: its length and the dimension scale (a 1-D
// dataset, netCDF-4's coordinate variable) it is attached to, so xarray
// (engine h5netcdf) and netCDF tools name the axis ("point", "sample",
// "snapshot", "row").
struct Dim {
    hsize_t size;
    std::string scale;  // the scale's path
};

// The largest chunk written: a dataset bigger than this is split along its
// first dimension, so that a reader's chunk cache (1 MiB by default) holds one.
constexpr hsize_t kChunkBytes = hsize_t(1) << 20;

// How a dataset's raw data is stored: in chunks with HDF5's Fletcher32
// checksum, so that a flipped bit on the disk fails the read
// ("checksum mismatch") instead of reading as a number. The filter needs
// chunked storage, which a scalar or an empty dataset cannot have, and
// HDF5 refuses it on variable-length text (its chunks hold only references
// to the strings): those (the few scalars of /analysis, tables without
// rows, labels and failure messages) stay contiguous and unchecked.
inline Handle checksummedLayout(const std::vector<hsize_t>& shape, hid_t type, const std::string& path) {
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "dataset property");
    hsize_t rowBytes = H5Tget_size(type);
    for (std::size_t i = 1; i < shape.size(); ++i) rowBytes *= shape[i];
    if (shape.empty() || rowBytes == 0 || shape[0] == 0 || H5Tis_variable_str(type) > 0) return dcpl;
    std::vector<hsize_t> chunk = shape;
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(shape[0], kChunkBytes / rowBytes));
    check(H5Pset_chunk(dcpl.id, int(chunk.size()), chunk.data()), path + " (chunks)");
    check(H5Pset_fletcher32(dcpl.id), path + " (checksum)");
    return dcpl;
}

// The file's creation properties: the chunk index's B-tree nodes at their
// smallest (HDF5's default sizes each for 64 chunks, 2 KiB per dataset;
// ours hold one or a few), so the checksums cost no more than a few bytes
// per dataset.
inline Handle fileCreation() {
    Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "file property");
    check(H5Pset_istore_k(fcpl.id, 1), "file property (chunk index)");
    return fcpl;
}

// Creates a dataset of `type` with `dims` (none: a scalar), with
// intermediate groups and checksummed chunks (checksummedLayout), and
// attaches each dimension to its scale.
inline Handle createDataset(hid_t file, const std::string& path, hid_t type, const std::vector<Dim>& dims) {
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property");
    check(H5Pset_create_intermediate_group(lcpl.id, 1), path);
    std::vector<hsize_t> shape;
    for (const Dim& d : dims) shape.push_back(d.size);
    Handle space(shape.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(int(shape.size()), shape.data(), nullptr),
                 H5Sclose, path.c_str());
    Handle dcpl = checksummedLayout(shape, type, path);
    Handle set(H5Dcreate2(file, path.c_str(), type, space.id, lcpl.id, dcpl.id, H5P_DEFAULT), H5Dclose,
               path.c_str());
    for (std::size_t i = 0; i < dims.size(); ++i) {
        if (dims[i].scale == path) continue;  // the scale itself
        Handle scale(H5Dopen2(file, dims[i].scale.c_str(), H5P_DEFAULT), H5Dclose, dims[i].scale.c_str());
        check(H5DSattach_scale(set.id, scale.id, unsigned(i)), path + " (dimension " + dims[i].scale + ")");
    }
    return set;
}

// CF's long_name of a dataset, for axis labels: its description's first
// clause, up to the first "; " or ": " outside parentheses ("mean flowrate
// over the valid samples"; "the discharge curve N(t)").
inline std::string longNameOf(const std::string& description) {
    int depth = 0;
    for (std::size_t i = 0; i + 1 < description.size(); ++i) {
        const char ch = description[i];
        depth += ch == '(' ? 1 : ch == ')' ? -1 : 0;
        if (depth == 0 && (ch == ';' || ch == ':') && description[i + 1] == ' ') return description.substr(0, i);
    }
    return description;
}

// A dataset's `description`, and its CF `long_name`: `longName`, or the
// description's first clause.
inline void describe(hid_t set, const std::string& description, const char* longName = nullptr) {
    stringAttribute(set, "description", description);
    stringAttribute(set, "long_name", longName ? std::string(longName) : longNameOf(description));
}

// A dataset of doubles (NaN where the description says what it means).
inline void doubles(hid_t file, const std::string& path, const std::vector<Dim>& dims,
                    const std::vector<double>& data, const char* units, const char* description,
                    const char* longName = nullptr) {
    Handle set = createDataset(file, path, H5T_IEEE_F64LE, dims);
    if (!data.empty()) check(H5Dwrite(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), path);
    stringAttribute(set.id, "units", units);
    describe(set.id, description, longName);
}

// A dataset of signed 64-bit integers (counts, indices).
inline void integers(hid_t file, const std::string& path, const std::vector<Dim>& dims,
                     const std::vector<long long>& data, const char* units, const char* description) {
    Handle set = createDataset(file, path, H5T_STD_I64LE, dims);
    if (!data.empty()) check(H5Dwrite(set.id, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), path);
    stringAttribute(set.id, "units", units);
    describe(set.id, description);
}

// A dataset of yes/no flags: 8-bit integers 0 and 1, with CF's
// flag_values/flag_meanings ("1" is `meaning`).
inline void flags(hid_t file, const std::string& path, const std::vector<Dim>& dims, const std::vector<bool>& data,
                  const char* meaning, const char* description) {
    Handle set = createDataset(file, path, H5T_STD_I8LE, dims);
    std::vector<signed char> bytes(data.begin(), data.end());
    if (!bytes.empty()) check(H5Dwrite(set.id, H5T_NATIVE_SCHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), path);
    {
        Handle space(H5Screate_simple(1, std::vector<hsize_t>{2}.data(), nullptr), H5Sclose, "flag values");
        Handle attr(H5Acreate2(set.id, "flag_values", H5T_STD_I8LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                    "flag_values");
        const signed char values[2] = {0, 1};
        check(H5Awrite(attr.id, H5T_NATIVE_SCHAR, values), path + " flag_values");
    }
    stringAttribute(set.id, "flag_meanings", std::string("no ") + meaning);
    describe(set.id, description);
}

// A dataset of unsigned 64-bit integers (seeds).
inline void unsignedIntegers(hid_t file, const std::string& path, const std::vector<Dim>& dims,
                             const std::vector<std::uint64_t>& data, const char* description) {
    Handle set = createDataset(file, path, H5T_STD_U64LE, dims);
    if (!data.empty()) check(H5Dwrite(set.id, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), path);
    describe(set.id, description);
}

inline void strings(hid_t file, const std::string& path, const std::vector<Dim>& dims,
                    const std::vector<std::string>& values, const char* description) {
    Handle type = utf8StringType();
    Handle set = createDataset(file, path, type.id, dims);
    std::vector<const char*> ptrs;
    for (const std::string& s : values) ptrs.push_back(s.c_str());
    if (!ptrs.empty()) check(H5Dwrite(set.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), path);
    describe(set.id, description);
}

// A dimension scale of `values` at `path` (named by its last component),
// e.g. /snapshot holding each band snapshot's time; returns the Dim.
inline Dim valueScale(hid_t file, const std::string& path, const std::vector<double>& values, const char* units,
                      const char* description) {
    const Dim d{hsize_t(values.size()), path};
    doubles(file, path, {d}, values, units, description);
    Handle set(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, path.c_str());
    check(H5DSset_scale(set.id, path.substr(path.rfind('/') + 1).c_str()), path + " (scale)");
    return d;
}

// A dimension scale of the indices 0 .. n - 1 (a point, a sample, a row).
inline Dim indexScale(hid_t file, const std::string& path, hsize_t n, const char* description) {
    const Dim d{n, path};
    std::vector<long long> index;
    for (hsize_t k = 0; k < n; ++k) index.push_back((long long)k);
    integers(file, path, {d}, index, "1", description);
    Handle set(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, path.c_str());
    check(H5DSset_scale(set.id, path.substr(path.rfind('/') + 1).c_str()), path + " (scale)");
    return d;
}

inline void groupDescription(hid_t file, const std::string& path, const std::string& description) {
    Handle group(H5Gopen2(file, path.c_str(), H5P_DEFAULT), H5Gclose, path.c_str());
    stringAttribute(group.id, "description", description);
}

// One column of a table whose rows are `rows`: `get` (a data member, a
// const member function or a lambda) of every row, as T, the element type
// the dataset helpers above take.
template <class T, class Rows, class Get>
std::vector<T> column(const Rows& rows, Get get) {
    std::vector<T> values;
    values.reserve(rows.size());
    for (const auto& row : rows) values.push_back(static_cast<T>(std::invoke(get, row)));
    return values;
}

// The build and run that wrote a file (Provenance.h), as root attributes.
inline void provenanceAttributes(hid_t file, const Provenance& p) {
    stringAttribute(file, "hopperlab_version", p.version);
    stringAttribute(file, "git_commit", p.commit);
    integerAttribute(file, "git_dirty", p.dirty ? 1 : 0);
    stringAttribute(file, "compiler", p.compiler);
    stringAttribute(file, "build_type", p.buildType);
    stringAttribute(file, "build_flags", p.flags);
    integerAttribute(file, "mpi", p.mpi ? 1 : 0);
    stringAttribute(file, "created", p.created);
    stringAttribute(file, "host", p.host);
    stringAttribute(file, "command_line", p.commandLine);
}

// Writes a whole HDF5 file through `write` into path + ".partial",
// closes it with its last write checked, syncs it to disk and returns the
// partial file's name, for commitResults (ResultsFile.h) to rename into
// place. On any failure the partial file is removed and the error reads
// "cannot write PATH: reason; PATH is left as it was". Defined in
// ResultsFile.cpp; results.h5 and optimize.h5 are both written through it.
std::string writePartialFile(const std::string& path, const std::function<void(hid_t file)>& write);

}  // namespace hopperlab::hdf5
