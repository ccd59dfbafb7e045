#include "ImageCompare.h"

#include <algorithm>
#include <array>
#include <sstream>

namespace hopperlab::render::testing {

namespace {

// Whether image a's pixel (x, y) lies outside the colour range of image b's
// 3x3 neighbourhood of (x, y), widened by kChannelTolerance.
bool outsideNeighbourhood(const Image& a, const Image& b, int x, int y) {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * a.width + x);
    std::array<int, 3> lo{255, 255, 255}, hi{0, 0, 0};
    for (int yy = std::max(0, y - 1); yy <= std::min(b.height - 1, y + 1); ++yy)
        for (int xx = std::max(0, x - 1); xx <= std::min(b.width - 1, x + 1); ++xx) {
            const std::size_t j = 4 * (static_cast<std::size_t>(yy) * b.width + xx);
            for (int c = 0; c < 3; ++c) {
                lo[c] = std::min<int>(lo[c], b.rgba[j + c]);
                hi[c] = std::max<int>(hi[c], b.rgba[j + c]);
            }
        }
    for (int c = 0; c < 3; ++c)
        if (a.rgba[i + c] < lo[c] - kChannelTolerance || a.rgba[i + c] > hi[c] + kChannelTolerance) return true;
    return false;
}

}  // namespace

std::string ImageDifference::describeLargest() const {
    if (regions.empty()) return "none";
    const ChangedRegion& r = regions.front();
    std::ostringstream s;
    s << r.pixels << " px, columns " << r.left << "-" << r.right << ", rows " << r.top << "-" << r.bottom;
    return s.str();
}

ImageDifference compareImages(const Image& golden, const Image& actual) {
    ImageDifference d;
    d.width = golden.width;
    d.height = golden.height;
    const int w = golden.width, h = golden.height;
    d.changed.assign(static_cast<std::size_t>(w) * h, false);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (outsideNeighbourhood(actual, golden, x, y) || outsideNeighbourhood(golden, actual, x, y)) {
                d.changed[static_cast<std::size_t>(y) * w + x] = true;
                ++d.changedPixels;
            }
    // 8-connected regions by flood fill.
    std::vector<bool> seen(d.changed.size(), false);
    std::vector<std::size_t> stack;
    for (std::size_t start = 0; start < d.changed.size(); ++start) {
        if (!d.changed[start] || seen[start]) continue;
        ChangedRegion region;
        region.left = region.right = static_cast<int>(start % w);
        region.top = region.bottom = static_cast<int>(start / w);
        seen[start] = true;
        stack.push_back(start);
        while (!stack.empty()) {
            const std::size_t p = stack.back();
            stack.pop_back();
            const int x = static_cast<int>(p % w), y = static_cast<int>(p / w);
            ++region.pixels;
            region.left = std::min(region.left, x);
            region.right = std::max(region.right, x);
            region.top = std::min(region.top, y);
            region.bottom = std::max(region.bottom, y);
            for (int yy = std::max(0, y - 1); yy <= std::min(h - 1, y + 1); ++yy)
                for (int xx = std::max(0, x - 1); xx <= std::min(w - 1, x + 1); ++xx) {
                    const std::size_t q = static_cast<std::size_t>(yy) * w + xx;
                    if (d.changed[q] && !seen[q]) {
                        seen[q] = true;
                        stack.push_back(q);
                    }
                }
        }
        d.regions.push_back(region);
    }
    std::stable_sort(d.regions.begin(), d.regions.end(),
                     [](const ChangedRegion& a, const ChangedRegion& b) { return a.pixels > b.pixels; });
    return d;
}

Image differenceImage(const Image& golden, const ImageDifference& difference) {
    Image out{golden.width, golden.height, std::vector<std::uint8_t>(golden.rgba.size(), 255)};
    for (std::size_t p = 0; p < difference.changed.size(); ++p) {
        const std::size_t i = 4 * p;
        if (difference.changed[p]) {
            out.rgba[i] = 220;
            out.rgba[i + 1] = out.rgba[i + 2] = 0;
        } else {
            const int grey = (golden.rgba[i] + golden.rgba[i + 1] + golden.rgba[i + 2]) / 3;
            out.rgba[i] = out.rgba[i + 1] = out.rgba[i + 2] = static_cast<std::uint8_t>(191 + grey / 4);
        }
    }
    const auto magenta = [&](int x, int y) {
        if (x < 0 || y < 0 || x >= out.width || y >= out.height) return;
        const std::size_t i = 4 * (static_cast<std::size_t>(y) * out.width + x);
        if (difference.changed[i / 4]) return;
        out.rgba[i] = 230;
        out.rgba[i + 1] = 0;
        out.rgba[i + 2] = 230;
    };
    for (const ChangedRegion& r : difference.regions) {
        if (r.pixels <= kMaxRegionPixels) break;
        for (int pad = 2; pad <= 3; ++pad) {
            for (int x = r.left - pad; x <= r.right + pad; ++x) {
                magenta(x, r.top - pad);
                magenta(x, r.bottom + pad);
            }
            for (int y = r.top - pad; y <= r.bottom + pad; ++y) {
                magenta(r.left - pad, y);
                magenta(r.right + pad, y);
            }
        }
    }
    return out;
}

}  // namespace hopperlab::render::testing
