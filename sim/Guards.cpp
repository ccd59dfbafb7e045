#include "Guards.h"

#include <cmath>
#include <sstream>

namespace hopperlab {

namespace {

GuardFailure failure(const World& w, int particle, const std::string& quantity,
                     const std::string& detail) {
    std::ostringstream m;
    m << quantity << " at t = " << w.time() << " s";
    if (particle >= 0) m << ", particle " << particle;
    m << ": " << detail << "; try a smaller dt (e.g. dt = " << 0.5 * w.def().dt << " s)";
    return {w.time(), particle, quantity, m.str()};
}

}  // namespace

std::optional<GuardFailure> checkGuards(const World& world, const Hopper& hopper,
                                        const GuardLimits& limits) {
    const Particles& p = world.particles();
    for (int i = 0; i < p.size(); ++i) {
        if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.vx[i]) ||
            !std::isfinite(p.vy[i]) || !std::isfinite(p.omega[i]))
            return failure(world, i, "NaN state", "position or velocity is not finite");
    }
    if (world.maxOverlapFraction() > limits.maxOverlapFraction) {
        std::ostringstream d;
        d << "overlap reached " << world.maxOverlapFraction() << " of the radius (limit "
          << limits.maxOverlapFraction << ")";
        return failure(world, -1, "overlap", d.str());
    }
    for (int i = 0; i < p.size(); ++i) {
        const Vec2 c{p.x[i], p.y[i]};
        if (!hopper.inside(c) && !hopper.insideObstacle(c)) {
            std::ostringstream d;
            d << "centre (" << c.x << ", " << c.y << ") m left the hopper interior";
            return failure(world, i, "outside hopper", d.str());
        }
        if (hopper.insideObstacle(c)) {
            std::ostringstream d;
            d << "centre (" << c.x << ", " << c.y << ") m is inside the obstacle";
            return failure(world, i, "inside obstacle", d.str());
        }
    }
    return std::nullopt;
}

}  // namespace hopperlab
