#include "figures/FrameCapture.h"

#include <algorithm>
#include <cmath>

#include "experiment/OutputNames.h"
#include "experiment/SceneParameters.h"

namespace hopperlab {

namespace {

// Speeds of the discs of the packing in the converging part (neck < y <
// wallTop): those touching at least two others (centres within 1.05 times
// the sum of radii). The refill falling onto the heap from the top is
// dilute and left out, as is the free fall below the neck.
std::vector<double> heapSpeeds(const render::SnapshotFrame& f, double neck, double wallTop) {
    std::vector<std::size_t> inside;
    for (std::size_t i = 0; i < f.speed.size(); ++i)
        if (f.y[i] > neck && f.y[i] < wallTop && std::isfinite(f.speed[i])) inside.push_back(i);
    std::vector<double> speeds;
    for (std::size_t a : inside) {
        int touching = 0;
        for (std::size_t b : inside) {
            if (a == b) continue;
            const double reach = 1.05 * (f.radius[a] + f.radius[b]);
            const double dx = f.x[a] - f.x[b], dy = f.y[a] - f.y[b];
            if (dx * dx + dy * dy < reach * reach && ++touching == 2) break;
        }
        if (touching >= 2) speeds.push_back(f.speed[a]);
    }
    return speeds;
}

}  // namespace

render::SnapshotFrame frameOf(const World& world, const Hopper& hopper, const std::string& caption,
                              double bandHalfHeight) {
    render::SnapshotFrame f;
    f.boxWidth = hopper.def().boxWidth;
    f.boxHeight = hopper.def().boxHeight;
    const double Ly = f.boxHeight;
    // Walls are stored unwrapped (a side wall may run past y = Ly); draw each
    // piece and its image one period down so the box shows the whole wall.
    for (const WallSegment& s : hopper.boundary().segments)
        for (double shift : {0.0, -Ly}) {
            const double y0 = s.a.y + shift, y1 = s.b.y + shift;
            if (std::max(y0, y1) < 0.0 || std::min(y0, y1) > Ly) continue;
            f.walls.push_back({s.a.x, y0, s.b.x, y1});
        }
    f.wallRadius = hopper.def().wallThickness;
    if (const auto& o = hopper.boundary().obstacle) f.obstacles.push_back({o->centre.x, o->centre.y, o->radius});
    if (bandHalfHeight > 0.0) {
        // As sim/Probes.cpp measures it.
        const double y0 = hopper.neckHeight(), cx = hopper.centreX(), half = 0.5 * hopper.def().neckWidth;
        f.band = render::Region{cx - half, y0 - bandHalfHeight, cx + half, y0 + bandHalfHeight};
    }
    const Particles& p = world.particles();
    f.x = p.x;
    f.y = p.y;
    f.radius = p.radius;
    f.speed.resize(p.size());
    for (int i = 0; i < p.size(); ++i) f.speed[i] = std::hypot(p.vx[i], p.vy[i]);
    f.time = world.time();
    f.caption = caption;
    return f;
}

FrameCapture::FrameCapture(const Experiment& e) {
    auto pointsOf = [&](const std::vector<int>& listed) {
        std::vector<int> v = listed;
        if (v.empty())
            for (int k = 0; k < e.pointCount(); ++k) v.push_back(k);
        return v;
    };
    if (const auto& s = e.outputs.snapshots)
        for (int point : pointsOf(s->points))
            for (int sample : s->samples)
                for (double t : s->resolvedTimes(e.run.duration)) wanted_[{point, sample}].push_back(t);
    for (const PanelOutputs& panel : e.outputs.panels)
        for (int point : pointsOf(panel.points)) wanted_[{point, panel.sample}].push_back(panel.time);
    for (auto& [key, times] : wanted_) {
        std::sort(times.begin(), times.end());
        times.erase(std::unique(times.begin(), times.end()), times.end());
    }
    for (int k = 0; k < e.pointCount(); ++k) captions_.push_back(pointCaption(e, k));
    bandHalfHeight_ = e.run.band.halfHeight;
}

void FrameCapture::configure(int point, int sample, SampleHooks& hooks) {
    const auto it = wanted_.find({point, sample});
    if (it == wanted_.end()) return;
    FrameHook& hook = hooks.frames.emplace_back();
    hook.times = it->second;
    const std::string caption = captions_[point];
    hook.onFrame = [this, point, sample, caption](const World& world, const Hopper& hopper) {
        render::SnapshotFrame frame = frameOf(world, hopper, caption, bandHalfHeight_);
        const double neck = hopper.neckHeight();
        const double wallTop = hopper.tanAngle() > 0.0
                                   ? neck + (hopper.centreX() - 0.5 * hopper.def().neckWidth) / hopper.tanAngle()
                                   : frame.boxHeight;
        const std::vector<double> heap = heapSpeeds(frame, neck, wallTop);
        std::lock_guard<std::mutex> lock(mutex_);
        heapSpeeds_.insert(heapSpeeds_.end(), heap.begin(), heap.end());
        frames_[{point, sample}].push_back(std::move(frame));
    };
}

const std::vector<render::SnapshotFrame>* FrameCapture::frames(int point, int sample) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = frames_.find({point, sample});
    return it == frames_.end() ? nullptr : &it->second;
}

const render::SnapshotFrame* FrameCapture::frameAt(int point, int sample, double time) const {
    const auto* list = frames(point, sample);
    if (!list || list->empty()) return nullptr;
    const render::SnapshotFrame* best = &list->front();
    for (const auto& f : *list)
        if (std::fabs(f.time - time) < std::fabs(best->time - time)) best = &f;
    return best;
}

double FrameCapture::heapSpeedQuantile(double q) const {
    std::vector<double> speeds;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        speeds = heapSpeeds_;
    }
    if (speeds.empty()) return 0.0;
    const std::size_t k = std::min(speeds.size() - 1, static_cast<std::size_t>(q * (speeds.size() - 1) + 0.5));
    std::nth_element(speeds.begin(), speeds.begin() + k, speeds.end());
    return speeds[k];
}

}  // namespace hopperlab
