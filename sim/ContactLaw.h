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
    // Disc-disc dashpots damp with (m_i + m_j) / 2 instead of m_eff.
    bool particleDampingMass = false;

    // The law between discs.
    static HookeHistoryLaw fromDef(const ContactDef& def) { return withFriction(def, def.friction); }
    // The law between a disc and a fixed feature (m_eff = m_i whichever
    // damping mass is chosen): the same springs, the wall friction.
    static HookeHistoryLaw wallFromDef(const ContactDef& def) {
        return withFriction(def, def.wallFrictionValue());
    }

    // The mass in a disc-disc dashpot.
    double dampingMass(double mi, double mj, double meff) const {
        return particleDampingMass ? 0.5 * (mi + mj) : meff;
    }

    // `mdamp` is the mass in the dashpot: m_eff, or dampingMass(...).
    double normalForce(double overlap, double normalVelocity, double mdamp) const {
        return kn * overlap - mdamp * gammaN * normalVelocity;
    }

    // Updates the stored spring `xi` and returns Ft (positive along t).
    double tangentialForce(double normalForceValue, double tangentialVelocity,
                           double mdamp, double dt, double& xi) const {
        xi += tangentialVelocity * dt;
        const double damping = mdamp * gammaT * tangentialVelocity;
        double ft = -kt * xi - damping;
        const double cap = mu * std::fabs(normalForceValue);
        if (std::fabs(ft) > cap) {
            ft = std::copysign(cap, ft);
            xi = -(ft + damping) / kt;
        }
        return ft;
    }

private:
    static HookeHistoryLaw withFriction(const ContactDef& def, double mu) {
        HookeHistoryLaw law;
        law.kn = def.kn;
        law.kt = def.ktOverKn * def.kn;
        law.mu = mu;
        law.gammaN = def.gammaN;
        law.gammaT = def.gammaT;
        law.friction = mu > 0.0 && law.kt > 0.0;
        law.particleDampingMass = def.dampingMass == DampingMass::Particle;
        return law;
    }
};

// Binary collision time of the damped linear spring (sim/README.md,
// "Contact law"): m_eff x'' = -kn x - m_damp gamma_n x', so
// t_c = pi / sqrt(kn/m_eff - (gamma_n m_damp / 2 m_eff)^2). Returns +inf when
// the contact is overdamped (the overlap never comes back to zero).
inline double collisionTime(const ContactDef& c, double meff, double mdamp) {
    const double rate = c.gammaN * (mdamp / meff);
    const double omega2 = c.kn / meff - 0.25 * rate * rate;
    if (omega2 <= 0.0) return INFINITY;
    return M_PI / std::sqrt(omega2);
}
inline double collisionTime(const ContactDef& c, double meff) { return collisionTime(c, meff, meff); }

// Normal restitution coefficient of the same oscillator:
// e = exp(-gamma_n (m_damp / m_eff) t_c / 2).
inline double restitution(const ContactDef& c, double meff, double mdamp) {
    return std::exp(-0.5 * c.gammaN * (mdamp / meff) * collisionTime(c, meff, mdamp));
}
inline double restitution(const ContactDef& c, double meff) { return restitution(c, meff, meff); }

}  // namespace hopperlab
