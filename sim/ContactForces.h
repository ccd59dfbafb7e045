#pragma once
#include "Boundary.h"
#include "ContactLaw.h"
#include "NeighborList.h"
#include "Particles.h"

namespace hopperlab {

// The loops that apply the contact law over the candidate lists, adding to
// Particles::fx, fy and torque. Each returns the largest overlap divided by
// the smaller radius that it saw, for the overlap guard.
double addPairForces(Particles& p, PairContacts& pairs, const HookeHistoryLaw& law,
                     double periodY, double dt);
double addSegmentForces(Particles& p, FeatureContacts& contacts, const Boundary& boundary,
                        const HookeHistoryLaw& law, double dt);
double addCornerForces(Particles& p, FeatureContacts& contacts, const Boundary& boundary,
                       const HookeHistoryLaw& law, double dt);
double addObstacleForces(Particles& p, FeatureContacts& contacts, const Boundary& boundary,
                         const HookeHistoryLaw& law, double dt);

}  // namespace hopperlab
