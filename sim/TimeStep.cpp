#include "TimeStep.h"

#include <algorithm>

#include "ContactLaw.h"

namespace hopperlab {

double sceneCollisionTime(const SceneDef& scene) {
    const ParticleDef& p = scene.particles;
    const double shrink = 1.0 - p.polydispersity;
    const double lightest = p.mass * shrink * shrink;
    const double meff = 0.5 * lightest;
    if (scene.contact.dampingMass == DampingMass::Effective) return collisionTime(scene.contact, meff);
    // The particle's mass damps the pair twice as hard as m_eff does, which
    // lengthens its collision; a disc on a wall (m_eff = m_damp = m) may then be
    // the shorter one.
    return std::min(collisionTime(scene.contact, meff, lightest), collisionTime(scene.contact, lightest));
}

double resolveTimeStep(const SceneDef& scene, const RunDef& run) {
    return run.dt > 0.0 ? run.dt : run.dtFraction * sceneCollisionTime(scene);
}

double largestStableTimeStep(const SceneDef& scene) { return sceneCollisionTime(scene) / 5.0; }

}  // namespace hopperlab
