#pragma once
#include "SceneDef.h"

namespace hopperlab {

// The binary collision time of the stiffest contact in the scene: the pair of
// the two lightest discs (m_eff = m_min / 2) is stiffer than any disc-wall
// contact (m_eff = m); with the particle damping mass, the shorter of the two.
double sceneCollisionTime(const SceneDef& scene);

// dt: the explicit value, or dtFraction * t_c for `dt: auto`.
double resolveTimeStep(const SceneDef& scene, const RunDef& run);

// The largest explicit dt accepted: t_c / 5. Velocity Verlet is linearly
// stable for a disc caged by six contacts up to 2 / sqrt(6 kn / m) ~ t_c / 3.4
// (undamped); t_c / 5 keeps a margin and resolves each collision in 5 steps.
double largestStableTimeStep(const SceneDef& scene);

inline long long stepsFor(double duration, double dt) { return (long long)(duration / dt + 0.5); }

}  // namespace hopperlab
