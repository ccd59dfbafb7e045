#include "BinaryCollision.h"

#include <cmath>

#include "ContactLaw.h"
#include "World.h"

namespace hopperlab {

BinaryCollisionResult simulateBinaryCollision(const ContactDef& contact, double radius, double mass, double dt,
                                              Integrator integrator, double impact, double phase) {
    WorldDef def;
    def.boxWidth = 10.0;
    def.periodY = 100.0;
    def.gravityY = 0.0;
    def.dt = dt;
    def.contact = contact;
    def.integrator = integrator;
    Particles p;
    const double halfGap = 0.01 + phase * dt;  // closing at 2 m/s: phase * dt later
    p.add(5.0 - radius - halfGap, 50.0, radius, mass);
    p.add(5.0 + radius + halfGap, 50.0 + impact, radius, mass);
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

CollisionErrors binaryCollisionErrors(const ContactDef& contact, double radius, double mass, double dt,
                                      Integrator integrator, int phases) {
    const double e = restitution(contact, 0.5 * mass), tc = collisionTime(contact, 0.5 * mass);
    double se = 0.0, st = 0.0;
    for (int k = 0; k < phases; ++k) {
        const BinaryCollisionResult r =
            simulateBinaryCollision(contact, radius, mass, dt, integrator, 0.0, double(k) / phases);
        se += std::pow((r.restitution - e) / e, 2);
        st += std::pow((r.contactTime - tc) / tc, 2);
    }
    return {std::sqrt(se / phases), std::sqrt(st / phases)};
}

}  // namespace hopperlab
