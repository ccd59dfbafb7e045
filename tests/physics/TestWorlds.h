#pragma once
#include "sim/World.h"

namespace hopperlab::testing {

// A world with no gravity and the default contact law, in an open box large
// enough that nothing but the discs given interacts.
inline WorldDef quietWorldDef(double dt) {
    WorldDef def;
    def.boxWidth = 10.0;
    def.periodY = 100.0;
    def.gravityY = 0.0;
    def.dt = dt;
    return def;
}

inline double speed(const Particles& p, int i) { return std::hypot(p.vx[i], p.vy[i]); }

}  // namespace hopperlab::testing
