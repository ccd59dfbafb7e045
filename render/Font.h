#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

// FreeType's handles, declared here so users of Font need no FreeType header.
typedef struct FT_LibraryRec_* FT_Library;
typedef struct FT_FaceRec_* FT_Face;

namespace hopperlab::render {

// A glyph rasterised at one pixel size: 8-bit coverage, FreeType's
// anti-aliased grayscale rendering with light (vertical-only) hinting, which
// keeps glyph shapes true while snapping stems and baselines to pixels.
struct Glyph {
    std::uint32_t id = 0;        // unique per (glyph, size), the atlas key
    int width = 0, height = 0;   // bitmap size
    int left = 0, top = 0;       // bitmap origin relative to the pen (top: up from the baseline)
    int advance = 0;             // whole pixels
    std::vector<std::uint8_t> coverage;  // width * height, rows top to bottom
};

struct PlacedGlyph {
    const Glyph* glyph;
    int penX;                    // from the start of the run, whole pixels
    int drop = 0;                // pixels the glyph's baseline lies below the run's (subscripts)
};

// A line of text laid out, ready to draw: base text at the size asked for,
// subscripts (Subscripts.h) smaller and lowered.
struct TextRun {
    std::vector<PlacedGlyph> glyphs;
    int width = 0;               // advance of the whole run, subscripts included
    int ascender = 0;            // of the font at this size, pixels above the baseline
    int descender = 0;           // pixels below the baseline (positive), down to the lowest subscript's descender
    int fontDescender = 0;       // the font's own descender at this size
    int capHeight = 0;           // height of "H", for centring labels on a point
    // How far subscripts reach below the font's descender: what a line of
    // this text needs beyond the font's line height.
    int extraDescent() const { return descender - fontDescender; }
};

// A subscript's size and how far its baseline is lowered, for base text of
// pixelSize: about 70 % of the size, a quarter of the em down.
int subscriptSize(int pixelSize);
int subscriptDrop(int pixelSize);

class Font {
public:
    explicit Font(const std::string& path);  // throws RenderError
    ~Font();
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    // Lays out UTF-8 text, its subscripts marked as RenderApi.h describes
    // (kerning applied within each stretch of one size); glyph pointers stay
    // valid for the life of the Font.
    TextRun layout(std::string_view utf8, int pixelSize);

    // Line spacing at this size, pixels.
    int lineHeight(int pixelSize);

private:
    const Glyph& glyph(std::uint32_t codePoint, int pixelSize);
    void selectSize(int pixelSize);

    FT_Library library_ = nullptr;
    FT_Face face_ = nullptr;
    int currentSize_ = 0;
    std::map<std::pair<std::uint32_t, int>, Glyph> cache_;
};

}  // namespace hopperlab::render
