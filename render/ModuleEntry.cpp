// The module's one exported symbol and the Api table behind it. Each entry
// takes the lock, runs the renderer and turns exceptions into (false, error)
// so that nothing unwinds through the caller's frames.

#include <exception>
#include <mutex>

#include "ColorMap.h"
#include "Png.h"
#include "PlotRenderer.h"
#include "RenderApi.h"
#include "RenderError.h"
#include "Renderer.h"
#include "SnapshotRenderer.h"

namespace hopperlab::render {

namespace {

std::mutex& lock() {
    static std::mutex mutex;
    return mutex;
}

// Deliberately never destroyed: tearing down an OSMesa context from a
// static destructor at exit races llvmpipe's worker threads, and the OS
// reclaims everything anyway.
Renderer& renderer() {
    static Renderer* instance = new Renderer();
    return *instance;
}

template <typename Body>
bool guarded(std::string* error, Body&& body) {
    std::lock_guard<std::mutex> guard(lock());
    try {
        body();
        return true;
    } catch (const std::exception& e) {
        if (error != nullptr) *error = e.what();
    } catch (...) {
        if (error != nullptr) *error = "renderer: unknown failure";
    }
    return false;
}

bool snapshot(const SnapshotFrame& frame, const SnapshotStyle& style, Image* image, SnapshotLayout* layout,
              std::string* error) {
    return guarded(error, [&] { *image = renderScenes(renderer(), {frame}, style, layout); });
}

bool panel(const std::vector<SnapshotFrame>& frames, const SnapshotStyle& style, Image* image,
           SnapshotLayout* layout, std::string* error) {
    return guarded(error, [&] { *image = renderScenes(renderer(), frames, style, layout); });
}

bool plot(const PlotSpec& spec, Image* image, std::string* error) {
    return guarded(error, [&] { *image = renderPlot(renderer(), spec); });
}

bool text(const TextSpec& spec, Image* image, std::string* error) {
    return guarded(error, [&] {
        if (spec.pixelSize < 4 || spec.pixelSize > 512) throw RenderError("text: pixel size must be 4..512");
        Canvas canvas = renderer().beginImage(spec.width, spec.height);
        const double margin = 0.5 * spec.pixelSize;
        double baseline = margin;
        for (const std::string& line : spec.lines) {
            canvas.text(line, spec.pixelSize, {margin, baseline}, HAlign::Left, VAlign::Top, kInk);
            // A line whose subscripts reach below the font's descender pushes the next one down.
            baseline += canvas.lineHeight(spec.pixelSize) + canvas.measure(line, spec.pixelSize).extraDescent();
        }
        *image = canvas.finish();
    });
}

bool writePng(const std::string& path, const Image& image, std::string* error) {
    return guarded(error, [&] { writePngAtomically(path, image); });
}

bool readPng(const std::string& path, Image* image, std::string* error) {
    return guarded(error, [&] { *image = readPngFile(path); });
}

bool colorMapLookup(const std::string& name, double t, std::array<std::uint8_t, 3>* rgb, std::string* error) {
    return guarded(error, [&] { *rgb = renderer().colorMap(name).at(t); });
}

bool rendererInfo(std::string* info, std::string* error) {
    return guarded(error, [&] { *info = renderer().rendererInfo(); });
}

constexpr Api kApi{kRenderApiVersion, sizeof(Api), snapshot, panel, plot, text,
                   writePng, readPng, colorMapLookup, rendererInfo};

}  // namespace

}  // namespace hopperlab::render

extern "C" __attribute__((visibility("default"))) const hopperlab::render::Api* hopperlab_render_api() {
    return &hopperlab::render::kApi;
}
