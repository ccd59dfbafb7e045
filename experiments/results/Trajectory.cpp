#include "results/Trajectory.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace hopperlab {

TrajectoryFrame trajectoryFrameOf(const World& world) {
    const Particles& p = world.particles();
    const std::size_t n = std::size_t(p.size());
    // The ids are 0 to N-1 (Particles::add), so disc i goes to row id[i].
    TrajectoryFrame f;
    f.step = world.steps();
    f.time = world.time();
    f.id.resize(n);
    f.x.resize(n), f.y.resize(n), f.vx.resize(n), f.vy.resize(n);
    f.omega.resize(n), f.radius.resize(n), f.mass.resize(n), f.image.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t row = std::size_t(p.id[i]);
        if (row >= n)
            throw std::logic_error("disc id " + std::to_string(p.id[i]) + " among " + std::to_string(n) + " discs");
        f.id[row] = p.id[i];
        f.x[row] = p.x[i];
        f.y[row] = p.y[i];
        f.vx[row] = p.vx[i];
        f.vy[row] = p.vy[i];
        f.omega[row] = p.omega[i];
        f.radius[row] = p.radius[i];
        f.mass[row] = p.mass[i];
        f.image[row] = std::int32_t(world.wraps()[i]);
    }
    return f;
}

std::unique_ptr<TrajectoryWriter> openTrajectory(TrajectoryFormat format, const std::string& path,
                                                 const TrajectoryHeader& header) {
    switch (format) {
        case TrajectoryFormat::H5md: return openH5mdTrajectory(path, header);
        case TrajectoryFormat::Extxyz: return openExtxyzTrajectory(path, header);
        case TrajectoryFormat::Lammps: return openLammpsDumpTrajectory(path, header);
    }
    throw std::invalid_argument("cannot write " + path + ": unknown trajectory format");
}

TextTrajectoryFile::TextTrajectoryFile(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

TextTrajectoryFile::~TextTrajectoryFile() {
    if (fd_ >= 0) ::close(fd_);
}

void TextTrajectoryFile::append(const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(n < 0 ? errno : EIO));
        done += std::size_t(n);
    }
}

void TextTrajectoryFile::close() {
    int error = ::fsync(fd_) != 0 ? errno : 0;
    if (::close(fd_) != 0 && error == 0) error = errno;
    fd_ = -1;
    if (error != 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(error));
}

std::string numberText(double value) {
    char text[32];
    char* end = std::to_chars(text, text + sizeof text, value).ptr;
    return std::string(text, end);
}

void appendNumber(std::string& out, double value) {
    char text[32];
    char* end = std::to_chars(text, text + sizeof text, value).ptr;
    *end++ = ' ';
    out.append(text, end);
}

double slabThickness(const TrajectoryHeader& header) {
    return header.largestDiameter > 0.0 ? header.largestDiameter : 1.0;
}

std::string trajectoryFileName(TrajectoryFormat format, int point, int sample) {
    const char* extension = format == TrajectoryFormat::H5md     ? "h5"
                            : format == TrajectoryFormat::Extxyz ? "xyz"
                                                                 : "lammpstrj";
    char name[64];
    std::snprintf(name, sizeof name, "point%03d_sample%03d.%s", point, sample, extension);
    return name;
}

SampleOrigin trajectoryNameOf(const Experiment& e, int point, int sample) {
    return e.replayOf ? *e.replayOf : SampleOrigin{point, sample};
}

std::string trajectoryPath(const Experiment& e, int point, int sample) {
    const SampleOrigin name = trajectoryNameOf(e, point, sample);
    return "trajectories/" + trajectoryFileName(e.outputs.trajectory->format, name.point, name.sample);
}

}  // namespace hopperlab
