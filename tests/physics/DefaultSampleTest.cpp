#include <gtest/gtest.h>

#include "sim/Hopper.h"
#include "sim/Random.h"
#include "sim/Sample.h"
#include "sim/TimeStep.h"

namespace hopperlab {
namespace {

// A whole default sample (60 s, theta 30, D 2 m, H 3 m, N 414), checked after
// every step: no disc centre leaves the hopper interior or enters the obstacle.
TEST(DefaultSample, NoCentreLeavesTheHopperOrEntersTheObstacle) {
    const SceneDef scene;
    const RunDef run;
    const Hopper hopper(scene.hopper);
    const double dt = resolveTimeStep(scene, run);
    World w = makeWorld(scene, hopper, dt, sampleSeed(run.seed, 0, 0));
    const long long steps = stepsFor(run.duration, dt);
    long long outside = 0, inObstacle = 0;
    double worstOverlap = 0.0;
    for (long long s = 0; s < steps; ++s) {
        w.step();
        worstOverlap = std::max(worstOverlap, w.maxOverlapFraction());
        const Particles& p = w.particles();
        for (int i = 0; i < p.size(); ++i) {
            const Vec2 c{p.x[i], p.y[i]};
            if (hopper.insideObstacle(c))
                ++inObstacle;
            else if (!hopper.inside(c))
                ++outside;
        }
    }
    EXPECT_EQ(outside, 0);
    EXPECT_EQ(inObstacle, 0);
    EXPECT_LT(worstOverlap, 0.1);
    EXPECT_GT(w.refills(), 1000);  // it flowed
}

}  // namespace
}  // namespace hopperlab
