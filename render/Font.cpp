#include "Font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>

#include "RenderError.h"
#include "Subscripts.h"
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

int subscriptSize(int pixelSize) { return std::max(4, static_cast<int>(std::lround(0.7 * pixelSize))); }

int subscriptDrop(int pixelSize) { return static_cast<int>(std::lround(0.25 * pixelSize)); }

TextRun Font::layout(std::string_view utf8, int pixelSize) {
    TextRun run;
    const bool kerning = FT_HAS_KERNING(face_);
    const int smallSize = subscriptSize(pixelSize), drop = subscriptDrop(pixelSize);
    selectSize(pixelSize);
    run.fontDescender = -wholePixels(face_->size->metrics.descender);
    run.descender = run.fontDescender;
    int pen = 0;
    for (const TextSpan& span : splitSubscripts(decodeUtf8(utf8))) {
        const int size = span.subscript ? smallSize : pixelSize;
        const int spanDrop = span.subscript ? drop : 0;
        // Kerning pairs belong to one size: none across a change of size.
        FT_UInt previous = 0;
        for (std::uint32_t codePoint : span.codePoints) {
            const Glyph& placed = glyph(codePoint, size);
            selectSize(size);
            const FT_UInt index = FT_Get_Char_Index(face_, codePoint);
            if (kerning && previous != 0 && index != 0) {
                FT_Vector delta{};
                FT_Get_Kerning(face_, previous, index, FT_KERNING_DEFAULT, &delta);
                pen += wholePixels(delta.x);
            }
            run.glyphs.push_back({&placed, pen, spanDrop});
            pen += placed.advance;
            previous = index;
        }
        if (span.subscript && !span.codePoints.empty()) {
            selectSize(smallSize);
            run.descender = std::max(run.descender, drop - wholePixels(face_->size->metrics.descender));
        }
    }
    run.width = pen;
    selectSize(pixelSize);
    run.ascender = wholePixels(face_->size->metrics.ascender);
    run.capHeight = glyph('H', pixelSize).top;
    return run;
}

int Font::lineHeight(int pixelSize) {
    selectSize(pixelSize);
    return wholePixels(face_->size->metrics.height);
}

}  // namespace hopperlab::render
