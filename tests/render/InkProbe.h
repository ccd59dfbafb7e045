#pragma once
// Finding marks in rendered images: where text ink, the axes frame and the
// legend frame are, so tests can measure what was drawn.

#include <algorithm>
#include <array>
#include <vector>

#include "RenderTestApi.h"

namespace hopperlab::render::testing {

// Inclusive pixel rectangle; empty when left > right or top > bottom.
struct PixelBox {
    int left = 0, top = 0, right = -1, bottom = -1;
    bool empty() const { return left > right || top > bottom; }
    int width() const { return right - left + 1; }
    int height() const { return bottom - top + 1; }
};

inline PixelBox wholeImage(const Image& image) { return {0, 0, image.width - 1, image.height - 1}; }

// Text, tick and frame ink (kInk, 30/255, and its anti-aliased rim): every
// channel dark, which none of the palette's colours is.
inline bool isDark(const Image& image, int column, int row) {
    const auto rgb = pixelAt(image, column, row);
    return std::max({rgb[0], rgb[1], rgb[2]}) < 120;
}

inline bool isWhite(const Image& image, int column, int row) {
    const auto rgb = pixelAt(image, column, row);
    return std::min({rgb[0], rgb[1], rgb[2]}) == 255;
}

// The bounding box of the pixels inside `within` that pass `test`.
template <typename Test>
PixelBox boundingBox(const Image& image, PixelBox within, Test test) {
    PixelBox box{within.right + 1, within.bottom + 1, within.left - 1, within.top - 1};
    for (int row = within.top; row <= within.bottom; ++row)
        for (int column = within.left; column <= within.right; ++column)
            if (test(image, column, row)) {
                box = {std::min(box.left, column), std::min(box.top, row), std::max(box.right, column),
                       std::max(box.bottom, row)};
            }
    return box;
}

// Runs of neighbouring columns (rows when `alongRows`) inside `within` that
// hold a pixel passing `test`, each with the extent of those pixels: the
// glyphs of a line of text, the lines of a block of text.
template <typename Test>
std::vector<PixelBox> inkBlocks(const Image& image, PixelBox within, Test test, bool alongRows = false) {
    std::vector<PixelBox> blocks;
    const int first = alongRows ? within.top : within.left, last = alongRows ? within.bottom : within.right;
    for (int k = first; k <= last; ++k) {
        const PixelBox slice = alongRows ? PixelBox{within.left, k, within.right, k} : PixelBox{k, within.top, k, within.bottom};
        const PixelBox ink = boundingBox(image, slice, test);
        if (ink.empty()) continue;
        const bool continues = !blocks.empty() && (alongRows ? blocks.back().bottom == k - 1 : blocks.back().right == k - 1);
        if (!continues) {
            blocks.push_back(ink);
            continue;
        }
        PixelBox& b = blocks.back();
        b = {std::min(b.left, ink.left), std::min(b.top, ink.top), std::max(b.right, ink.right),
             std::max(b.bottom, ink.bottom)};
    }
    return blocks;
}

// The plotting rectangle inside the axes frame: the frame's edges are the
// rows and columns that are mostly kInk.
inline PixelBox axesArea(const Image& image) {
    const auto ink = [&](int column, int row) { return pixelAt(image, column, row) == std::array<int, 3>{30, 30, 30}; };
    std::vector<int> rows, columns;
    for (int row = 0; row < image.height; ++row) {
        int n = 0;
        for (int column = 0; column < image.width; ++column) n += ink(column, row);
        if (2 * n >= image.width) rows.push_back(row);
    }
    for (int column = 0; column < image.width; ++column) {
        int n = 0;
        for (int row = 0; row < image.height; ++row) n += ink(column, row);
        if (2 * n >= image.height) columns.push_back(column);
    }
    if (rows.size() < 2 || columns.size() < 2) return {};
    // The inside starts after the first edge's last row and ends before the
    // second edge's first row.
    const auto inside = [](const std::vector<int>& edges, int* lo, int* hi) {
        size_t k = 0;
        while (k + 1 < edges.size() && edges[k + 1] == edges[k] + 1) ++k;
        *lo = edges[k] + 1;
        size_t j = edges.size() - 1;
        while (j > 0 && edges[j - 1] == edges[j] - 1) --j;
        *hi = edges[j] - 1;
    };
    PixelBox area;
    inside(rows, &area.top, &area.bottom);
    inside(columns, &area.left, &area.right);
    return area;
}

// The legend's frame (its 1-pixel kLightGrey edge), outer edge included;
// empty when there is none.
inline PixelBox legendFrame(const Image& image) {
    PixelBox frame;
    bool found = false;
    for (int row = 0; row < image.height; ++row) {
        int run = 0;
        for (int column = 0; column < image.width; ++column) {
            run = pixelAt(image, column, row) == std::array<int, 3>{185, 185, 185} ? run + 1 : 0;
            if (run < 40) continue;
            if (!found) frame = {column - run + 1, row, column, row}, found = true;
            frame.right = std::max(frame.right, column);
            frame.bottom = row;
        }
    }
    return found ? frame : PixelBox{};
}

}  // namespace hopperlab::render::testing
