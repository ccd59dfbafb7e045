#include "results/TrajectoryCost.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "sim/Hopper.h"
#include "sim/Random.h"
#include "sim/Sample.h"
#include "sim/TimeStep.h"
#include "results/Trajectory.h"

namespace hopperlab {

TrajectoryCount countTrajectories(const Experiment& e) {
    TrajectoryCount c;
    const auto& t = e.outputs.trajectory;
    if (!t) return c;
    const double frames = double(t->resolvedTimes(e.run.duration).size());
    for (const auto& [point, sample] : t->tasks(e.pointCount())) {
        c.files += 1.0;
        c.frames += frames;
        c.discFrames += frames * e.sceneAt(point).particles.count;
    }
    return c;
}

TrajectoryCost measureTrajectoryCost(const Experiment& e) {
    namespace fs = std::filesystem;
    const SceneDef scene = e.sceneAt(0);
    const Hopper hopper(scene.hopper);
    const World world = makeWorld(scene, hopper, resolveTimeStep(scene, e.run), sampleSeed(e.run.seed, 0, 0),
                                  e.run.integrator);
    TrajectoryFrame frame = trajectoryFrameOf(world);
    Random random(1);
    for (std::size_t i = 0; i < frame.size(); ++i) {
        frame.vx[i] = random.uniform(-3.0, 3.0);
        frame.vy[i] = random.uniform(-8.0, 1.0);
        frame.omega[i] = random.uniform(-20.0, 20.0);
    }
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/hopperlab-trajectory-cost-XXXXXX";
    if (!::mkdtemp(pattern.data()))
        throw std::runtime_error("measuring the trajectory cost: cannot make a folder in " +
                                 pattern.substr(0, pattern.rfind('/')));
    const fs::path dir = pattern;
    const TrajectoryFormat format = e.outputs.trajectory ? e.outputs.trajectory->format : TrajectoryFormat::H5md;
    const std::string file = (dir / trajectoryFileName(format, 0, 0)).string();
    // Enough frames for a few hundred thousand disc-frames (a millisecond or more of writing).
    const int frames = int(std::clamp<std::size_t>(200000 / std::max<std::size_t>(frame.size(), 1), 20, 1000));
    TrajectoryCost cost;
    try {
        struct Written {
            double fileSeconds = 0.0, frameSeconds = 0.0, bytes = 0.0;
        };
        // Creating, syncing and closing the file is timed apart from the frames.
        auto writeFrames = [&](int count) {
            std::error_code ignored;
            fs::remove(file, ignored);
            TrajectoryHeader header;
            header.boxWidth = scene.hopper.boxWidth;
            header.boxHeight = scene.hopper.boxHeight;
            using Clock = std::chrono::steady_clock;
            auto seconds = [](Clock::time_point a, Clock::time_point b) {
                return std::chrono::duration<double>(b - a).count();
            };
            Written w;
            const Clock::time_point opening = Clock::now();
            auto writer = openTrajectory(format, file, header);
            const Clock::time_point opened = Clock::now();
            for (int k = 0; k < count; ++k) {
                frame.step = k;
                writer->write(frame);
            }
            const Clock::time_point closing = Clock::now();
            writer->close();
            w.fileSeconds = seconds(opening, opened) + seconds(closing, Clock::now());
            w.frameSeconds = seconds(opened, closing);
            struct stat st {};
            w.bytes = ::stat(file.c_str(), &st) == 0 ? double(st.st_size) : 0.0;
            return w;
        };
        writeFrames(1);  // the library's own start-up (HDF5's), not a file's cost
        const Written one = writeFrames(1), many = writeFrames(frames);
        const double discs = double(frame.size());
        cost.secondsPerDiscFrame = many.frameSeconds / (double(frames) * discs);
        cost.secondsPerFile = many.fileSeconds;
        // One frame against many: the bytes of a frame, the rest a file's headers.
        cost.bytesPerDiscFrame = std::max(0.0, (many.bytes - one.bytes) / (double(frames - 1) * discs));
        cost.bytesPerFile = std::max(0.0, one.bytes - cost.bytesPerDiscFrame * discs);
    } catch (const std::exception& err) {
        std::error_code ignored;
        fs::remove_all(dir, ignored);
        throw std::runtime_error(std::string("measuring the trajectory cost: ") + err.what());
    }
    std::error_code ignored;
    fs::remove_all(dir, ignored);
    return cost;
}

}  // namespace hopperlab
