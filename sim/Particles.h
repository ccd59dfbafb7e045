#pragma once
#include <vector>

namespace hopperlab {

// Disc state as structure-of-arrays: the force and integration loops stream
// through each array in order. Refilling moves a disc, it never renumbers
// it; a World with many discs renumbers them in spatial order now and then
// (SpatialOrder.h) so that neighbours sit near each other in memory. `id`
// is the identity that survives renumbering: the index the disc was added at.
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
    std::vector<int> id;               // the disc's index when it was added

    int size() const { return int(x.size()); }

    // Appends a disc at rest.
    void add(double px, double py, double r, double m) {
        id.push_back(size());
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

    // Renumbers the discs: the new disc k is the old disc order[k].
    void permute(const std::vector<int>& order);
};

}  // namespace hopperlab
