#pragma once
#include "SceneDef.h"

namespace hopperlab {

// Two equal discs meeting head-on (or offset by `impact` across the line of
// approach) at 2 m/s relative speed, in empty space, stepped until they part.
// `phase` in [0, 1) shifts the moment of impact by that fraction of a step.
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
                                              double impact = 0.0, double phase = 0.0);

// The relative errors of restitution and contact time against the analytic
// values, RMS over `phases` evenly spaced offsets of the moment of impact
// within a step: velocity Verlet's error is first order in dt through the
// damping force's jump when the contact opens, with a sign that depends on
// where in a step that falls, so one collision alone gives a ragged curve.
struct CollisionErrors {
    double restitution = 0.0;
    double contactTime = 0.0;
};
CollisionErrors binaryCollisionErrors(const ContactDef& contact, double radius, double mass, double dt,
                                      Integrator integrator, int phases = 8);

}  // namespace hopperlab
