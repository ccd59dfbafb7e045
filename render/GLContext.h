#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "RenderApi.h"

// Forward declaration of OSMesa's opaque handle, to keep GL headers out of
// everything that merely holds a GLContext.
struct osmesa_context;

namespace hopperlab::render {

// The one offscreen OSMesa context of the process, created on the first
// begin() (never at module load) and reused for every later image; only its
// colour buffer is resized. Software rendering (llvmpipe or softpipe), no
// display or GPU needed.
class GLContext {
public:
    GLContext() = default;
    GLContext(const GLContext&) = delete;
    GLContext& operator=(const GLContext&) = delete;
    ~GLContext();

    // Makes the context current on a width x height RGBA buffer and sets the
    // viewport. Returns true the first time (the caller then creates its GL
    // objects). Throws RenderError when OSMesa refuses.
    bool begin(int width, int height);

    // Waits for the drawing to finish and copies the buffer out, top row first.
    Image readBack();

    std::string rendererInfo() const;

private:
    osmesa_context* context_ = nullptr;
    std::vector<std::uint8_t> buffer_;
    int width_ = 0;
    int height_ = 0;
};

}  // namespace hopperlab::render
