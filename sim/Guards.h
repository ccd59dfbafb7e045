#pragma once
#include <optional>
#include <string>

#include "Hopper.h"
#include "World.h"

namespace hopperlab {

// Blow-up detection (SPEC section 5). A sample that trips a guard is stopped
// and recorded as failed; its numbers are never written out as data.
struct GuardLimits {
    // An overlap beyond this fraction of the radius means the contact is not
    // resolved by dt (at the defaults the deepest overlap in a resting heap
    // is ~2e-4 of the radius).
    double maxOverlapFraction = 0.2;
};

struct GuardFailure {
    double time = 0.0;
    int particle = -1;
    std::string quantity;  // "NaN state", "overlap", "outside hopper", "inside obstacle"
    std::string message;
};

std::optional<GuardFailure> checkGuards(const World& world, const Hopper& hopper,
                                        const GuardLimits& limits = {});

}  // namespace hopperlab
