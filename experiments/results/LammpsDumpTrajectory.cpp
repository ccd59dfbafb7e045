// The LAMMPS text dump (`dump custom`'s layout, what OVITO, VMD's
// lammpstrj plugin, MDAnalysis's LAMMPSDUMP reader and ASE's
// lammps-dump-text read): per frame, in LAMMPS's `units si` (m, s, kg),
//
//   ITEM: TIMESTEP
//   n
//   ITEM: NUMBER OF ATOMS
//   N
//   ITEM: BOX BOUNDS ff pp pp
//   0 Lx
//   0 Ly
//   -Lz/2 Lz/2
//   ITEM: ATOMS id type x y z vx vy vz radius mass omegax omegay omegaz ix iy iz
//   id+1 1 x y 0 vx vy 0 r m 0 0 omega 0 iy 0
//
// Rows are sorted by id, as LAMMPS sorts them (`dump_modify sort id`).
// LAMMPS numbers atoms from 1, so a disc's LAMMPS id is its hopperlab id
// plus one. x is walled (ff: fixed, not periodic), y periodic; the 2-D
// discs sit at z = 0 in a slab one largest diameter thick, periodic in z as
// LAMMPS's 2-D boxes are. iy counts the periods of Ly crossed, so the
// unwrapped height is y + iy Ly (LAMMPS's image flags). The dump has no
// time: it is TIMESTEP x dt, dt in the results file and the experiment.
#include <string>

#include "results/Trajectory.h"

namespace hopperlab {

namespace {

class LammpsDumpWriter final : public TrajectoryWriter {
public:
    LammpsDumpWriter(const std::string& path, const TrajectoryHeader& header) : file_(path) {
        const double lz = slabThickness(header);
        bounds_ = "ITEM: BOX BOUNDS ff pp pp\n0 " + numberText(header.boxWidth) + "\n0 " +
                  numberText(header.boxHeight) + "\n" + numberText(-0.5 * lz) + " " + numberText(0.5 * lz) +
                  "\nITEM: ATOMS id type x y z vx vy vz radius mass omegax omegay omegaz ix iy iz\n";
    }

    void write(const TrajectoryFrame& f) override {
        buffer_.clear();
        buffer_ += "ITEM: TIMESTEP\n" + std::to_string(f.step) + "\nITEM: NUMBER OF ATOMS\n" +
                   std::to_string(f.size()) + "\n" + bounds_;
        for (std::size_t i = 0; i < f.size(); ++i) {
            buffer_ += std::to_string(f.id[i] + 1) + " 1 ";
            appendNumber(buffer_, f.x[i]), appendNumber(buffer_, f.y[i]), buffer_ += "0 ";
            appendNumber(buffer_, f.vx[i]), appendNumber(buffer_, f.vy[i]), buffer_ += "0 ";
            appendNumber(buffer_, f.radius[i]), appendNumber(buffer_, f.mass[i]);
            buffer_ += "0 0 ";
            appendNumber(buffer_, f.omega[i]);
            buffer_ += "0 " + std::to_string(f.image[i]) + " 0\n";
        }
        file_.append(buffer_);
    }

    void close() override { file_.close(); }

private:
    TextTrajectoryFile file_;
    std::string bounds_, buffer_;
};

}  // namespace

std::unique_ptr<TrajectoryWriter> openLammpsDumpTrajectory(const std::string& path, const TrajectoryHeader& header) {
    return std::make_unique<LammpsDumpWriter>(path, header);
}

}  // namespace hopperlab
