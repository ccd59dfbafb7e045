#pragma once
// Image comparison that tolerates anti-aliasing and nothing else.
//
// A pixel is changed when its colour lies outside the per-channel range
// (min..max of R, G and B) of the other image's 3x3 neighbourhood around
// it, widened by kChannelTolerance, in either direction (actual against
// golden, golden against actual). An anti-aliased edge pixel is a blend of
// the colours on both sides of the edge, which are within 1 px of it, so a
// rasteriser that covers an edge pixel a little more or less (another Mesa,
// another SIMD width) or places an edge up to 1 px away changes nothing.
// Checking both directions catches a mark that disappears (the golden's ink
// has no ink near it in the actual image) as well as one that appears.
//
// Changed pixels are grouped into 8-connected regions, and an image matches
// only when no region has more than kMaxRegionPixels pixels. 4 pixels (a
// 2x2 block) is below the smallest mark the figures draw that means
// something: a decimal point of a tick label is about 2x2 pixels of ink
// plus its anti-aliased rim (6-9 changed pixels when erased), a scatter
// dot 3 px across, a disc 10 px; an anti-aliasing difference the range
// test does not absorb is a lone pixel or a pair. There is no allowance
// for a fraction of the image: a lost title, tick label, data point or
// disc is one region of tens to thousands of pixels and fails.

#include <cstddef>
#include <string>
#include <vector>

#include "render/RenderApi.h"

namespace hopperlab::render::testing {

inline constexpr int kChannelTolerance = 16;
inline constexpr std::size_t kMaxRegionPixels = 4;

struct ChangedRegion {
    std::size_t pixels = 0;
    int left = 0, top = 0, right = 0, bottom = 0;  // inclusive bounding box (columns, rows)
};

struct ImageDifference {
    std::size_t changedPixels = 0;
    std::vector<ChangedRegion> regions;  // largest first
    std::vector<bool> changed;           // one per pixel, row-major
    int width = 0, height = 0;

    bool matches() const { return regions.empty() || regions.front().pixels <= kMaxRegionPixels; }
    // "1234 px, columns 250-800, rows 10-42" for the largest region, or "none".
    std::string describeLargest() const;
};

// golden and actual must have the same size.
ImageDifference compareImages(const Image& golden, const Image& actual);

// Changed pixels red over the golden faded to a quarter, regions above
// kMaxRegionPixels framed in magenta.
Image differenceImage(const Image& golden, const ImageDifference& difference);

}  // namespace hopperlab::render::testing
