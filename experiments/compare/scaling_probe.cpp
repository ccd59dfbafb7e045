// The cost of one particle-step in steady flow, next to the contact work
// that explains it (scaling.sh calls this once per particle count):
//
//   scaling_probe FILE.yaml [--census-every SECONDS]
//
// Builds point 0, sample 0 of FILE as `hopperlab run` would (same placement,
// dt and integrator), runs the warm-up untimed, then times the measured
// window [warmup, duration] in chunks of SECONDS simulated time (default
// 0.1). Between chunks, untimed, a census counts the closed contacts
// (World::census), so the mean coordination number Z is the one the timed
// steps worked on. Prints one line of whitespace-separated fields, the names
// on a '#' line above:
//   N dt steps wall_s cpu_s ns_per_particle_step(wall) ns_per_particle_step(cpu)
//   Z candidates_per_disc steps_per_rebuild refills
//   Z_first_half Z_second_half ns_cpu_first_half ns_cpu_second_half
// CPU is this thread's CPU time, which load from other processes disturbs less.
// The two halves of the window say whether the flow was steady: a heap
// still forming shows up as Z and cost moving between them.
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "experiment/ExperimentLoader.h"
#include "sim/Hopper.h"
#include "sim/Random.h"
#include "sim/Sample.h"
#include "sim/TimeStep.h"

using namespace hopperlab;

namespace {

double threadCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
    std::string file;
    double every = 0.1;
    for (int a = 1; a < argc; ++a) {
        if (std::strcmp(argv[a], "--census-every") == 0 && a + 1 < argc) every = std::atof(argv[++a]);
        else if (argv[a][0] != '-' && file.empty()) file = argv[a];
        else {
            std::fprintf(stderr, "usage: scaling_probe FILE.yaml [--census-every SECONDS]\n");
            return 2;
        }
    }
    if (file.empty() || !(every > 0.0)) {
        std::fprintf(stderr, "usage: scaling_probe FILE.yaml [--census-every SECONDS]\n");
        return 2;
    }
    Experiment e;
    try {
        e = loadExperiment(file);
    } catch (const InputError& err) {
        std::fprintf(stderr, "error: %s\n", err.what());
        return 2;
    }
    const SceneDef scene = e.sceneAt(0);
    const Hopper hopper(scene.hopper);
    const double dt = resolveTimeStep(scene, e.run);
    World world = makeWorld(scene, hopper, dt, sampleSeed(e.run.seed, 0, 0), e.run.integrator);
    world.run(stepsFor(e.run.warmup, dt));

    const long long window = stepsFor(e.run.duration, dt) - world.steps();
    const long long chunk = std::max<long long>(1, stepsFor(every, dt));
    const long long rebuilds0 = world.neighbors().rebuilds(), refills0 = world.refills();
    double wall = 0.0, cpu = 0.0, z = 0.0, candidates = 0.0;
    int censuses = 0;
    struct Half {
        double z = 0.0, cpu = 0.0;
        long long steps = 0;
        int censuses = 0;
    } halves[2];
    for (long long done = 0; done < window;) {
        const ContactCensus c = world.census();
        Half& half = halves[2 * done < window ? 0 : 1];
        z += c.perDisc();
        half.z += c.perDisc();
        ++half.censuses;
        candidates += double(c.candidatePairs) / c.discs;
        ++censuses;
        const long long n = std::min(chunk, window - done);
        const double cpu0 = threadCpuSeconds();
        const auto t0 = std::chrono::steady_clock::now();
        world.run(n);
        wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double spent = threadCpuSeconds() - cpu0;
        cpu += spent;
        half.cpu += spent;
        half.steps += n;
        done += n;
    }
    auto halfZ = [&](const Half& h) { return h.censuses ? h.z / h.censuses : 0.0; };
    auto halfNs = [&](const Half& h) {
        return h.steps ? 1e9 * h.cpu / (double(h.steps) * world.particles().size()) : 0.0;
    };
    const double particleSteps = double(window) * world.particles().size();
    std::printf("# N dt steps wall_s cpu_s ns/p-step(wall) ns/p-step(cpu) Z candidates/disc steps/rebuild refills"
                " Z(1st half) Z(2nd half) ns/p-step(cpu, 1st half) ns/p-step(cpu, 2nd half)\n");
    std::printf("%d %.6g %lld %.4f %.4f %.4f %.4f %.4f %.4f %.2f %lld %.4f %.4f %.4f %.4f\n",
                world.particles().size(), dt, window, wall, cpu, 1e9 * wall / particleSteps,
                1e9 * cpu / particleSteps, z / censuses, candidates / censuses,
                double(window) / double(world.neighbors().rebuilds() - rebuilds0), world.refills() - refills0,
                halfZ(halves[0]), halfZ(halves[1]), halfNs(halves[0]), halfNs(halves[1]));
    return 0;
}
