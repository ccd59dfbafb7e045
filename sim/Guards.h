#pragma once
#include <optional>
#include <string>

#include "Hopper.h"
#include "World.h"

namespace hopperlab {

// Blow-up detection (sim/README.md, "Guards"). A sample that trips a guard is stopped
// and recorded as failed; its numbers are never written out as data.
struct GuardLimits {
    // An overlap beyond this fraction of the radius means the contact is not
    // resolved by dt (at the defaults the deepest overlap in a resting heap
    // is ~2e-4 of the radius, and a 25 m/s impact reaches ~0.02).
    double maxOverlapFraction = 0.2;
    // Without damping, total energy (kinetic + gravity + springs) can only
    // fall (Coulomb sliding, springs dropped on opening); growth beyond this
    // fraction of the initial total means the integration is unstable.
    double maxEnergyGrowth = 0.01;
};

struct GuardFailure {
    double time = 0.0;
    int particle = -1;
    std::string quantity;  // "NaN state", "overlap", "outside hopper", "inside obstacle"
    std::string message;
};

std::optional<GuardFailure> checkGuards(const World& world, const Hopper& hopper,
                                        const GuardLimits& limits = {});

// The energy guard for undamped scenes: remembers the energy at the start.
class EnergyGuard {
public:
    EnergyGuard(const World& world, const GuardLimits& limits = {});
    bool active() const { return active_; }
    std::optional<GuardFailure> check(const World& world) const;

private:
    bool active_;
    double initial_, allowed_;
};

double totalEnergy(const World& world);

// The disc(s) of the deepest overlap now: one index for a wall, corner or
// obstacle contact, two for a pair; and the overlap / radius.
struct DeepestOverlap {
    int first = -1, second = -1;
    double fraction = 0.0;
};
DeepestOverlap findDeepestOverlap(const World& world);

}  // namespace hopperlab
