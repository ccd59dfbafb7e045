#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "execution/DurableFile.h"
#include "experiment/OutputNames.h"
#include "figures/Figures.h"
#include "render/RenderModule.h"

namespace hopperlab {

namespace fs = std::filesystem;

const render::Api& renderer() {
    std::string error;
    const render::Api* api = render::loadRenderModule(&error);
    if (!api) throw std::runtime_error("cannot load the renderer: " + error);
    return *api;
}

double speedScaleTop(double v) {
    if (!(v > 0.0)) return 1.0;
    const double step = roundUp(v) / 10.0;
    return step * std::ceil(v / step * (1.0 - 1e-12));
}

double roundUp(double v) {
    if (!(v > 0.0)) return 1.0;
    const double decade = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * decade >= v * (1.0 - 1e-12)) return m * decade;
    return 10.0 * decade;
}

namespace {

void save(const render::Image& image, const fs::path& path) {
    std::string error;
    if (!renderer().writePng(path.string(), image, &error)) throw std::runtime_error(error);
}

}  // namespace

std::vector<std::string> writeSnapshotFigures(const Experiment& e, const FrameCapture& capture,
                                              const std::string& outDir) {
    std::vector<std::string> written;
    if (!e.outputs.snapshots && e.outputs.panels.empty()) return written;
    const render::Api& api = renderer();
    // One speed scale for every frame of the run, so frames compare and play
    // as a film. It tops out at the heap and the neck (99th percentile of
    // their speeds), not at the free fall below, which would crush 0-7 m/s
    // into the darkest colours; faster discs take the top colour and the
    // colour bar says "≥" (render::SnapshotStyle).
    const double heap = capture.heapSpeedQuantile(0.99);
    const double fastest = heap > 0.0 ? speedScaleTop(heap) : 0.0;  // 0: the renderer picks
    auto allPoints = [&](const std::vector<int>& listed) {
        std::vector<int> v = listed;
        if (v.empty())
            for (int k = 0; k < e.pointCount(); ++k) v.push_back(k);
        return v;
    };
    std::string error;
    if (const auto& s = e.outputs.snapshots) {
        createFolder((fs::path(outDir) / "snapshots").string());
        render::SnapshotStyle style;
        style.width = s->size.width;
        style.height = s->size.height;
        style.speedMin = 0.0;
        style.speedMax = s->speedMax.value_or(fastest);
        for (int point : allPoints(s->points))
            for (int sample : s->samples) {
                const auto* frames = capture.frames(point, sample);
                if (!frames) continue;  // the sample failed before its first frame
                for (const render::SnapshotFrame& f : *frames) {
                    render::Image image;
                    if (!api.snapshot(f, style, &image, nullptr, &error)) throw std::runtime_error(error);
                    const std::string name = snapshotFileName(point, sample, f.time);
                    save(image, fs::path(outDir) / name);
                    written.push_back(name);
                }
            }
    }
    for (const PanelOutputs& panel : e.outputs.panels) {
        std::vector<render::SnapshotFrame> frames;
        for (int point : allPoints(panel.points))
            if (const render::SnapshotFrame* f = capture.frameAt(point, panel.sample, panel.time))
                frames.push_back(*f);
        if (frames.empty()) continue;
        render::SnapshotStyle style;
        style.width = panel.size.width;
        style.height = panel.size.height;
        style.speedMin = 0.0;
        style.speedMax = panel.speedMax.value_or(fastest);
        render::Image image;
        if (!api.panel(frames, style, &image, nullptr, &error)) throw std::runtime_error(error);
        const std::string name = panelFileName(panel.sample, panel.time);
        save(image, fs::path(outDir) / name);
        written.push_back(name);
    }
    return written;
}

}  // namespace hopperlab
