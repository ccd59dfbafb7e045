#pragma once
#include <map>
#include <mutex>
#include <set>
#include <tuple>
#include <vector>

#include "experiment/Experiment.h"
#include "render/RenderApi.h"
#include "sim/Sample.h"

namespace hopperlab {

// Copies the discs, walls and obstacle of a running sample into render
// frames at the times the outputs ask for (snapshot series and panels).
// Only the (point, sample) pairs that some figure uses get hooks, so a run
// without figures pays nothing.
class FrameCapture {
public:
    explicit FrameCapture(const Experiment& experiment);

    bool empty() const { return wanted_.empty(); }
    // Adds frame times and the copying hook for one task; thread-safe.
    void configure(int point, int sample, SampleHooks& hooks);

    // Frames of one (point, sample) in time order, with their times.
    const std::vector<render::SnapshotFrame>* frames(int point, int sample) const;
    // The frame of (point, sample) nearest to `time`, or null.
    const render::SnapshotFrame* frameAt(int point, int sample, double time) const;
    // The q-quantile (0..1), over every frame captured, of the speeds of the
    // packed discs (touching two others) in the converging part of the
    // hopper (above the neck, below the top of the inclined walls), m/s: the
    // heap and the neck, not the free fall below the neck nor the refill
    // falling onto the heap; 0 if none.
    double heapSpeedQuantile(double q) const;

private:
    std::map<std::pair<int, int>, std::vector<double>> wanted_;  // times per (point, sample)
    std::map<std::pair<int, int>, std::vector<render::SnapshotFrame>> frames_;
    std::vector<std::string> captions_;
    double bandHalfHeight_ = 0.0;
    std::vector<double> heapSpeeds_;
    mutable std::mutex mutex_;
};

// One instant of a world as a render frame, with the neck band
// |y - y0| <= bandHalfHeight, |x - Lx/2| <= W/2 (none if bandHalfHeight <= 0).
render::SnapshotFrame frameOf(const World& world, const Hopper& hopper, const std::string& caption,
                              double bandHalfHeight);


}  // namespace hopperlab
