#include "ContactForces.h"

#include "ContactGeometry.h"

#include <algorithm>
#include <cmath>

namespace hopperlab {

namespace {

// Disc i against a fixed feature (wall, corner, obstacle): m_eff = m_i, which
// is also the particle's own mass, so both damping-mass readings agree; the
// feature does not move. n points from the feature into the disc.
template <bool Friction>
inline void featureContact(Particles& p, int i, double nx, double ny, double overlap,
                           const HookeHistoryLaw& law, double dt, double* xi) {
    const double meff = p.mass[i];
    const double tx = -ny, ty = nx;  // t = z x n
    const double vn = p.vx[i] * nx + p.vy[i] * ny;
    const double fn = law.normalForce(overlap, vn, meff);
    double ft = 0.0;
    if constexpr (Friction) {
        const double vt = p.vx[i] * tx + p.vy[i] * ty - p.radius[i] * p.omega[i];
        ft = law.tangentialForce(fn, vt, meff, dt, *xi);
    }
    p.fx[i] += fn * nx + ft * tx;
    p.fy[i] += fn * ny + ft * ty;
    // Contact point at -r n from the centre: torque = (-r n) x (ft t) = -r ft.
    if constexpr (Friction) p.torque[i] -= p.radius[i] * ft;
}

template <bool Friction>
double pairLoop(Particles& p, PairContacts& pairs, const HookeHistoryLaw& law, double periodY,
                double dt) {
    double worst = 0.0;
    const int count = pairs.size();
    const int* first = pairs.first.data();
    const int* second = pairs.second.data();
    double* xi = Friction ? pairs.xi.data() : nullptr;
    double *x = p.x.data(), *y = p.y.data(), *vx = p.vx.data(), *vy = p.vy.data();
    double *fx = p.fx.data(), *fy = p.fy.data(), *torque = p.torque.data();
    const double *radius = p.radius.data(), *mass = p.mass.data(), *omega = p.omega.data();
    for (int k = 0; k < count; ++k) {
        const int i = first[k], j = second[k];
        const double dx = x[i] - x[j];
        const double dy = minimumImage(y[i] - y[j], periodY);
        const double reach = radius[i] + radius[j];
        const double r2 = dx * dx + dy * dy;
        if (r2 >= reach * reach) {
            if constexpr (Friction) xi[k] = 0.0;  // the contact opened: drop its history
            continue;
        }
        const double r = std::sqrt(r2);
        const double invR = 1.0 / r;
        const double nx = dx * invR, ny = dy * invR;  // from j to i
        const double overlap = reach - r;
        // The deepest overlap as a fraction of the smaller radius, with the
        // division only when this contact is the deepest so far.
        const double smaller = std::min(radius[i], radius[j]);
        if (overlap > worst * smaller) worst = overlap / smaller;
        const double meff = mass[i] * mass[j] / (mass[i] + mass[j]);
        const double mdamp = law.dampingMass(mass[i], mass[j], meff);
        const double rvx = vx[i] - vx[j], rvy = vy[i] - vy[j];
        const double vn = rvx * nx + rvy * ny;
        const double fn = law.normalForce(overlap, vn, mdamp);
        double ft = 0.0;
        const double tx = -ny, ty = nx;
        if constexpr (Friction) {
            // Relative velocity of the contact points along t, rotation included:
            // (v_i - v_j).t - (r_i w_i + r_j w_j).
            const double vt =
                rvx * tx + rvy * ty - (radius[i] * omega[i] + radius[j] * omega[j]);
            ft = law.tangentialForce(fn, vt, mdamp, dt, xi[k]);
        }
        const double cfx = fn * nx + ft * tx, cfy = fn * ny + ft * ty;
        fx[i] += cfx;
        fy[i] += cfy;
        fx[j] -= cfx;
        fy[j] -= cfy;
        if constexpr (Friction) {
            torque[i] -= radius[i] * ft;
            torque[j] -= radius[j] * ft;
        }
    }
    return worst;
}

// One loop for every feature type: `touch(centre, r, feature)` is one of
// the ContactGeometry functions.
template <bool Friction, class Feature, class Touch>
double featureLoop(Particles& p, FeatureContacts& c, const Feature* features,
                   const HookeHistoryLaw& law, double dt, Touch touch) {
    double worst = 0.0;
    for (int k = 0; k < c.size(); ++k) {
        const int i = c.particle[k];
        const Vec2 centre{p.x[i], p.y[i] + c.shiftY[k]};
        const FeatureTouch t = touch(centre, p.radius[i], features[c.feature[k]]);
        if (!t.touching) {
            if constexpr (Friction) c.xi[k] = 0.0;  // the contact opened: drop its history
            continue;
        }
        worst = std::max(worst, t.overlap / p.radius[i]);
        featureContact<Friction>(p, i, t.nx, t.ny, t.overlap, law, dt,
                                 Friction ? &c.xi[k] : nullptr);
    }
    return worst;
}

template <class Feature, class Touch>
double featureForces(Particles& p, FeatureContacts& c, const Feature* features,
                     const HookeHistoryLaw& law, double dt, Touch touch) {
    if (c.size() == 0) return 0.0;
    return law.friction ? featureLoop<true>(p, c, features, law, dt, touch)
                        : featureLoop<false>(p, c, features, law, dt, touch);
}

}  // namespace

double addPairForces(Particles& p, PairContacts& pairs, const HookeHistoryLaw& law,
                     double periodY, double dt) {
    return law.friction ? pairLoop<true>(p, pairs, law, periodY, dt)
                        : pairLoop<false>(p, pairs, law, periodY, dt);
}

double addSegmentForces(Particles& p, FeatureContacts& contacts, const Boundary& boundary,
                        const HookeHistoryLaw& law, double dt) {
    return featureForces(p, contacts, boundary.segments.data(), law, dt, touchSegment);
}

double addCornerForces(Particles& p, FeatureContacts& contacts, const Boundary& boundary,
                       const HookeHistoryLaw& law, double dt) {
    return featureForces(p, contacts, boundary.corners.data(), law, dt, touchCorner);
}

double addObstacleForces(Particles& p, FeatureContacts& contacts, const Boundary& boundary,
                         const HookeHistoryLaw& law, double dt) {
    if (!boundary.obstacle) return 0.0;
    return featureForces(p, contacts, &*boundary.obstacle, law, dt, touchObstacle);
}

}  // namespace hopperlab
