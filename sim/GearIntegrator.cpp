#include "GearIntegrator.h"

#include "SpatialOrder.h"

namespace hopperlab {

namespace {

constexpr double kC0 = 19.0 / 120.0, kC1 = 3.0 / 4.0, kC3 = 1.0 / 2.0, kC4 = 1.0 / 12.0;

// One coordinate: r0 (position, may be null for the rotation angle, which no
// force depends on), r1 = dt * velocity, and the scaled r2..r4.
inline void predictOne(double* r0, double& velocity, double& r2, double& r3, double& r4, double dt) {
    if (r0) *r0 += dt * velocity + r2 + r3 + r4;
    velocity += (2.0 * r2 + 3.0 * r3 + 4.0 * r4) / dt;
    r2 += 3.0 * r3 + 6.0 * r4;
    r3 += 4.0 * r4;
}

inline void correctOne(double* r0, double& velocity, double& r2, double& r3, double& r4, double acceleration,
                       double dt) {
    const double delta = 0.5 * dt * dt * acceleration - r2;
    if (r0) *r0 += kC0 * delta;
    velocity += kC1 * delta / dt;
    r2 += delta;
    r3 += kC3 * delta;
    r4 += kC4 * delta;
}

}  // namespace

GearIntegrator::GearIntegrator(const Particles& p, double dt) : dt_(dt) {
    const int n = p.size();
    x3_.assign(n, 0.0);
    x4_.assign(n, 0.0);
    y3_ = x3_;
    y4_ = x4_;
    a3_ = x3_;
    a4_ = x4_;
    x2_.resize(n);
    y2_.resize(n);
    a2_.resize(n);
    for (int i = 0; i < n; ++i) restart(p, i);
}

void GearIntegrator::restart(const Particles& p, int i) {
    const double h = 0.5 * dt_ * dt_;
    x2_[i] = h * p.fx[i] * p.invMass[i];
    y2_[i] = h * p.fy[i] * p.invMass[i];
    a2_[i] = h * p.torque[i] * p.invInertia[i];
    x3_[i] = x4_[i] = y3_[i] = y4_[i] = a3_[i] = a4_[i] = 0.0;
}

void GearIntegrator::permute(const std::vector<int>& order) {
    for (std::vector<double>* a : {&x2_, &x3_, &x4_, &y2_, &y3_, &y4_, &a2_, &a3_, &a4_}) applyOrder(*a, order);
}

void GearIntegrator::predict(Particles& p) {
    for (int i = 0; i < p.size(); ++i) {
        predictOne(&p.x[i], p.vx[i], x2_[i], x3_[i], x4_[i], dt_);
        predictOne(&p.y[i], p.vy[i], y2_[i], y3_[i], y4_[i], dt_);
        predictOne(nullptr, p.omega[i], a2_[i], a3_[i], a4_[i], dt_);
    }
}

void GearIntegrator::correct(Particles& p) {
    for (int i = 0; i < p.size(); ++i) {
        correctOne(&p.x[i], p.vx[i], x2_[i], x3_[i], x4_[i], p.fx[i] * p.invMass[i], dt_);
        correctOne(&p.y[i], p.vy[i], y2_[i], y3_[i], y4_[i], p.fy[i] * p.invMass[i], dt_);
        correctOne(nullptr, p.omega[i], a2_[i], a3_[i], a4_[i], p.torque[i] * p.invInertia[i], dt_);
    }
}

}  // namespace hopperlab
