// H5MD 1.1 (nongnu.org/h5md), laid out as LAMMPS's `dump h5md` lays it
// out, for h5py, pyh5md and other H5MD-aware readers:
//
//   /h5md                  version [1, 1]; author (name), creator (name, version):
//                          fixed-length strings, as the specification asks
//   /h5md/modules/units    version [1, 0], system "SI": the units module
//   /particles/all/box     dimension 2, boundary ["none", "periodic"] (fixed-length
//                          strings); edges: time-dependent, value [F][2] = [Lx, Ly] (m)
//   /particles/all/position          step [F], time [F] (s), value [F][N][2] (m)
//   /particles/all/velocity          value [F][N][2] (m s-1)
//   /particles/all/angular_velocity  value [F][N] (rad s-1, counter-clockwise)
//   /particles/all/image             value [F][N][2]: periods crossed (x: always 0; y: net,
//                                    so the unwrapped position is position + image * edges)
//   /particles/all/id                [N]: 0 to N-1, the row's disc in every frame
//   /particles/all/species           [N]: 1 for every disc (one material)
//   /particles/all/mass              [N] (kg)
//   /particles/all/radius            [N] (m)
//   /parameters            point, sample, seed, point_label, dt, experiment (YAML)
//
// Rows are in id order (Trajectory.h), as LAMMPS sorts them, so id,
// species, mass and radius, which never change, are time-independent
// elements. Every time-dependent element, the box's edges included, shares
// position's step and time (hard links, as H5MD asks of box and image).
// Units are the units module's: a variable-length ASCII `unit` attribute on
// each value and time dataset. The root carries results.h5's provenance
// attributes. Frames are appended as the sample runs (chunks of one
// frame), so a long trajectory never sits in memory.
//
// The box stays 2-D (dimension 2): the discs are 2-D, H5MD allows any
// dimension, and LAMMPS's own H5MD dump of a 2-D run says 2 as well.
// MDAnalysis's H5MD reader refuses a dimension other than 3, and OVITO and
// VMD have no H5MD reader: they read `format: lammps` (or extxyz) instead.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <mutex>
#include <optional>

#include "results/Hdf5Writing.h"
#include "results/Trajectory.h"

namespace hopperlab {

namespace {

using hdf5::check;
using hdf5::Handle;

// HDF5 (Debian's build) is not thread-safe, and trajectories are written
// from the sample threads: one lock around every HDF5 call in this file.
// Nothing else in hopperlab calls HDF5 while samples run.
std::mutex& hdf5Lock() {
    static std::mutex lock;
    return lock;
}

void integerAttribute32(hid_t object, const char* name, int value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, name);
    Handle attr(H5Acreate2(object, name, H5T_STD_I32LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    check(H5Awrite(attr.id, H5T_NATIVE_INT, &value), name);
}

void integerArrayAttribute(hid_t object, const char* name, const std::vector<int>& values) {
    const hsize_t n = values.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, name);
    Handle attr(H5Acreate2(object, name, H5T_STD_I32LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    check(H5Awrite(attr.id, H5T_NATIVE_INT, values.data()), name);
}

// A fixed-length ASCII string type of `size` bytes, the terminating null included.
Handle fixedStringType(std::size_t size) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    check(H5Tset_size(type.id, std::max<std::size_t>(size, 1)), "string type");
    check(H5Tset_strpad(type.id, H5T_STR_NULLTERM), "string type");
    check(H5Tset_cset(type.id, H5T_CSET_ASCII), "string type");
    return type;
}

// H5MD's author, creator and boundary attributes: fixed-length strings
// (scalar for one value, rank 1 for several).
void fixedStringAttribute(hid_t object, const char* name, const std::vector<std::string>& values, bool scalar) {
    std::size_t size = 1;
    for (const std::string& v : values) size = std::max(size, v.size() + 1);
    Handle type = fixedStringType(size);
    const hsize_t n = values.size();
    Handle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose, name);
    Handle attr(H5Acreate2(object, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    std::vector<char> text(size * values.size(), '\0');
    for (std::size_t k = 0; k < values.size(); ++k) std::copy(values[k].begin(), values[k].end(), &text[k * size]);
    check(H5Awrite(attr.id, type.id, text.data()), name);
}

// The units module's attributes (`unit`, `system`): scalar, variable-length, ASCII.
void unitsModuleString(hid_t object, const char* name, const char* value) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    check(H5Tset_size(type.id, H5T_VARIABLE), "string type");
    check(H5Tset_cset(type.id, H5T_CSET_ASCII), "string type");
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, name);
    Handle attr(H5Acreate2(object, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    check(H5Awrite(attr.id, type.id, &value), name);
}

Handle group(hid_t parent, const char* path) {
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property");
    check(H5Pset_create_intermediate_group(lcpl.id, 1), path);
    return Handle(H5Gcreate2(parent, path, lcpl.id, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, path);
}

// A dataset of `frame` shape per frame and no frame yet: [0, frame...],
// unlimited along the first axis, one frame per chunk.
Handle growing(hid_t file, const std::string& path, hid_t type, const std::vector<hsize_t>& frame) {
    std::vector<hsize_t> now{0}, most{H5S_UNLIMITED}, chunk{frame.empty() ? hsize_t(1024) : hsize_t(1)};
    for (hsize_t n : frame) now.push_back(n), most.push_back(n), chunk.push_back(std::max<hsize_t>(n, 1));
    Handle space(H5Screate_simple(int(now.size()), now.data(), most.data()), H5Sclose, path.c_str());
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "dataset property");
    check(H5Pset_chunk(dcpl.id, int(chunk.size()), chunk.data()), path);
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property");
    check(H5Pset_create_intermediate_group(lcpl.id, 1), path);
    return Handle(H5Dcreate2(file, path.c_str(), type, space.id, lcpl.id, dcpl.id, H5P_DEFAULT), H5Dclose,
                  path.c_str());
}

// A time-independent element: one value per disc, written once.
void perDisc(hid_t file, const std::string& path, hid_t type, hid_t memoryType, const void* data, std::size_t n,
             const char* unit) {
    const hsize_t size = n;
    Handle space(H5Screate_simple(1, &size, nullptr), H5Sclose, path.c_str());
    Handle set(H5Dcreate2(file, path.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
               path.c_str());
    check(H5Dwrite(set.id, memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path);
    if (unit) unitsModuleString(set.id, "unit", unit);
}

// Appends one frame (`data`, frame-shaped) at index `at` of a growing dataset.
void append(hid_t set, const std::string& what, hsize_t at, hid_t memoryType, const void* data) {
    Handle file(H5Dget_space(set), H5Sclose, what.c_str());
    const int rank = H5Sget_simple_extent_ndims(file.id);
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(file.id, dims.data(), nullptr);
    dims[0] = at + 1;
    check(H5Dset_extent(set, dims.data()), what);
    Handle grown(H5Dget_space(set), H5Sclose, what.c_str());
    std::vector<hsize_t> start(std::size_t(rank), 0), count = dims;
    start[0] = at;
    count[0] = 1;
    check(H5Sselect_hyperslab(grown.id, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), what);
    Handle memory(H5Screate_simple(rank, count.data(), nullptr), H5Sclose, what.c_str());
    check(H5Dwrite(set, memoryType, memory.id, grown.id, H5P_DEFAULT, data), what);
}

class H5mdWriter final : public TrajectoryWriter {
public:
    H5mdWriter(const std::string& path, const TrajectoryHeader& h)
        : path_(path), edges_{h.boxWidth, h.boxHeight} {
        std::lock_guard<std::mutex> lock(hdf5Lock());
        hdf5::initHdf5();
        try {
            file_.emplace(H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, path.c_str());
            const hid_t f = file_->id;
            hdf5::provenanceAttributes(f, h.provenance);
            metadata(f, h.provenance.version);
            {
                Handle box = group(f, "particles/all/box");
                integerAttribute32(box.id, "dimension", 2);
                fixedStringAttribute(box.id, "boundary", {"none", "periodic"}, false);
            }
            {
                Handle parameters = group(f, "parameters");
                hdf5::integerAttribute(parameters.id, "point", h.point);
                hdf5::integerAttribute(parameters.id, "sample", h.sample);
                hdf5::unsignedAttribute(parameters.id, "seed", h.seed);
                hdf5::stringAttribute(parameters.id, "point_label", h.pointLabel);
                hdf5::numberAttribute(parameters.id, "dt", h.dt);
                hdf5::stringAttribute(parameters.id, "experiment", h.experimentYaml);
            }
        } catch (...) {
            file_.reset();
            ::unlink(path.c_str());
            throw;
        }
    }

    ~H5mdWriter() override {
        std::lock_guard<std::mutex> lock(hdf5Lock());
        sets_.clear();
        file_.reset();
    }

    void write(const TrajectoryFrame& f) override {
        std::lock_guard<std::mutex> lock(hdf5Lock());
        const hid_t file = file_->id;
        if (sets_.empty()) create(file, f);
        if (f.size() != particles_)
            throw std::runtime_error("cannot write " + path_ + ": " + std::to_string(f.size()) +
                                     " discs in a frame of a trajectory of " + std::to_string(particles_));
        const std::size_t n = f.size();
        pairs_.resize(2 * n);
        for (std::size_t i = 0; i < n; ++i) pairs_[2 * i] = f.x[i], pairs_[2 * i + 1] = f.y[i];
        append(sets_[Position].id, path_ + " position", frames_, H5T_NATIVE_DOUBLE, pairs_.data());
        for (std::size_t i = 0; i < n; ++i) pairs_[2 * i] = f.vx[i], pairs_[2 * i + 1] = f.vy[i];
        append(sets_[Velocity].id, path_ + " velocity", frames_, H5T_NATIVE_DOUBLE, pairs_.data());
        append(sets_[AngularVelocity].id, path_ + " angular_velocity", frames_, H5T_NATIVE_DOUBLE, f.omega.data());
        images_.assign(2 * n, 0);
        for (std::size_t i = 0; i < n; ++i) images_[2 * i + 1] = f.image[i];
        append(sets_[Image].id, path_ + " image", frames_, H5T_NATIVE_INT32, images_.data());
        append(sets_[Edges].id, path_ + " box edges", frames_, H5T_NATIVE_DOUBLE, edges_);
        const long long step = f.step;
        append(sets_[Step].id, path_ + " step", frames_, H5T_NATIVE_LLONG, &step);
        append(sets_[Time].id, path_ + " time", frames_, H5T_NATIVE_DOUBLE, &f.time);
        ++frames_;
    }

    void close() override {
        {
            std::lock_guard<std::mutex> lock(hdf5Lock());
            sets_.clear();
            Handle file = std::move(*file_);
            file_.reset();
            try {
                hdf5::closeChecked(file);
            } catch (const std::exception& e) {
                throw std::runtime_error("cannot write " + path_ + ": " + e.what());
            }
        }
        // HDF5 closes without fsync: the file reaches the disk here.
        const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
        int error = fd < 0 ? errno : (::fsync(fd) != 0 ? errno : 0);
        if (fd >= 0) ::close(fd);
        if (error != 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(error));
    }

private:
    // The growing datasets, in sets_.
    enum Set { Position, Velocity, AngularVelocity, Image, Edges, Step, Time };

    // /h5md: the specification's version, who ran it, what wrote it, the units module.
    static void metadata(hid_t file, const std::string& version) {
        Handle h5md = group(file, "h5md");
        integerArrayAttribute(h5md.id, "version", {1, 1});
        Handle author = group(h5md.id, "author");
        const char* user = std::getenv("USER");
        fixedStringAttribute(author.id, "name", {user && *user ? user : "unknown"}, true);
        Handle creator = group(h5md.id, "creator");
        fixedStringAttribute(creator.id, "name", {"hopperlab"}, true);
        fixedStringAttribute(creator.id, "version", {version}, true);
        Handle units = group(h5md.id, "modules/units");
        integerArrayAttribute(units.id, "version", {1, 0});
        unitsModuleString(units.id, "system", "SI");
    }

    // The elements, at the first frame (which fixes N): the time-dependent
    // ones empty, the time-independent ones written.
    void create(hid_t file, const TrajectoryFrame& f) {
        const hsize_t n = f.size();
        particles_ = f.size();
        struct Element {
            const char* path;
            hid_t type;
            std::vector<hsize_t> frame;
            const char* unit;
        };
        const Element elements[] = {{"particles/all/position", H5T_IEEE_F64LE, {n, 2}, "m"},
                                    {"particles/all/velocity", H5T_IEEE_F64LE, {n, 2}, "m s-1"},
                                    {"particles/all/angular_velocity", H5T_IEEE_F64LE, {n}, "rad s-1"},
                                    {"particles/all/image", H5T_STD_I32LE, {n, 2}, nullptr},
                                    {"particles/all/box/edges", H5T_IEEE_F64LE, {2}, "m"}};
        for (const Element& e : elements) {
            Handle value = growing(file, std::string(e.path) + "/value", e.type, e.frame);
            if (e.unit) unitsModuleString(value.id, "unit", e.unit);
            sets_.push_back(std::move(value));
        }
        sets_.push_back(growing(file, "particles/all/position/step", H5T_STD_I64LE, {}));
        Handle time = growing(file, "particles/all/position/time", H5T_IEEE_F64LE, {});
        unitsModuleString(time.id, "unit", "s");
        sets_.push_back(std::move(time));
        for (const Element& e : elements) {
            if (std::strcmp(e.path, "particles/all/position") == 0) continue;
            for (const char* shared : {"step", "time"}) {
                const std::string to = std::string(e.path) + "/" + shared;
                check(H5Lcreate_hard(file, (std::string("particles/all/position/") + shared).c_str(), file,
                                     to.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                      to);
            }
        }
        const std::vector<std::int32_t> species(f.size(), 1);
        perDisc(file, "particles/all/id", H5T_STD_I64LE, H5T_NATIVE_INT64, f.id.data(), f.size(), nullptr);
        perDisc(file, "particles/all/species", H5T_STD_I32LE, H5T_NATIVE_INT32, species.data(), f.size(), nullptr);
        perDisc(file, "particles/all/mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f.mass.data(), f.size(), "kg");
        perDisc(file, "particles/all/radius", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f.radius.data(), f.size(), "m");
    }

    std::string path_;
    double edges_[2];
    std::optional<Handle> file_;
    std::vector<Handle> sets_;  // indexed by Set
    std::size_t particles_ = 0;
    hsize_t frames_ = 0;
    std::vector<double> pairs_;
    std::vector<std::int32_t> images_;
};

}  // namespace

std::unique_ptr<TrajectoryWriter> openH5mdTrajectory(const std::string& path, const TrajectoryHeader& header) {
    return std::make_unique<H5mdWriter>(path, header);
}

}  // namespace hopperlab
