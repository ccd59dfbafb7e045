#include "CostEstimate.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "Hopper.h"
#include "Random.h"
#include "Sample.h"
#include "TimeStep.h"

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
