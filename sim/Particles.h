#pragma once
#include <vector>

namespace hopperlab {

// Disc state as structure-of-arrays: the force and integration loops stream
// through each array in order. Index i is the particle's identity for the
// whole run (refilling moves a disc, it never renumbers it).
struct Particles {
    std::vector<double> x, y;          // centre, m; y kept in [0, Ly)
    std::vector<double> vx, vy;        // m/s
    std::vector<double> omega;         // rad/s, counter-clockwise
    std::vector<double> fx, fy;        // N, accumulated each step
    std::vector<double> torque;        // N m
    std::vector<double> radius;        // m
    std::vector<double> mass;          // kg
    std::vector<double> invMass;       // 1/kg
    std::vector<double> invInertia;    // 1/(kg m^2), I = m r^2 / 2

    int size() const { return int(x.size()); }

    // Appends a disc at rest.
    void add(double px, double py, double r, double m) {
        x.push_back(px);
        y.push_back(py);
        vx.push_back(0.0);
        vy.push_back(0.0);
        omega.push_back(0.0);
        fx.push_back(0.0);
        fy.push_back(0.0);
        torque.push_back(0.0);
        radius.push_back(r);
        mass.push_back(m);
        invMass.push_back(1.0 / m);
        invInertia.push_back(2.0 / (m * r * r));
    }
};

}  // namespace hopperlab
