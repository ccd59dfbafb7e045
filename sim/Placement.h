#pragma once
#include <cstdint>

#include "Hopper.h"
#include "Particles.h"
#include "SceneDef.h"

namespace hopperlab {

// Initial positions (sim/README.md, "Particles"): discs at rest at random, non-overlapping
// positions above the neck. The candidate sites are a hexagonal lattice with
// a 10% gap, fixed by the scene alone so the capacity is too; the seed picks
// which sites are used and jitters each disc inside its gap. A count larger
// than the sites above the neck continues across the periodic boundary into
// the bottom of the box, filling it from y = 0 upward.
int placementCapacity(const Hopper& hopper, const ParticleDef& particles);

// Throws std::invalid_argument naming the capacity when the count does not fit.
Particles placeParticles(const Hopper& hopper, const ParticleDef& particles, std::uint64_t seed);

}  // namespace hopperlab
