#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hopperlab::render {

// A perceptually uniform colour map read from assets/colormaps/<name>.csv
// (one "r,g,b" line per entry, components in [0, 1], '#' starts a comment).
// Lookup interpolates linearly between neighbouring entries.
class ColorMap {
public:
    static ColorMap load(const std::string& name);  // throws RenderError

    // t is clamped to [0, 1]; 0 is the first entry, 1 the last.
    std::array<std::uint8_t, 3> at(double t) const;

private:
    std::vector<std::array<float, 3>> entries_;
};

}  // namespace hopperlab::render
