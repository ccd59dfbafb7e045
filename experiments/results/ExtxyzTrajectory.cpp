// Extended XYZ (the libAtoms/ASE convention, which OVITO reads too): per
// frame, the disc count, a comment line of key=value pairs, then one line
// per disc. The discs are 2-D; the file gives them z = 0 in a 3-D cell
// that is one largest diameter thick, centred on z = 0, periodic in y only.
//
//   N
//   Lattice="Lx 0 0 0 Ly 0 0 0 Lz" Origin="0 0 -Lz/2" pbc="F T F"
//     Properties=species:S:1:pos:R:3:velo:R:3:omega:R:3:radius:R:1:id:I:1
//     Time=t Step=n dt=... point=P sample=S seed=... hopperlab_version=...
//   X x y 0 vx vy 0 0 0 omega r id
//
// Numbers are written with the fewest digits that read back to the same
// double (std::to_chars), so a frame read back is the engine's state bit
// for bit, at about half the bytes of %.17g.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include "results/Trajectory.h"

namespace hopperlab {

namespace {

class ExtxyzWriter final : public TrajectoryWriter {
public:
    ExtxyzWriter(const std::string& path, const TrajectoryHeader& header) : path_(path) {
        fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
        if (fd_ < 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
        const double lz = header.largestDiameter > 0.0 ? header.largestDiameter : 1.0;
        fixed_ = "Lattice=\"" + number(header.boxWidth) + " 0 0 0 " + number(header.boxHeight) + " 0 0 0 " +
                 number(lz) + "\" Origin=\"0 0 " + number(-0.5 * lz) +
                 "\" pbc=\"F T F\" Properties=species:S:1:pos:R:3:velo:R:3:omega:R:3:radius:R:1:id:I:1";
        tail_ = " dt=" + number(header.dt) + " point=" + std::to_string(header.point) +
                " sample=" + std::to_string(header.sample) + " seed=" + std::to_string(header.seed) +
                " hopperlab_version=" + header.provenance.version + " git_commit=" + header.provenance.commit;
    }
    ~ExtxyzWriter() override {
        if (fd_ >= 0) ::close(fd_);
    }

    void write(const TrajectoryFrame& f) override {
        buffer_.clear();
        buffer_ += std::to_string(f.size()) + "\n" + fixed_ + " Time=" + number(f.time) +
                   " Step=" + std::to_string(f.step) + tail_ + "\n";
        for (std::size_t i = 0; i < f.size(); ++i) {
            buffer_ += "X ";
            append(f.x[i]), append(f.y[i]), buffer_ += "0 ";
            append(f.vx[i]), append(f.vy[i]), buffer_ += "0 0 0 ";
            append(f.omega[i]), append(f.radius[i]);
            buffer_ += std::to_string(f.id[i]);
            buffer_ += '\n';
        }
        flushBuffer();
    }

    void close() override {
        int error = ::fsync(fd_) != 0 ? errno : 0;
        if (::close(fd_) != 0 && error == 0) error = errno;
        fd_ = -1;
        if (error != 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(error));
    }

private:
    static std::string number(double v) {
        char text[32];
        const auto end = std::to_chars(text, text + sizeof text, v).ptr;
        return std::string(text, end);
    }
    void append(double v) {
        char text[32];
        char* end = std::to_chars(text, text + sizeof text, v).ptr;
        *end++ = ' ';
        buffer_.append(text, end);
    }
    void flushBuffer() {
        std::size_t done = 0;
        while (done < buffer_.size()) {
            const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(n < 0 ? errno : EIO));
            done += std::size_t(n);
        }
    }

    std::string path_;
    int fd_ = -1;
    std::string fixed_, tail_, buffer_;
};

}  // namespace

std::unique_ptr<TrajectoryWriter> openExtxyzTrajectory(const std::string& path, const TrajectoryHeader& header) {
    return std::make_unique<ExtxyzWriter>(path, header);
}

}  // namespace hopperlab
