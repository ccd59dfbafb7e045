#pragma once
#include "SceneDef.h"

namespace hopperlab {

// Two equal discs meeting head-on (or offset by `impact` across the line of
// approach) at 2 m/s relative speed, in empty space, stepped until they part.
// The reference case for the contact law: the accuracy study runs it at each
// dt, and the physics tests pin it to the analytic values.
struct BinaryCollisionResult {
    double restitution = 0.0;        // relative normal speed after / before (head-on)
    double contactTime = 0.0;        // s; the gap's zero crossings interpolated linearly
    double energyBefore = 0.0;       // J, kinetic
    double energyAfter = 0.0;        // J, kinetic (rotation included)
    double worstEnergyDrift = 0.0;   // J, max |kinetic + spring - before| while touching
};

BinaryCollisionResult simulateBinaryCollision(const ContactDef& contact, double radius, double mass, double dt,
                                              Integrator integrator = Integrator::VelocityVerlet,
                                              double impact = 0.0);

}  // namespace hopperlab
