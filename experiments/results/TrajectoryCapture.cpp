#include "results/TrajectoryCapture.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

#include "experiment/ExperimentLoader.h"
#include "sim/TimeStep.h"

namespace hopperlab {

TrajectoryCapture::TrajectoryCapture(const Experiment& e, std::string folder, Provenance provenance)
    : experiment_(e), folder_(std::move(folder)), provenance_(std::move(provenance)) {
    if (const auto& t = e.outputs.trajectory)
        for (const auto& task : t->tasks(e.pointCount())) wanted_[task] = t->resolvedTimes(e.run.duration);
}

void TrajectoryCapture::configure(int point, int sample, SampleHooks& hooks) {
    const auto it = wanted_.find({point, sample});
    if (it == wanted_.end()) return;
    const Experiment& e = experiment_;
    const TrajectoryFormat format = e.outputs.trajectory->format;
    // A replay writes its one sample under the replayed sample's name.
    const SampleOrigin named = trajectoryNameOf(e, point, sample);
    const std::string path = trajectoryPath(e, point, sample);
    const std::size_t frames = it->second.size();

    TrajectoryHeader header;
    const SceneDef scene = e.sceneAt(point);
    header.provenance = provenance_;
    header.boxWidth = scene.hopper.boxWidth;
    header.boxHeight = scene.hopper.boxHeight;
    header.largestDiameter = scene.particles.diameter * (1.0 + scene.particles.polydispersity);
    header.point = named.point;
    header.sample = named.sample;
    header.seed = e.seedOf(point, sample);
    header.pointLabel = e.pointLabel(point);
    header.dt = resolveTimeStep(scene, e.run);
    header.experimentYaml = resolvedYaml(e);

    FrameHook& hook = hooks.frames.emplace_back();
    hook.times = it->second;
    // Shared by the hook's calls: how many frames this sample has written.
    auto count = std::make_shared<std::size_t>(0);
    hook.onFrame = [this, point, sample, path, header, frames, format, count](const World& world, const Hopper&) {
        const std::pair<int, int> key{point, sample};
        TrajectoryWriter* writer = nullptr;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (firstError_) return;  // the run fails at finish(); no point going on
            auto found = open_.find(key);
            if (found == open_.end()) {
                // trajectories/<name> in the folder that stands for the output folder.
                const std::string file = folder_ + "/" + fs::path(path).filename().string();
                // A resumed or repeated task starts its file again.
                ::unlink(file.c_str());
                try {
                    found = open_.emplace(key, openTrajectory(format, file, header)).first;
                } catch (...) {
                    firstError_ = std::current_exception();
                    return;
                }
            }
            writer = found->second.get();
        }
        try {
            writer->write(trajectoryFrameOf(world));
            if (++*count == frames) {
                writer->close();
                std::lock_guard<std::mutex> lock(mutex_);
                open_.erase(key);
                written_.push_back(path);
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!firstError_) firstError_ = std::current_exception();
        }
    };
}

std::vector<std::string> TrajectoryCapture::finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [key, writer] : open_) {
        try {
            writer->close();
            written_.push_back(trajectoryPath(experiment_, key.first, key.second));
        } catch (...) {
            if (!firstError_) firstError_ = std::current_exception();
        }
    }
    open_.clear();
    if (firstError_) std::rethrow_exception(firstError_);
    std::sort(written_.begin(), written_.end());
    return written_;
}

}  // namespace hopperlab
