// Extended XYZ (the libAtoms/ASE convention, which OVITO reads too): per
// frame, the disc count, a comment line of key=value pairs, then one line
// per disc, in id order. The discs are 2-D; the file gives them z = 0 in a
// 3-D cell that is one largest diameter thick, centred on z = 0, periodic
// in y only. All in SI units (m, s, kg).
//
//   N
//   Lattice="Lx 0 0 0 Ly 0 0 0 Lz" Origin="0 0 -Lz/2" pbc="F T F"
//     Properties=species:S:1:pos:R:3:velo:R:3:momenta:R:3:masses:R:1:omega:R:3:radius:R:1:id:I:1
//     Time=t Step=n dt=... point=P sample=S seed=... hopperlab_version=...
//   X x y 0 vx vy 0 px py 0 m 0 0 omega r id
//
// The columns carry both readers' names: ASE makes an Atoms of symbols
// (species), positions (pos), masses and momenta (m v, so that
// get_velocities() is momenta / masses); OVITO maps pos, velo, omega,
// radius, masses and id to its Position, Velocity, Angular Velocity,
// Radius, Mass and Particle Identifier. velo is the engine's velocity
// exactly; momenta is its product with the mass, rounded once.
#include <string>

#include "results/Trajectory.h"

namespace hopperlab {

namespace {

// A real on the comment line as ASE's key=value parser reads it back: a
// value without a '.' is read as int(float(text)), which would make
// dt=1e-05 a 0, so the mantissa always has one ("1.0e-05", "3.0").
std::string commentNumber(double value) {
    std::string text = numberText(value);
    if (text.find('.') != std::string::npos || text.find_first_of("ni") != std::string::npos) return text;
    const std::size_t exponent = text.find('e');
    text.insert(exponent == std::string::npos ? text.size() : exponent, ".0");
    return text;
}

class ExtxyzWriter final : public TrajectoryWriter {
public:
    ExtxyzWriter(const std::string& path, const TrajectoryHeader& header) : file_(path) {
        const double lz = slabThickness(header);
        fixed_ = "Lattice=\"" + commentNumber(header.boxWidth) + " 0 0 0 " + commentNumber(header.boxHeight) +
                 " 0 0 0 " + commentNumber(lz) + "\" Origin=\"0 0 " + commentNumber(-0.5 * lz) +
                 "\" pbc=\"F T F\" Properties=species:S:1:pos:R:3:velo:R:3:momenta:R:3:masses:R:1:omega:R:3:"
                 "radius:R:1:id:I:1";
        tail_ = " dt=" + commentNumber(header.dt) + " point=" + std::to_string(header.point) +
                " sample=" + std::to_string(header.sample) + " seed=" + std::to_string(header.seed) +
                " hopperlab_version=" + header.provenance.version + " git_commit=" + header.provenance.commit;
    }

    void write(const TrajectoryFrame& f) override {
        buffer_.clear();
        buffer_ += std::to_string(f.size()) + "\n" + fixed_ + " Time=" + commentNumber(f.time) +
                   " Step=" + std::to_string(f.step) + tail_ + "\n";
        for (std::size_t i = 0; i < f.size(); ++i) {
            buffer_ += "X ";
            appendNumber(buffer_, f.x[i]), appendNumber(buffer_, f.y[i]), buffer_ += "0 ";
            appendNumber(buffer_, f.vx[i]), appendNumber(buffer_, f.vy[i]), buffer_ += "0 ";
            appendNumber(buffer_, f.mass[i] * f.vx[i]), appendNumber(buffer_, f.mass[i] * f.vy[i]), buffer_ += "0 ";
            appendNumber(buffer_, f.mass[i]);
            buffer_ += "0 0 ";
            appendNumber(buffer_, f.omega[i]), appendNumber(buffer_, f.radius[i]);
            buffer_ += std::to_string(f.id[i]);
            buffer_ += '\n';
        }
        file_.append(buffer_);
    }

    void close() override { file_.close(); }

private:
    TextTrajectoryFile file_;
    std::string fixed_, tail_, buffer_;
};

}  // namespace

std::unique_ptr<TrajectoryWriter> openExtxyzTrajectory(const std::string& path, const TrajectoryHeader& header) {
    return std::make_unique<ExtxyzWriter>(path, header);
}

}  // namespace hopperlab
