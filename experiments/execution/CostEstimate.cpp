#include "execution/CostEstimate.h"

#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "experiment/OutputNames.h"
#include "sim/Hopper.h"
#include "execution/ParallelFor.h"
#include "sim/Random.h"
#include "sim/Sample.h"
#include "sim/TimeStep.h"

namespace hopperlab {

namespace {

// Per disc of a running sample: 13 doubles of state, about 4 neighbour pairs
// (two indices, the tangential spring, a sort key) plus the Verlet-list
// reference positions and cell list, and the Gear predictor's derivatives.
constexpr double kBytesPerParticle = 640.0;
// Per band entry: density and velocity doubles in each sample's result, and
// the [P, S, K] copies the results file is written from.
constexpr double kBytesPerBandEntry = 32.0;
// Per disc of a captured frame: x, y, radius, speed.
constexpr double kBytesPerFrameDisc = 32.0;
// The RGBA image, the GL framebuffer and the PNG row buffers.
constexpr double kBytesPerPixel = 12.0;

double readNumber(const char* path) {
    std::ifstream in(path);
    std::string word;
    if (!(in >> word) || word == "max") return 0.0;
    return std::strtod(word.c_str(), nullptr);
}

}  // namespace

int concurrentTasks(const Experiment& e, int jobs) {
    return int(std::min<double>(jobs, double(e.pointCount()) * e.run.samples));
}

MemoryEstimate estimateMemory(const Experiment& e, int jobs) {
    MemoryEstimate m;
    m.liveSamples = concurrentTasks(e, jobs);
    int largestCount = 0;
    for (int k = 0; k < e.pointCount(); ++k) largestCount = std::max(largestCount, e.sceneAt(k).particles.count);
    m.particleBytes = double(m.liveSamples) * largestCount * kBytesPerParticle;
    m.bandBytes = double(e.pointCount()) * e.run.samples * e.run.band.snapshots * kBytesPerBandEntry;

    auto countOf = [&](int point) { return double(e.sceneAt(point).particles.count); };
    auto addFrames = [&](const std::vector<int>& points, double framesPerPoint) {
        if (points.empty())
            for (int k = 0; k < e.pointCount(); ++k) m.frameBytes += framesPerPoint * countOf(k) * kBytesPerFrameDisc;
        for (int k : points) m.frameBytes += framesPerPoint * countOf(k) * kBytesPerFrameDisc;
        m.frameCount += framesPerPoint * double(points.empty() ? e.pointCount() : points.size());
    };
    double largestImage = 0.0;
    auto image = [&](const ImageSize& s) { largestImage = std::max(largestImage, double(s.width) * s.height); };
    if (const auto& s = e.outputs.snapshots) {
        const double times = s->every ? std::floor(e.run.duration / *s->every) + 1.0 : double(s->times.size());
        addFrames(s->points, times * double(s->samples.size()));
        image(s->size);
    }
    for (const PanelOutputs& p : e.outputs.panels) {
        addFrames(p.points, 1.0);
        image(p.size);
    }
    for (const PlotOutputs& p : e.outputs.plots) image(p.size);
    m.imageBytes = largestImage * kBytesPerPixel;
    return m;
}

double totalParticleSteps(const Experiment& e) {
    double total = 0.0;
    for (int k = 0; k < e.pointCount(); ++k) {
        const SceneDef s = e.sceneAt(k);
        total += double(stepsFor(e.run.duration, resolveTimeStep(s, e.run))) * s.particles.count * e.run.samples;
    }
    return total;
}

double calibrateRate(const Experiment& e, double maxWallSeconds, double& wallUsed) {
    const SceneDef scene = e.sceneAt(0);
    const Hopper hopper(scene.hopper);
    const double dt = resolveTimeStep(scene, e.run);
    World world = makeWorld(scene, hopper, dt, sampleSeed(e.run.seed, 0, 0), e.run.integrator);
    const long long wanted = std::min<long long>(stepsFor(1.0, dt), 200000);
    // Chunks of about 1e5 particle-steps, so a huge scene stops on time.
    const long long chunk = std::max<long long>(1, 100000 / std::max(1, scene.particles.count));
    const auto start = std::chrono::steady_clock::now();
    long long steps = 0;
    do {
        const long long n = std::min(chunk, wanted - steps);
        world.run(n);
        steps += n;
        wallUsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    } while (steps < wanted && wallUsed < maxWallSeconds);
    return double(steps) * scene.particles.count / std::max(wallUsed, 1e-9);
}

std::vector<int> probePoints(int points, int probes) {
    // One probe per block of P/K consecutive points, at an offset inside the
    // block that moves on by the golden ratio from block to block: with a
    // fixed offset, a block as long as the inner axis (or a divisor of it)
    // would probe the same inner value every time.
    std::vector<int> picked;
    const int k = std::min(points, probes);
    for (int i = 0; i < k; ++i) {
        const long long begin = (long long)i * points / k, end = (long long)(i + 1) * points / k;
        const double offset = std::fmod(0.5 + 0.6180339887498949 * i, 1.0);
        picked.push_back(int(begin + std::min<long long>(end - begin - 1, (long long)(offset * double(end - begin)))));
    }
    return picked;
}

ProbeEstimate probeCost(const Experiment& e, int probes, int jobs) {
    ProbeEstimate est;
    for (int point : probePoints(e.pointCount(), probes)) {
        ProbeSample probe;
        probe.point = point;
        est.probes.push_back(probe);
    }
    const auto start = std::chrono::steady_clock::now();
    parallelFor(int(est.probes.size()), jobs, [&](int k) {
        ProbeSample& probe = est.probes[k];
        const SceneDef scene = e.sceneAt(probe.point);
        probe.particleSteps =
            double(stepsFor(e.run.duration, resolveTimeStep(scene, e.run))) * scene.particles.count;
        try {
            const SampleResult r = runSample(scene, e.run, sampleSeed(e.run.seed, std::uint64_t(probe.point), 0));
            probe.wallSeconds = r.wallSeconds;
            probe.flowrate = r.flowrate;
            if (r.failed) probe.failure = r.failure;
        } catch (const std::exception& ex) {
            probe.failure = ex.what();
        }
    });
    est.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // A failed sample stopped early, so its cost says nothing of a full one.
    // The ratio of the probes' total wall to their total particle-steps
    // weighs each probe by its size, as the experiment's own points will be
    // (a sweep over the particle count is mostly its largest counts); its
    // standard error is the usual one of a ratio estimator.
    std::vector<const ProbeSample*> ran;
    for (const ProbeSample& p : est.probes)
        if (p.failure.empty() && p.particleSteps > 0.0) ran.push_back(&p);
    if (ran.empty()) return est;
    double wall = 0.0, size = 0.0;
    for (const ProbeSample* p : ran) wall += p->wallSeconds, size += p->particleSteps;
    const double ratio = wall / size, n = double(ran.size());
    double squares = 0.0;
    for (const ProbeSample* p : ran) squares += std::pow(p->wallSeconds - ratio * p->particleSteps, 2);
    est.nsPerParticleStep = 1e9 * ratio;
    est.nsError = n > 1 ? 1e9 * std::sqrt(squares / (n * (n - 1))) / (size / n) : 0.0;
    const double steps = totalParticleSteps(e);
    est.coreSeconds = steps * est.nsPerParticleStep * 1e-9;
    est.coreSecondsError = steps * est.nsError * 1e-9;
    return est;
}

double availableMemoryBytes() {
    double available = 0.0;
    std::ifstream meminfo("/proc/meminfo");
    for (std::string key; meminfo >> key;) {
        double kib = 0.0;
        meminfo >> kib;
        if (key == "MemAvailable:") available = kib * 1024.0;
        meminfo.ignore(1 << 10, '\n');
    }
    auto lower = [&](double limit) {
        if (limit > 0.0) available = available > 0.0 ? std::min(available, limit) : limit;
    };
    const double cgroupMax = readNumber("/sys/fs/cgroup/memory.max");
    if (cgroupMax > 0.0) lower(std::max(0.0, cgroupMax - readNumber("/sys/fs/cgroup/memory.current")));
    rlimit as{};
    if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) lower(double(as.rlim_cur));
    return available;
}

FigureCount countFigures(const Experiment& e) {
    FigureCount f;
    auto add = [&](double files, const ImageSize& size) {
        f.pixels += files * double(size.width) * size.height;
        if (double(size.width) * size.height > double(f.largest.width) * f.largest.height) f.largest = size;
    };
    if (const auto& s = e.outputs.snapshots) {
        const double points = s->points.empty() ? double(e.pointCount()) : double(s->points.size());
        const double frames = points * double(s->samples.size()) * double(s->resolvedTimes(e.run.duration).size());
        f.frames += frames;
        add(frames, s->size);
    }
    for (const PanelOutputs& p : e.outputs.panels) {
        f.frames += 1.0;
        add(1.0, p.size);
    }
    for (const PlotOutputs& p : e.outputs.plots) {
        const double files = double(plotFiles(p).size());
        f.plots += files;
        add(files, p.size);
    }
    return f;
}

double resultsBytes(const Experiment& e) {
    const double samples = double(e.pointCount()) * e.run.samples;
    const double perCopy = samples * (e.run.band.snapshots * 16.0 + 512.0);
    return 2.0 * perCopy;
}

double freeDiskBytes(const std::string& dir) {
    namespace fs = std::filesystem;
    fs::path at = fs::absolute(dir.empty() ? fs::path(".") : fs::path(dir));
    std::error_code ec;
    while (!fs::exists(at, ec) && at.has_parent_path() && at.parent_path() != at) at = at.parent_path();
    struct statvfs st {};
    if (statvfs(at.c_str(), &st) != 0) return 0.0;
    return double(st.f_bavail) * double(st.f_frsize);
}

double budgetHours(const std::optional<double>& flag) {
    if (flag) return *flag;
    const char* text = std::getenv("HOPPERLAB_BUDGET_HOURS");
    if (!text || !*text) return kDefaultBudgetHours;
    char* end = nullptr;
    const double hours = std::strtod(text, &end);
    if (*end != '\0' || !(hours > 0.0) || !std::isfinite(hours))
        throw InputError("environment", {}, "HOPPERLAB_BUDGET_HOURS",
                         "expected a positive number of hours, got '" + std::string(text) + "'");
    return hours;
}

bool askToStartAnyway(const std::string& what, const std::string& howToLower) {
    if (isatty(STDIN_FILENO) && isatty(STDERR_FILENO)) {
        std::fprintf(stderr, "%s.\nStart it anyway? [y/N] ", what.c_str());
        std::string answer;
        std::getline(std::cin, answer);
        return answer == "y" || answer == "Y" || answer == "yes";
    }
    std::fprintf(stderr, "error: %s; not started. Pass --yes to start it anyway, or %s.\n", what.c_str(),
                 howToLower.c_str());
    return false;
}

std::string formatBytes(double bytes) {
    const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    int u = 0;
    while (bytes >= 1024.0 && u < 6) bytes /= 1024.0, ++u;
    char text[64];
    std::snprintf(text, sizeof text, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
    return text;
}

std::string formatDuration(double seconds) {
    char text[64];
    if (seconds < 10.0)
        std::snprintf(text, sizeof text, "%.2g s", seconds);
    else if (seconds < 120.0)
        std::snprintf(text, sizeof text, "%.0f s", seconds);
    else if (seconds < 7200.0)
        std::snprintf(text, sizeof text, "%.0f min", seconds / 60.0);
    else if (seconds < 3 * 86400.0)
        std::snprintf(text, sizeof text, "%.1f h", seconds / 3600.0);
    else
        std::snprintf(text, sizeof text, "%.3g days", seconds / 86400.0);
    return text;
}

}  // namespace hopperlab
