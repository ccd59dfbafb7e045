#include "GlyphAtlas.h"

#include <GL/gl.h>

#include <vector>

#include "RenderError.h"

namespace hopperlab::render {

namespace {
// 1024^2 holds several thousand glyphs at figure sizes; one padding texel
// keeps neighbours from bleeding in.
constexpr int kSide = 1024;
constexpr int kPadding = 1;
}  // namespace

GlyphAtlas::GlyphAtlas() {
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    const std::vector<std::uint8_t> empty(static_cast<size_t>(kSide) * kSide, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, kSide, kSide, 0, GL_ALPHA, GL_UNSIGNED_BYTE, empty.data());
}

GlyphAtlas::~GlyphAtlas() { glDeleteTextures(1, &texture_); }

void GlyphAtlas::reset() {
    slots_.clear();
    shelfX_ = shelfY_ = shelfHeight_ = 0;
}

std::optional<AtlasSlot> GlyphAtlas::place(const Glyph& glyph) {
    if (auto found = slots_.find(glyph.id); found != slots_.end()) return found->second;
    const int width = glyph.width + kPadding, height = glyph.height + kPadding;
    if (width > kSide || height > kSide) throw RenderError("glyph too large for the atlas");
    if (shelfX_ + width > kSide) {
        shelfY_ += shelfHeight_;
        shelfX_ = shelfHeight_ = 0;
    }
    if (shelfY_ + height > kSide) return std::nullopt;
    if (glyph.width > 0 && glyph.height > 0) {
        glBindTexture(GL_TEXTURE_2D, texture_);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexSubImage2D(GL_TEXTURE_2D, 0, shelfX_, shelfY_, glyph.width, glyph.height, GL_ALPHA,
                        GL_UNSIGNED_BYTE, glyph.coverage.data());
    }
    const float scale = 1.0f / kSide;
    const AtlasSlot slot{shelfX_ * scale, shelfY_ * scale, (shelfX_ + glyph.width) * scale,
                         (shelfY_ + glyph.height) * scale};
    shelfX_ += width;
    shelfHeight_ = std::max(shelfHeight_, height);
    slots_.emplace(glyph.id, slot);
    return slot;
}

}  // namespace hopperlab::render
