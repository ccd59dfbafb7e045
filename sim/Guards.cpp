#include "Guards.h"

#include <cmath>
#include <algorithm>
#include <sstream>

#include "ContactGeometry.h"

namespace hopperlab {

namespace {

// `index` is the disc's present index; messages name its identity (id),
// which spatial renumbering does not change.
GuardFailure failure(const World& w, int index, const std::string& quantity,
                     const std::string& detail) {
    const int particle = index >= 0 ? w.particles().id[index] : -1;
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
        const DeepestOverlap deepest = findDeepestOverlap(world);
        std::ostringstream d;
        d << "overlap reached " << world.maxOverlapFraction() << " of the radius (limit "
          << limits.maxOverlapFraction << ")";
        if (deepest.second >= 0)
            d << " between particles " << p.id[deepest.first] << " and " << p.id[deepest.second];
        else if (deepest.first >= 0) d << " against a wall or the obstacle";
        return failure(world, deepest.first, "overlap", d.str());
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

double totalEnergy(const World& world) {
    return world.kineticEnergy() + world.potentialEnergy() + world.contactEnergy();
}

EnergyGuard::EnergyGuard(const World& world, const GuardLimits& limits)
    : active_(world.def().contact.gammaN == 0.0 && world.def().contact.gammaT == 0.0),
      initial_(active_ ? totalEnergy(world) : 0.0),
      allowed_(limits.maxEnergyGrowth * std::fabs(initial_) + 1e-9) {}

std::optional<GuardFailure> EnergyGuard::check(const World& world) const {
    if (!active_) return std::nullopt;
    const double e = totalEnergy(world);
    if (e - initial_ <= allowed_) return std::nullopt;
    std::ostringstream d;
    d << "total energy grew from " << initial_ << " J to " << e << " J in a scene without damping (limit +"
      << allowed_ << " J)";
    return failure(world, -1, "energy growth", d.str());
}

DeepestOverlap findDeepestOverlap(const World& world) {
    const Particles& p = world.particles();
    const NeighborList& n = world.neighbors();
    const Boundary& b = world.boundary();
    DeepestOverlap worst;
    for (int k = 0; k < n.pairs.size(); ++k) {
        const int i = n.pairs.first[k], j = n.pairs.second[k];
        const double dx = p.x[i] - p.x[j];
        const double dy = minimumImage(p.y[i] - p.y[j], world.def().periodY);
        const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy);
        const double fraction = overlap / std::min(p.radius[i], p.radius[j]);
        if (fraction > worst.fraction) worst = {i, j, fraction};
    }
    auto features = [&](const FeatureContacts& c, const auto* list, auto touch) {
        for (int k = 0; k < c.size(); ++k) {
            const int i = c.particle[k];
            const FeatureTouch t = touch(Vec2{p.x[i], p.y[i] + c.shiftY[k]}, p.radius[i], list[c.feature[k]]);
            if (t.touching && t.overlap / p.radius[i] > worst.fraction) worst = {i, -1, t.overlap / p.radius[i]};
        }
    };
    features(n.segments, b.segments.data(), touchSegment);
    features(n.corners, b.corners.data(), touchCorner);
    if (b.obstacle) features(n.obstacle, &*b.obstacle, touchObstacle);
    return worst;
}

}  // namespace hopperlab
