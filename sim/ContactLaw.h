#pragma once
#include <cmath>

#include "SceneDef.h"

namespace hopperlab {

// The contact law as a small value type with one evaluate function; the loops
// over pairs and walls live in ContactForces.cpp.
//
//   Fn = kn delta - m_eff gamma_n v_n                    (normal, along n)
//   xi += v_t dt ;  Ft = -kt xi - m_eff gamma_t v_t      (tangential, along t)
//   |Ft| <= mu |Fn|; when capped, xi = -(Ft + m_eff gamma_t v_t) / kt
//
// This is LAMMPS's gran/hooke/history (pair_gran_hooke_history.cpp). In 2D
// the tangent is the single direction t = z x n, so the spring is a scalar
// along t and "rotating the history into the tangent plane" is automatic.
struct HookeHistoryLaw {
    double kn = 0.0;
    double kt = 0.0;
    double mu = 0.0;
    double gammaN = 0.0;
    double gammaT = 0.0;
    bool friction = false;  // false: no tangential force and no history kept

    static HookeHistoryLaw fromDef(const ContactDef& def) {
        HookeHistoryLaw law;
        law.kn = def.kn;
        law.kt = def.ktOverKn * def.kn;
        law.mu = def.friction;
        law.gammaN = def.gammaN;
        law.gammaT = def.gammaT;
        law.friction = def.friction > 0.0 && law.kt > 0.0;
        return law;
    }

    double normalForce(double overlap, double normalVelocity, double meff) const {
        return kn * overlap - meff * gammaN * normalVelocity;
    }

    // Updates the stored spring `xi` and returns Ft (positive along t).
    double tangentialForce(double normalForceValue, double tangentialVelocity,
                           double meff, double dt, double& xi) const {
        xi += tangentialVelocity * dt;
        const double damping = meff * gammaT * tangentialVelocity;
        double ft = -kt * xi - damping;
        const double cap = mu * std::fabs(normalForceValue);
        if (std::fabs(ft) > cap) {
            ft = std::copysign(cap, ft);
            xi = -(ft + damping) / kt;
        }
        return ft;
    }
};

// Binary collision time of the damped linear spring (SPEC section 2):
// t_c = pi / sqrt(kn/m_eff - (gamma_n/2)^2). Returns +inf when the contact is
// overdamped (the overlap never comes back to zero).
inline double collisionTime(const ContactDef& c, double meff) {
    const double omega2 = c.kn / meff - 0.25 * c.gammaN * c.gammaN;
    if (omega2 <= 0.0) return INFINITY;
    return M_PI / std::sqrt(omega2);
}

// Normal restitution coefficient of the same oscillator: e = exp(-gamma_n t_c / 2).
inline double restitution(const ContactDef& c, double meff) {
    return std::exp(-0.5 * c.gammaN * collisionTime(c, meff));
}

}  // namespace hopperlab
