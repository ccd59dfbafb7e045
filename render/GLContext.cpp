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
    buffer_.assign(4 * static_cast<size_t>(width) * static_cast<size_t>(height), 0);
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
    image.rgba.resize(buffer_.size());
    // OSMesa's row 0 is the bottom of the picture; PNG's is the top.
    const size_t rowBytes = 4 * static_cast<size_t>(width_);
    for (int row = 0; row < height_; ++row) {
        std::memcpy(&image.rgba[row * rowBytes], &buffer_[(height_ - 1 - row) * rowBytes], rowBytes);
    }
    // Blending leaves the destination alpha below 1 in places; the pictures are opaque.
    for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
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
