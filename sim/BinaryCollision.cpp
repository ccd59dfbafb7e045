#include "BinaryCollision.h"

#include <cmath>

#include "World.h"

namespace hopperlab {

BinaryCollisionResult simulateBinaryCollision(const ContactDef& contact, double radius, double mass, double dt,
                                              Integrator integrator, double impact) {
    WorldDef def;
    def.boxWidth = 10.0;
    def.periodY = 100.0;
    def.gravityY = 0.0;
    def.dt = dt;
    def.contact = contact;
    def.integrator = integrator;
    Particles p;
    p.add(5.0 - radius - 0.01, 50.0, radius, mass);
    p.add(5.0 + radius + 0.01, 50.0 + impact, radius, mass);
    p.vx = {1.0, -1.0};
    World w(def, Boundary{}, p);
    BinaryCollisionResult r;
    r.energyBefore = w.kineticEnergy();
    auto gap = [&] {
        const Particles& q = w.particles();
        return std::hypot(q.x[1] - q.x[0], q.y[1] - q.y[0]) - 2 * radius;
    };
    double previousGap = gap(), enter = -1, leave = -1;
    for (long s = 0; s < 10000000 && leave < 0; ++s) {
        const double t0 = w.time();
        w.step();
        const double g = gap();
        const double crossing = t0 + dt * previousGap / (previousGap - g);
        if (previousGap > 0 && g <= 0) enter = crossing;
        if (previousGap <= 0 && g > 0) leave = crossing;
        previousGap = g;
        if (g < 0)
            r.worstEnergyDrift =
                std::max(r.worstEnergyDrift, std::fabs(w.kineticEnergy() + w.contactEnergy() - r.energyBefore));
    }
    w.run(100);  // well apart now
    const Particles& q = w.particles();
    r.restitution = std::fabs(q.vx[1] - q.vx[0]) / 2.0;  // head-on: the relative velocity stays along x
    r.contactTime = leave - enter;
    r.energyAfter = w.kineticEnergy();
    return r;
}

}  // namespace hopperlab
