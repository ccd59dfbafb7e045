// Times one 2185-particle snapshot at 1600 x 1200: prints milliseconds per
// frame averaged over 10 frames after a first one that pays for creating
// the context, compiling the shader and rasterising glyphs, then the time
// to write the last frame to render_bench.png in the current folder. Not a test.
//   ./build/tests/render/render_bench [frames]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "render/RenderModule.h"
#include "SyntheticHopper.h"

int main(int argc, char** argv) {
    using namespace hopperlab::render;
    const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
    std::string error;
    const Api* api = loadRenderModule(&error);
    if (api == nullptr) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
    }
    const SnapshotFrame frame =
        testing::syntheticHopperFrame({.particles = 2185, .caption = "N = 2185"});
    SnapshotStyle style;
    style.width = 1600;
    style.height = 1200;
    style.speedMax = 5.0;

    using Clock = std::chrono::steady_clock;
    const auto render = [&](Image* image) {
        const auto start = Clock::now();
        if (!api->snapshot(frame, style, image, nullptr, &error)) {
            std::fprintf(stderr, "%s\n", error.c_str());
            std::exit(1);
        }
        return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    };
    Image image;
    const double first = render(&image);
    double total = 0.0;
    for (int i = 0; i < frames; ++i) total += render(&image);
    const auto pngStart = Clock::now();
    if (!api->writePng("render_bench.png", image, &error)) std::fprintf(stderr, "%s\n", error.c_str());
    const double png = std::chrono::duration<double, std::milli>(Clock::now() - pngStart).count();

    std::string info;
    api->rendererInfo(&info, &error);
    std::printf("renderer: %s, %u hardware threads\n", info.c_str(), std::thread::hardware_concurrency());
    std::printf("particles: %zu, image %dx%d\n", frame.x.size(), style.width, style.height);
    std::printf("first frame: %.1f ms (context, shader, glyphs)\n", first);
    std::printf("snapshot: %.1f ms per frame (mean of %d)\n", total / frames, frames);
    std::printf("png write: %.1f ms\n", png);
    return 0;
}
