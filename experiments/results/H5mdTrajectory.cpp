// H5MD 1.1 (nongnu.org/h5md), the HDF5 layout LAMMPS's `dump h5md` writes
// and OVITO, MDAnalysis and pyh5md read:
//
//   /h5md                  version [1, 1]; author (name), creator (name, version)
//   /particles/all/box     dimension 2, boundary ["none", "periodic"]; edges [Lx, Ly] in m
//   /particles/all/position          step [F], time [F] (s), value [F][N][2] (m)
//   /particles/all/velocity          value [F][N][2] (m s-1)
//   /particles/all/angular_velocity  value [F][N] (rad s-1, counter-clockwise)
//   /particles/all/radius            value [F][N] (m)
//   /particles/all/id                value [F][N]: the disc's identity across frames
//   /particles/all/image             value [F][N][2]: periods crossed (x: always 0; y: net,
//                                    so the unwrapped position is position + image * edges)
//   /parameters            point, sample, seed, point_label, dt, experiment (YAML)
//
// Every element shares position's step and time (hard links, as H5MD
// allows). Rows of a frame are in the engine's order, which changes; id
// says which disc each row is. The root carries results.h5's provenance
// attributes. Frames are appended as the sample runs (chunks of one frame),
// so a long trajectory never sits in memory.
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

void integerArrayAttribute(hid_t object, const char* name, const std::vector<int>& values) {
    const hsize_t n = values.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, name);
    Handle attr(H5Acreate2(object, name, H5T_STD_I32LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    check(H5Awrite(attr.id, H5T_NATIVE_INT, values.data()), name);
}

void stringArrayAttribute(hid_t object, const char* name, const std::vector<std::string>& values) {
    Handle type = hdf5::utf8StringType();
    const hsize_t n = values.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, name);
    Handle attr(H5Acreate2(object, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    std::vector<const char*> text;
    for (const std::string& v : values) text.push_back(v.c_str());
    check(H5Awrite(attr.id, type.id, text.data()), name);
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
    H5mdWriter(const std::string& path, const TrajectoryHeader& h) : path_(path) {
        std::lock_guard<std::mutex> lock(hdf5Lock());
        hdf5::initHdf5();
        try {
            file_.emplace(H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, path.c_str());
            const hid_t f = file_->id;
            hdf5::provenanceAttributes(f, h.provenance);
            {
                Handle h5md = group(f, "h5md");
                integerArrayAttribute(h5md.id, "version", {1, 1});
                Handle author = group(h5md.id, "author");
                const char* user = std::getenv("USER");
                hdf5::stringAttribute(author.id, "name", user && *user ? user : "unknown");
                Handle creator = group(h5md.id, "creator");
                hdf5::stringAttribute(creator.id, "name", "hopperlab");
                hdf5::stringAttribute(creator.id, "version", h.provenance.version);
            }
            {
                Handle box = group(f, "particles/all/box");
                integerAttribute32(box.id, "dimension", 2);
                stringArrayAttribute(box.id, "boundary", {"none", "periodic"});
                const hsize_t two = 2;
                Handle space(H5Screate_simple(1, &two, nullptr), H5Sclose, "box edges");
                Handle edges(H5Dcreate2(box.id, "edges", H5T_IEEE_F64LE, space.id, H5P_DEFAULT, H5P_DEFAULT,
                                        H5P_DEFAULT),
                             H5Dclose, "box edges");
                const double lengths[2] = {h.boxWidth, h.boxHeight};
                check(H5Dwrite(edges.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, lengths), "box edges");
                hdf5::stringAttribute(edges.id, "unit", "m");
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
        if (sets_.empty()) create(file, hsize_t(f.size()));
        if (f.size() != particles_)
            throw std::runtime_error("cannot write " + path_ + ": " + std::to_string(f.size()) +
                                     " discs in a frame of a trajectory of " + std::to_string(particles_));
        const std::size_t n = f.size();
        pairs_.resize(2 * n);
        for (std::size_t i = 0; i < n; ++i) pairs_[2 * i] = f.x[i], pairs_[2 * i + 1] = f.y[i];
        append(sets_[0].id, path_ + " position", frames_, H5T_NATIVE_DOUBLE, pairs_.data());
        for (std::size_t i = 0; i < n; ++i) pairs_[2 * i] = f.vx[i], pairs_[2 * i + 1] = f.vy[i];
        append(sets_[1].id, path_ + " velocity", frames_, H5T_NATIVE_DOUBLE, pairs_.data());
        append(sets_[2].id, path_ + " angular_velocity", frames_, H5T_NATIVE_DOUBLE, f.omega.data());
        append(sets_[3].id, path_ + " radius", frames_, H5T_NATIVE_DOUBLE, f.radius.data());
        append(sets_[4].id, path_ + " id", frames_, H5T_NATIVE_INT64, f.id.data());
        images_.assign(2 * n, 0);
        for (std::size_t i = 0; i < n; ++i) images_[2 * i + 1] = f.image[i];
        append(sets_[5].id, path_ + " image", frames_, H5T_NATIVE_INT32, images_.data());
        const long long step = f.step;
        append(sets_[6].id, path_ + " step", frames_, H5T_NATIVE_LLONG, &step);
        append(sets_[7].id, path_ + " time", frames_, H5T_NATIVE_DOUBLE, &f.time);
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
    static void integerAttribute32(hid_t object, const char* name, int value) {
        Handle space(H5Screate(H5S_SCALAR), H5Sclose, name);
        Handle attr(H5Acreate2(object, name, H5T_STD_I32LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
        check(H5Awrite(attr.id, H5T_NATIVE_INT, &value), name);
    }

    // The elements, at the first frame (which fixes N).
    void create(hid_t file, hsize_t n) {
        particles_ = std::size_t(n);
        struct Element {
            const char* name;
            hid_t type;
            std::vector<hsize_t> frame;
            const char* unit;
        };
        const Element elements[] = {{"position", H5T_IEEE_F64LE, {n, 2}, "m"},
                                    {"velocity", H5T_IEEE_F64LE, {n, 2}, "m s-1"},
                                    {"angular_velocity", H5T_IEEE_F64LE, {n}, "rad s-1"},
                                    {"radius", H5T_IEEE_F64LE, {n}, "m"},
                                    {"id", H5T_STD_I64LE, {n}, nullptr},
                                    {"image", H5T_STD_I32LE, {n, 2}, nullptr}};
        for (const Element& e : elements) {
            const std::string base = std::string("particles/all/") + e.name;
            Handle value = growing(file, base + "/value", e.type, e.frame);
            if (e.unit) hdf5::stringAttribute(value.id, "unit", e.unit);
            sets_.push_back(std::move(value));
        }
        sets_.push_back(growing(file, "particles/all/position/step", H5T_STD_I64LE, {}));
        Handle time = growing(file, "particles/all/position/time", H5T_IEEE_F64LE, {});
        hdf5::stringAttribute(time.id, "unit", "s");
        sets_.push_back(std::move(time));
        for (const Element& e : elements) {
            if (std::strcmp(e.name, "position") == 0) continue;
            for (const char* shared : {"step", "time"}) {
                const std::string to = std::string("particles/all/") + e.name + "/" + shared;
                check(H5Lcreate_hard(file, (std::string("particles/all/position/") + shared).c_str(), file,
                                     to.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                      to);
            }
        }
    }

    std::string path_;
    std::optional<Handle> file_;
    std::vector<Handle> sets_;  // position, velocity, angular_velocity, radius, id, image, step, time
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
