// Where the time of one hopperlab step goes, stage by stage, in steady flow.
//
//   stages_bench [FILE.yaml] [--settle SECONDS] [google-benchmark flags]
//
// Builds point 0, sample 0 of FILE (default experiments/compare/default_scene.yaml),
// runs it SECONDS of simulated time (default 10, past the warm-up, so the heap has
// formed) plus one second that measures the rebuild rate, then times on copies of that state:
//   step            World::step(), the whole thing (advances the settled world)
//   pair_forces     addPairForces over the Verlet candidates
//   segment/corner/obstacle_forces   the wall loops
//   needs_rebuild   the per-step skin check
//   rebuild         one NeighborList::rebuild (cell list, sort, spring carry-over)
//   integrate       the two half-kicks and the drift: a replica of World's loops,
//                   which are private (same arithmetic, same arrays)
// and prints the counts that explain them (candidates, touching contacts,
// steps per rebuild), plus a per-step budget with the rebuild amortised.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "sim/ContactForces.h"
#include "experiment/ExperimentLoader.h"
#include "sim/Hopper.h"
#include "sim/Random.h"
#include "sim/Sample.h"
#include "sim/TimeStep.h"

using namespace hopperlab;

namespace {

struct State {
    SceneDef scene;
    double dt = 0.0;
    std::unique_ptr<Hopper> hopper;
    std::unique_ptr<World> world;  // settled
    double stepsPerRebuild = 0.0;
};

State g;

// Advances the settled world itself (World is move-only); the other stages
// work on copies of its particles and lists.
void BM_Step(benchmark::State& st) {
    World& w = *g.world;
    for (auto _ : st) w.step();
    st.counters["particle_steps/s"] =
        benchmark::Counter(double(st.iterations()) * w.particles().size(), benchmark::Counter::kIsRate);
}

void BM_PairForces(benchmark::State& st) {
    Particles p = g.world->particles();
    PairContacts pairs = g.world->neighbors().pairs;
    const HookeHistoryLaw law = HookeHistoryLaw::fromDef(g.scene.contact);
    for (auto _ : st) {
        double worst = addPairForces(p, pairs, law, g.world->def().periodY, g.dt);
        benchmark::DoNotOptimize(worst);
    }
}

template <class Fn>
void featureBench(benchmark::State& st, FeatureContacts NeighborList::*list, Fn fn) {
    Particles p = g.world->particles();
    FeatureContacts c = g.world->neighbors().*list;
    const HookeHistoryLaw law = HookeHistoryLaw::fromDef(g.scene.contact);
    for (auto _ : st) {
        double worst = fn(p, c, g.world->boundary(), law, g.dt);
        benchmark::DoNotOptimize(worst);
    }
}
void BM_SegmentForces(benchmark::State& st) { featureBench(st, &NeighborList::segments, addSegmentForces); }
void BM_CornerForces(benchmark::State& st) { featureBench(st, &NeighborList::corners, addCornerForces); }
void BM_ObstacleForces(benchmark::State& st) { featureBench(st, &NeighborList::obstacle, addObstacleForces); }

void BM_NeedsRebuild(benchmark::State& st) {
    const NeighborList& nl = g.world->neighbors();
    const Particles& p = g.world->particles();
    for (auto _ : st) benchmark::DoNotOptimize(nl.needsRebuild(p));
}

void BM_Rebuild(benchmark::State& st) {
    NeighborList nl = g.world->neighbors();
    const Particles& p = g.world->particles();
    const bool friction = HookeHistoryLaw::fromDef(g.scene.contact).friction;
    for (auto _ : st) nl.rebuild(p, g.world->boundary(), friction);
}

// World::halfKick + drift + halfKick and the force reset, replicated.
void BM_Integrate(benchmark::State& st) {
    Particles p = g.world->particles();
    const double dt = g.dt, h = 0.5 * dt, Ly = g.world->def().periodY, gy = g.world->def().gravityY;
    long long refills = 0;
    const int n = p.size();
    for (auto _ : st) {
        for (int i = 0; i < n; ++i) {
            p.vx[i] += h * p.fx[i] * p.invMass[i];
            p.vy[i] += h * p.fy[i] * p.invMass[i];
        }
        for (int i = 0; i < n; ++i) p.omega[i] += h * p.torque[i] * p.invInertia[i];
        for (int i = 0; i < n; ++i) {
            p.x[i] += dt * p.vx[i];
            p.y[i] += dt * p.vy[i];
            if (p.y[i] < 0.0) {
                p.y[i] += Ly;
                ++refills;
            } else if (p.y[i] >= Ly) {
                p.y[i] -= Ly;
                --refills;
            }
        }
        for (int i = 0; i < n; ++i) {
            p.fx[i] = 0.0;
            p.fy[i] = p.mass[i] * gy;
        }
        std::fill(p.torque.begin(), p.torque.end(), 0.0);
        for (int i = 0; i < n; ++i) {
            p.vx[i] += h * p.fx[i] * p.invMass[i];
            p.vy[i] += h * p.fy[i] * p.invMass[i];
        }
        for (int i = 0; i < n; ++i) p.omega[i] += h * p.torque[i] * p.invInertia[i];
        // Keep the state from drifting away between iterations.
        p.x = g.world->particles().x;
        p.y = g.world->particles().y;
        p.vx = g.world->particles().vx;
        p.vy = g.world->particles().vy;
        benchmark::ClobberMemory();
    }
    benchmark::DoNotOptimize(refills);
}

// The copies inside BM_Integrate, timed alone so they can be subtracted.
void BM_IntegrateCopyOverhead(benchmark::State& st) {
    Particles p = g.world->particles();
    for (auto _ : st) {
        p.x = g.world->particles().x;
        p.y = g.world->particles().y;
        p.vx = g.world->particles().vx;
        p.vy = g.world->particles().vy;
        benchmark::ClobberMemory();
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::string file = "experiments/compare/default_scene.yaml";
    double settle = 10.0;
    std::vector<char*> rest{argv[0]};
    for (int a = 1; a < argc; ++a) {
        if (std::strcmp(argv[a], "--settle") == 0 && a + 1 < argc) settle = std::atof(argv[++a]);
        else if (argv[a][0] != '-') file = argv[a];
        else rest.push_back(argv[a]);
    }
    const Experiment e = loadExperiment(file);
    g.scene = e.sceneAt(0);
    g.dt = resolveTimeStep(g.scene, e.run);
    g.hopper = std::make_unique<Hopper>(g.scene.hopper);
    g.world = std::make_unique<World>(makeWorld(g.scene, *g.hopper, g.dt, sampleSeed(e.run.seed, 0, 0)));
    g.world->run(stepsFor(settle, g.dt));
    {
        // Rebuild frequency in steady flow: one more simulated second.
        World& w = *g.world;
        const long long r0 = w.neighbors().rebuilds(), steps = stepsFor(1.0, g.dt);
        const auto t0 = std::chrono::steady_clock::now();
        w.run(steps);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        g.stepsPerRebuild = double(steps) / double(w.neighbors().rebuilds() - r0);
        std::printf("# %s, point 0 sample 0, settled %.1f s; N = %d, dt = %.5g s\n", file.c_str(), settle,
                    g.world->particles().size(), g.dt);
        std::printf("# steady flow, 1 s simulated: %.3g particle-steps/s, %.1f steps per neighbour rebuild\n",
                    double(steps) * w.particles().size() / wall, g.stepsPerRebuild);
    }
    const NeighborList& nl = g.world->neighbors();
    const int n = g.world->particles().size();
    const ContactCensus census = g.world->census();
    std::printf("# candidates: %d pairs (%.2f per disc, %d touching), %d segment, %d corner, %d obstacle "
                "(%d touching); Z = %.2f closed contacts per disc\n",
                census.candidatePairs, double(census.candidatePairs) / n, census.touchingPairs, nl.segments.size(),
                nl.corners.size(), nl.obstacle.size(), census.touchingWalls, census.perDisc());
    std::fflush(stdout);

    benchmark::RegisterBenchmark("step", BM_Step);
    benchmark::RegisterBenchmark("pair_forces", BM_PairForces);
    benchmark::RegisterBenchmark("segment_forces", BM_SegmentForces);
    benchmark::RegisterBenchmark("corner_forces", BM_CornerForces);
    benchmark::RegisterBenchmark("obstacle_forces", BM_ObstacleForces);
    benchmark::RegisterBenchmark("needs_rebuild", BM_NeedsRebuild);
    benchmark::RegisterBenchmark("rebuild", BM_Rebuild);
    benchmark::RegisterBenchmark("integrate_replica", BM_Integrate);
    benchmark::RegisterBenchmark("integrate_copy_overhead", BM_IntegrateCopyOverhead);
    int bargc = int(rest.size());
    benchmark::Initialize(&bargc, rest.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
