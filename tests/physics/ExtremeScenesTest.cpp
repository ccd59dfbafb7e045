#include <gtest/gtest.h>

#include <cmath>

#include "sim/Guards.h"
#include "sim/Hopper.h"
#include "sim/Random.h"
#include "sim/Sample.h"
#include "sim/TimeStep.h"

// Stiff and extreme scenes (sim/README.md, "Time step"): each either runs correctly or
// stops with a clear message, never writes blown-up numbers as data.
namespace hopperlab {
namespace {

RunDef shortRun(double duration, double warmup = 3.0) {
    RunDef run;
    run.duration = duration;
    run.warmup = warmup;
    run.band.snapshots = 50;
    return run;
}

struct Flow {
    double mean = 0.0, stderror = 0.0;
    int failed = 0;
};

Flow flowOf(const SceneDef& scene, const RunDef& run, int samples) {
    std::vector<double> q;
    Flow f;
    for (int s = 0; s < samples; ++s) {
        const SampleResult r = runSample(scene, run, sampleSeed(7, 0, s));
        EXPECT_FALSE(r.failed) << r.failure;
        if (r.failed) {
            ++f.failed;
            continue;
        }
        q.push_back(r.flowrate);
    }
    double sum = 0, ss = 0;
    for (double v : q) sum += v;
    f.mean = sum / q.size();
    for (double v : q) ss += (v - f.mean) * (v - f.mean);
    f.stderror = std::sqrt(ss / (q.size() - 1) / q.size());
    return f;
}

// kn x 100: t_c falls tenfold and the automatic dt follows it.
TEST(ExtremeScenes, HundredTimesStiffFollowsWithDt) {
    SceneDef stiff;
    stiff.contact.kn *= 100.0;
    const RunDef run = shortRun(8.0, 3.0);
    EXPECT_NEAR(resolveTimeStep(stiff, run), resolveTimeStep(SceneDef{}, run) / 10.0,
                0.01 * resolveTimeStep(SceneDef{}, run) / 10.0);
}

// Stiffer contacts with the same restitution keep the flowrate: kn x 16 with
// gamma_n and gamma_t x 4 (t_c / 4, e = 0.78 on both sides), 200 discs so the
// stiff side costs half of the 414-disc scene's (the heap still fills the
// hopper above the neck).
//
// The damping rates must scale with sqrt(kn): with kn x 100 and the same
// gamma, e rises from 0.78 to 0.975 and this 200-disc hopper's flowrate
// falls from 112 to 64 1/s (8 samples of 15 s each side): a different
// granular material, not a stiffer one. (Under the deeper 414-disc heap the
// same change moved Q by less than its 1.6% error.)
//
// Power: a 15 s window of this scene scatters by 1.0% of Q from sample to
// sample on either side (24 samples a side measured; the same seeds on both
// sides are not correlated after the warm-up, r = -0.26, so pairing buys
// nothing), so 10 samples a side give a combined standard error of about
// 0.45% of Q. The check at 3 combined errors (1.35%) then fails a true 2%
// difference about 90% of the time, and passes equal flowrates about 99% of
// the time (t with 18 degrees of freedom). The test asserts its own resolution too: if the scatter grows, it
// fails rather than silently checking less.
TEST(ExtremeScenes, SixteenTimesStiffSameRestitutionKeepsTheFlowrateToTwoPercent) {
    SceneDef soft;
    soft.particles.count = 200;
    SceneDef stiff = soft;
    stiff.contact.kn *= 16.0;
    stiff.contact.gammaN *= 4.0;
    stiff.contact.gammaT *= 4.0;
    const RunDef run = shortRun(15.0, 2.0);
    EXPECT_NEAR(resolveTimeStep(stiff, run), resolveTimeStep(soft, run) / 4.0,
                0.02 * resolveTimeStep(soft, run) / 4.0);
    const Flow a = flowOf(soft, run, 10), b = flowOf(stiff, run, 10);
    const double combined = std::hypot(a.stderror, b.stderror);
    EXPECT_LT(combined, 0.0067 * a.mean) << "the test no longer resolves 2% at 3 sigma";
    EXPECT_NEAR(b.mean, a.mean, 3.0 * combined)
        << "default " << a.mean << " +- " << a.stderror << ", stiff " << b.mean << " +- " << b.stderror;
}

// No damping and no friction: a gas of 200 discs in a closed box without
// gravity conserves kinetic + spring energy to 1e-3 over ~10^4 collisions.
TEST(ExtremeScenes, UndampedGasConservesEnergyOverManyCollisions) {
    WorldDef def;
    def.boxWidth = 10.0;
    def.periodY = 10.0;
    def.gravityY = 0.0;
    def.contact.gammaN = def.contact.gammaT = 0.0;
    def.contact.friction = 0.0;
    SceneDef scene;
    scene.contact = def.contact;
    def.dt = resolveTimeStep(scene, RunDef{});
    Boundary box;
    box.segments = {{{0.5, 0.5}, {9.5, 0.5}}, {{9.5, 0.5}, {9.5, 9.5}}, {{9.5, 9.5}, {0.5, 9.5}},
                    {{0.5, 9.5}, {0.5, 0.5}}};
    Particles p;
    Random rng(3);
    for (int i = 0; i < 200; ++i) {
        p.add(1.0 + 0.55 * (i % 15), 1.0 + 0.55 * (i / 15), 0.1585, 7.89);
        p.vx.back() = rng.uniform(-3, 3);
        p.vy.back() = rng.uniform(-3, 3);
    }
    World w(def, box, p);
    const double e0 = w.kineticEnergy() + w.contactEnergy();
    w.run(stepsFor(2.0, def.dt));
    EXPECT_NEAR(w.kineticEnergy() + w.contactEnergy(), e0, 1e-3 * e0);
}

// The default hopper without damping runs; the energy guard does not fire.
TEST(ExtremeScenes, UndampedHopperRunsWithoutTrippingTheEnergyGuard) {
    SceneDef scene;
    scene.contact.gammaN = scene.contact.gammaT = 0.0;
    const SampleResult r = runSample(scene, shortRun(6.0), 11);
    EXPECT_FALSE(r.failed) << r.failure;
    EXPECT_GT(r.refills, 0);
}

TEST(ExtremeScenes, FrictionlessFlowsAndKeepsNoTangentialHistory) {
    SceneDef scene;
    scene.contact.friction = 0.0;
    const Hopper hopper(scene.hopper);
    World w = makeWorld(scene, hopper, resolveTimeStep(scene, RunDef{}), 5);
    w.run(stepsFor(4.0, w.def().dt));
    EXPECT_TRUE(w.neighbors().pairs.xi.empty());
    EXPECT_TRUE(w.neighbors().segments.xi.empty());
    EXPECT_GT(w.neighbors().pairs.size(), 100);
    const SampleResult r = runSample(scene, shortRun(8.0), 5);
    EXPECT_FALSE(r.failed) << r.failure;
    EXPECT_GT(r.flowrate, 10.0);
}

TEST(ExtremeScenes, FrictionOneRuns) {
    SceneDef scene;
    scene.contact.friction = 1.0;
    const SampleResult r = runSample(scene, shortRun(8.0), 5);
    EXPECT_FALSE(r.failed) << r.failure;
    EXPECT_GT(r.flowrate, 10.0);
}

// Placement never overlaps; discs given overlapping by more than the guard's
// limit are rejected at t = 0 with the pair named; shallower overlaps are
// relaxed by the contact forces.
TEST(ExtremeScenes, OverlappingStartIsRejectedNamingThePair) {
    const Hopper hopper{HopperDef{}};
    WorldDef def;
    def.dt = resolveTimeStep(SceneDef{}, RunDef{});
    Particles p;
    p.add(6.0, 25.0, 0.1585, 7.89);
    p.add(6.2, 25.0, 0.1585, 7.89);  // overlap 0.117 m = 0.74 r
    p.add(3.0, 28.0, 0.1585, 7.89);
    const World w(def, hopper.boundary(), p);
    const auto f = checkGuards(w, hopper);
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->quantity, "overlap");
    EXPECT_NE(f->message.find("between particles 0 and 1"), std::string::npos) << f->message;
    EXPECT_NE(f->message.find("t = 0 s"), std::string::npos) << f->message;
    EXPECT_NE(f->message.find("smaller dt"), std::string::npos) << f->message;
}

// An obstacle that leaves gaps narrower than a disc: after the discs below
// it have drained, nothing passes; the sample ends normally with Q = 0.
TEST(ExtremeScenes, ClosedAperturesStopTheFlowAndTheRunEndsNormally) {
    SceneDef scene;
    // Gap to the wall: cos 30 + 3 sin 30 - D/2 = 0.25 m < d = 0.317 m.
    scene.hopper.obstacle->diameter = 2.0 * (std::cos(M_PI / 6) + 1.5 - 0.25);
    ASSERT_NEAR(Hopper(scene.hopper).aperture(), 0.25, 1e-12);
    const RunDef run = shortRun(12.0, 6.0);
    const SampleResult r = runSample(scene, run, 3);
    EXPECT_FALSE(r.failed) << r.failure;
    EXPECT_EQ(r.refills, 0);
    EXPECT_EQ(r.flowrate, 0.0);
    EXPECT_EQ(r.steps, stepsFor(run.duration, r.dt));
}

TEST(ExtremeScenes, VerySteepAndVeryFlatHoppersRun) {
    for (double angle : {5.0, 80.0}) {
        SCOPED_TRACE(angle);
        SceneDef scene;
        scene.hopper.angleDeg = angle;
        scene.hopper.obstacle.reset();
        const SampleResult r = runSample(scene, shortRun(8.0), 9);
        EXPECT_FALSE(r.failed) << r.failure;
        EXPECT_GT(r.refills, 0);
    }
}

// 2185 discs fill the top and continue into the bottom; refilled discs land
// on the crowded top through the minimum image without a blow-up.
TEST(ExtremeScenes, DenseScenePlacesRunsAndRefills) {
    SceneDef scene;
    scene.particles.count = 2185;
    const SampleResult r = runSample(scene, shortRun(6.0), 2);
    EXPECT_FALSE(r.failed) << r.failure;
    EXPECT_GT(r.refills, 100);
}

// A long run (130 s): the count of discs never changes, speeds stay
// bounded, no guard trips, and the refill rate of the last 60 s matches
// that of the first 60 s after warm-up within 10%.
TEST(ExtremeScenes, LongRunStaysBounded) {
    const SceneDef scene;
    const Hopper hopper(scene.hopper);
    const double dt = resolveTimeStep(scene, RunDef{});
    World w = makeWorld(scene, hopper, dt, 21);
    w.run(stepsFor(10.0, dt));
    const long long r10 = w.refills();
    w.run(stepsFor(60.0, dt));
    const long long r70 = w.refills();
    double maxSpeed = 0.0;
    for (int chunk = 0; chunk < 6; ++chunk) {
        w.run(stepsFor(10.0, dt));
        for (int i = 0; i < w.particles().size(); ++i)
            maxSpeed = std::max(maxSpeed, std::hypot(w.particles().vx[i], w.particles().vy[i]));
        ASSERT_FALSE(checkGuards(w, hopper).has_value());
    }
    EXPECT_EQ(w.particles().size(), 414);
    EXPECT_LT(maxSpeed, 40.0);  // free fall through 32 m tops out near 25 m/s
    const double early = (r70 - r10) / 60.0, late = (w.refills() - r70) / 60.0;
    EXPECT_NEAR(late, early, 0.1 * early);
    EXPECT_NEAR(w.time(), 130.0, 1e-3);  // chunks, each rounded to whole steps
}

}  // namespace
}  // namespace hopperlab
