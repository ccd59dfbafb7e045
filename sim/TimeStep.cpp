#include "TimeStep.h"

#include "ContactLaw.h"

namespace hopperlab {

double sceneCollisionTime(const SceneDef& scene) {
    const ParticleDef& p = scene.particles;
    const double shrink = 1.0 - p.polydispersity;
    const double lightest = p.mass * shrink * shrink;
    return collisionTime(scene.contact, 0.5 * lightest);
}

double resolveTimeStep(const SceneDef& scene, const RunDef& run) {
    return run.dt > 0.0 ? run.dt : run.dtFraction * sceneCollisionTime(scene);
}

double largestStableTimeStep(const SceneDef& scene) { return sceneCollisionTime(scene) / 5.0; }

}  // namespace hopperlab
