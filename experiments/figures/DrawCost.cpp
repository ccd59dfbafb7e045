// The cost of drawing and writing figures, measured with the real renderer
// on a frame like the run's own (CostEstimate.h, measureDrawCost).
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "execution/CostEstimate.h"
#include "figures/Figures.h"
#include "figures/FrameCapture.h"
#include "sim/Hopper.h"
#include "sim/Random.h"
#include "sim/Sample.h"
#include "sim/TimeStep.h"

namespace hopperlab {

namespace {

namespace fs = std::filesystem;

// The test frames keep the largest figure's shape; 0.5 megapixel is enough
// for the per-pixel work (clearing, discs, read-back, deflate) to dominate.
constexpr double kLargestTestPixels = 5e5;

ImageSize scaledTo(const ImageSize& shape, double pixels) {
    const double k = std::min(1.0, std::sqrt(pixels / (double(shape.width) * shape.height)));
    return {std::max(64, int(std::lround(shape.width * k))), std::max(64, int(std::lround(shape.height * k)))};
}

struct Drawn {
    double seconds = 0.0, bytes = 0.0;
};

}  // namespace

DrawCost measureDrawCost(const Experiment& e) {
    const render::Api& api = renderer();
    // The discs as placed at the start of point 0 (a dense heap, like the
    // heap of a flowing sample), each given its own speed so neighbours
    // differ in colour as in a real frame and compress as poorly.
    const SceneDef scene = e.sceneAt(0);
    const Hopper hopper(scene.hopper);
    const World world = makeWorld(scene, hopper, resolveTimeStep(scene, e.run), sampleSeed(e.run.seed, 0, 0),
                                  e.run.integrator);
    render::SnapshotFrame frame = frameOf(world, hopper, pointCaption(e, 0), e.run.band.halfHeight);
    for (std::size_t i = 0; i < frame.speed.size(); ++i) frame.speed[i] = 5.0 * std::fmod(0.618034 * double(i), 1.0);
    render::SnapshotStyle style;
    style.speedMax = 4.5;  // a few discs faster: the colour bar ends in "≥", as it does in a run

    // The test PNG goes to a private temporary folder, never to --out.
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/hopperlab-draw-cost-XXXXXX";
    if (!::mkdtemp(pattern.data()))
        throw std::runtime_error("measuring the drawing cost: cannot make a folder in " + pattern.substr(0, pattern.rfind('/')));
    const fs::path dir = pattern;
    auto draw = [&](const ImageSize& size) {
        style.width = size.width;
        style.height = size.height;
        const std::string file = (dir / "frame.png").string();
        std::string error;
        render::Image image;
        const auto start = std::chrono::steady_clock::now();
        if (!api.snapshot(frame, style, &image, nullptr, &error) || !api.writePng(file, image, &error)) {
            std::error_code ignored;
            fs::remove_all(dir, ignored);
            throw std::runtime_error("measuring the drawing cost: " + error);
        }
        Drawn d;
        d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        struct stat st {};
        if (::stat(file.c_str(), &st) == 0) d.bytes = double(st.st_size);
        return d;
    };
    const FigureCount figures = countFigures(e);
    const ImageSize shape = figures.largest.width > 0 ? figures.largest : ImageSize{800, 1400};
    DrawCost cost;
    cost.large = scaledTo(shape, kLargestTestPixels);
    cost.small = scaledTo(shape, 0.25 * double(cost.large.width) * cost.large.height);
    draw(cost.small);  // creates the GL context and loads the fonts: paid once per run, not per figure
    Drawn small, large;
    for (int k = 0; k < 2; ++k) {
        const Drawn s = draw(cost.small), l = draw(cost.large);
        small.seconds += 0.5 * s.seconds, small.bytes = s.bytes;
        large.seconds += 0.5 * l.seconds, large.bytes = l.bytes;
    }
    std::error_code ignored;
    fs::remove_all(dir, ignored);
    // A straight line through the two sizes: per file and per pixel.
    const double pixelsSmall = double(cost.small.width) * cost.small.height;
    const double pixelsLarge = double(cost.large.width) * cost.large.height;
    const double span = std::max(1.0, pixelsLarge - pixelsSmall);
    cost.secondsPerPixel = std::max(0.0, (large.seconds - small.seconds) / span);
    cost.secondsPerFile = std::max(0.0, small.seconds - cost.secondsPerPixel * pixelsSmall);
    cost.bytesPerPixel = std::max(0.0, (large.bytes - small.bytes) / span);
    cost.bytesPerFile = std::max(0.0, small.bytes - cost.bytesPerPixel * pixelsSmall);
    // A noisy pair (a loaded machine) can flatten the line: never below the
    // large frame's own average.
    cost.secondsPerPixel = std::max(cost.secondsPerPixel, 0.5 * large.seconds / pixelsLarge);
    cost.bytesPerPixel = std::max(cost.bytesPerPixel, 0.5 * large.bytes / pixelsLarge);
    return cost;
}

}  // namespace hopperlab
