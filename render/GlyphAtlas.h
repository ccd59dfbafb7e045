#pragma once
#include <cstdint>
#include <optional>
#include <unordered_map>

#include "Font.h"

namespace hopperlab::render {

// Texture coordinates of a glyph in the atlas.
struct AtlasSlot {
    float s0, t0, s1, t1;
};

// One alpha texture holding every glyph drawn since the last reset, packed
// in shelves. Sampled with GL_NEAREST at whole-pixel positions, so a glyph
// lands on the canvas exactly as FreeType rasterised it: crisp, not resampled.
class GlyphAtlas {
public:
    GlyphAtlas();  // needs a current GL context
    ~GlyphAtlas();
    GlyphAtlas(const GlyphAtlas&) = delete;
    GlyphAtlas& operator=(const GlyphAtlas&) = delete;

    // The glyph's slot, uploading it first if new; nullopt when the atlas is
    // full (the caller draws what it has batched, calls reset() and retries).
    std::optional<AtlasSlot> place(const Glyph& glyph);
    void reset();
    unsigned texture() const { return texture_; }

private:
    unsigned texture_ = 0;
    int shelfX_ = 0, shelfY_ = 0, shelfHeight_ = 0;
    std::unordered_map<std::uint32_t, AtlasSlot> slots_;
};

}  // namespace hopperlab::render
