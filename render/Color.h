#pragma once
#include <cstdint>

namespace hopperlab::render {

// 8-bit sRGB with straight (not premultiplied) alpha, as written to PNG.
struct Rgba {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

inline constexpr Rgba kWhite{255, 255, 255, 255};
inline constexpr Rgba kBlack{0, 0, 0, 255};
inline constexpr Rgba kInk{30, 30, 30, 255};        // text, axes, walls
inline constexpr Rgba kDarkGrey{80, 80, 80, 255};   // reference and marker lines
inline constexpr Rgba kMidGrey{140, 140, 140, 255}; // obstacle fill
inline constexpr Rgba kLightGrey{185, 185, 185, 255};

inline Rgba withAlpha(Rgba c, double alpha) {
    c.a = static_cast<std::uint8_t>(alpha * 255.0 + 0.5);
    return c;
}

// Okabe & Ito's palette ("Color Universal Design", 2008): distinguishable
// under the common colour-vision deficiencies. Ordered so the first few are
// also distinct in greyscale print; yellow comes after black, it is faint on
// white. Indices 8-10 are the darker colours of Paul Tol's "muted" scheme
// (wine, indigo, olive), which stay apart from Okabe & Ito's and from each
// other for the same viewers, so a study's nine curves never share a
// colour (kCurveColors in RenderApi.h: 0-5, then 8-10).
inline constexpr Rgba kPalette[] = {
    {0, 114, 178, 255},   // blue
    {213, 94, 0, 255},    // vermillion
    {0, 158, 115, 255},   // bluish green
    {204, 121, 167, 255}, // reddish purple
    {230, 159, 0, 255},   // orange
    {86, 180, 233, 255},  // sky blue
    {0, 0, 0, 255},       // black
    {240, 228, 66, 255},  // yellow
    {136, 34, 85, 255},   // wine (Tol)
    {51, 34, 136, 255},   // indigo (Tol)
    {153, 153, 51, 255},  // olive (Tol)
};
inline constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

inline Rgba paletteColor(int index) {
    const int wrapped = ((index % kPaletteSize) + kPaletteSize) % kPaletteSize;
    return kPalette[wrapped];
}

}  // namespace hopperlab::render
