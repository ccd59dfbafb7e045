#include "GLContext.h"

#include <GL/osmesa.h>

#include <cstring>

#include "RenderError.h"

namespace hopperlab::render {

namespace {
// llvmpipe's limit; also keeps a typo in a figure size from allocating gigabytes.
constexpr int kMaxSide = 16384;
}  // namespace

GLContext::~GLContext() {
    if (context_ != nullptr) OSMesaDestroyContext(context_);
}

bool GLContext::begin(int width, int height) {
    if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) {
        throw RenderError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                          " is outside 1.." + std::to_string(kMaxSide) + " pixels per side");
    }
    bool created = false;
    if (context_ == nullptr) {
        // A compatibility profile: the shaders are GLSL 1.20 and need no VAO.
        // No depth or stencil buffer: everything is drawn in painter's order.
        const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS, 0,
                                  OSMESA_STENCIL_BITS, 0,
                                  OSMESA_ACCUM_BITS, 0,
                                  OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 2,
                                  OSMESA_CONTEXT_MINOR_VERSION, 1,
                                  0};
        context_ = OSMesaCreateContextAttribs(attributes, nullptr);
        if (context_ == nullptr) throw RenderError("OSMesa could not create an offscreen GL 2.1 context");
        created = true;
    }
    // Not cleared here: every image starts with a glClear of the whole buffer
    // (Canvas), so a film's frames of one size reuse it as it is.
    buffer_.resize(4 * static_cast<size_t>(width) * static_cast<size_t>(height));
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
        throw RenderError("OSMesa could not bind a " + std::to_string(width) + "x" +
                          std::to_string(height) + " buffer");
    }
    width_ = width;
    height_ = height;
    glViewport(0, 0, width, height);
    return created;
}

Image GLContext::readBack() {
    glFinish();
    Image image;
    image.width = width_;
    image.height = height_;
    // One pass, row by row while the row is in cache, and no zero-filled
    // buffer first: OSMesa's row 0 is the bottom of the picture, PNG's is the
    // top; blending leaves the destination alpha below 1 in places, and the
    // pictures are opaque.
    image.rgba.reserve(buffer_.size());
    const size_t rowBytes = 4 * static_cast<size_t>(width_);
    for (int row = 0; row < height_; ++row) {
        const std::uint8_t* from = &buffer_[(height_ - 1 - row) * rowBytes];
        image.rgba.insert(image.rgba.end(), from, from + rowBytes);
        std::uint8_t* to = image.rgba.data() + row * rowBytes;
        for (size_t i = 3; i < rowBytes; i += 4) to[i] = 255;
    }
    return image;
}

std::string GLContext::rendererInfo() const {
    if (context_ == nullptr) return "no context yet";
    const auto text = [](GLenum name) {
        const auto* value = reinterpret_cast<const char*>(glGetString(name));
        return std::string(value != nullptr ? value : "?");
    };
    return text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
}

}  // namespace hopperlab::render
