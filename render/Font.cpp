#include "Font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>

#include "RenderError.h"
#include "Utf8.h"

namespace hopperlab::render {

namespace {
int wholePixels(FT_Pos value26dot6) { return static_cast<int>((value26dot6 + 32) >> 6); }
}  // namespace

Font::Font(const std::string& path) {
    if (FT_Init_FreeType(&library_) != 0) throw RenderError("FreeType failed to initialise");
    if (FT_New_Face(library_, path.c_str(), 0, &face_) != 0) {
        FT_Done_FreeType(library_);
        throw RenderError("cannot load font " + path);
    }
}

Font::~Font() {
    FT_Done_Face(face_);
    FT_Done_FreeType(library_);
}

void Font::selectSize(int pixelSize) {
    if (pixelSize == currentSize_) return;
    if (FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(pixelSize)) != 0) {
        throw RenderError("font cannot be set to " + std::to_string(pixelSize) + " px");
    }
    currentSize_ = pixelSize;
}

const Glyph& Font::glyph(std::uint32_t codePoint, int pixelSize) {
    const auto key = std::make_pair(codePoint, pixelSize);
    if (auto found = cache_.find(key); found != cache_.end()) return found->second;
    selectSize(pixelSize);
    // A code point the font lacks renders as its .notdef box (index 0),
    // visible rather than silently dropped.
    const FT_UInt index = FT_Get_Char_Index(face_, codePoint);
    if (FT_Load_Glyph(face_, index, FT_LOAD_TARGET_LIGHT) != 0 ||
        FT_Render_Glyph(face_->glyph, FT_RENDER_MODE_LIGHT) != 0) {
        throw RenderError("font cannot render U+" + std::to_string(codePoint));
    }
    const FT_GlyphSlot slot = face_->glyph;
    Glyph glyph;
    glyph.id = static_cast<std::uint32_t>(cache_.size());
    glyph.width = static_cast<int>(slot->bitmap.width);
    glyph.height = static_cast<int>(slot->bitmap.rows);
    glyph.left = slot->bitmap_left;
    glyph.top = slot->bitmap_top;
    glyph.advance = wholePixels(slot->advance.x);
    glyph.coverage.resize(static_cast<size_t>(glyph.width) * glyph.height);
    for (int row = 0; row < glyph.height; ++row) {
        const unsigned char* source = slot->bitmap.buffer + static_cast<ptrdiff_t>(row) * slot->bitmap.pitch;
        std::copy(source, source + glyph.width, glyph.coverage.begin() + static_cast<ptrdiff_t>(row) * glyph.width);
    }
    return cache_.emplace(key, std::move(glyph)).first->second;
}

TextRun Font::layout(std::string_view utf8, int pixelSize) {
    TextRun run;
    const std::vector<std::uint32_t> codePoints = decodeUtf8(utf8);
    const bool kerning = FT_HAS_KERNING(face_);
    int pen = 0;
    FT_UInt previous = 0;
    for (std::uint32_t codePoint : codePoints) {
        const Glyph& placed = glyph(codePoint, pixelSize);
        selectSize(pixelSize);
        const FT_UInt index = FT_Get_Char_Index(face_, codePoint);
        if (kerning && previous != 0 && index != 0) {
            FT_Vector delta{};
            FT_Get_Kerning(face_, previous, index, FT_KERNING_DEFAULT, &delta);
            pen += wholePixels(delta.x);
        }
        run.glyphs.push_back({&placed, pen});
        pen += placed.advance;
        previous = index;
    }
    run.width = pen;
    selectSize(pixelSize);
    run.ascender = wholePixels(face_->size->metrics.ascender);
    run.descender = -wholePixels(face_->size->metrics.descender);
    run.capHeight = glyph('H', pixelSize).top;
    return run;
}

int Font::lineHeight(int pixelSize) {
    selectSize(pixelSize);
    return wholePixels(face_->size->metrics.height);
}

}  // namespace hopperlab::render
