#include "ColorMap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "Assets.h"
#include "RenderError.h"

namespace hopperlab::render {

ColorMap ColorMap::load(const std::string& name) {
    if (name.empty() || name.find('/') != std::string::npos) {
        throw RenderError("invalid colour map name '" + name + "'");
    }
    const std::string path = assetPath("colormaps/" + name + ".csv");
    std::ifstream in(path);
    if (!in) throw RenderError("cannot open colour map " + path);
    ColorMap map;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (line.empty() || line[0] == '#') continue;
        std::array<float, 3> rgb{};
        if (std::sscanf(line.c_str(), "%f,%f,%f", &rgb[0], &rgb[1], &rgb[2]) != 3 ||
            std::any_of(rgb.begin(), rgb.end(), [](float c) { return !(c >= 0.0f && c <= 1.0f); })) {
            throw RenderError(path + ":" + std::to_string(lineNumber) +
                              ": expected r,g,b with components in [0, 1]");
        }
        map.entries_.push_back(rgb);
    }
    if (map.entries_.size() < 2) throw RenderError(path + ": a colour map needs at least 2 entries");
    return map;
}

std::array<std::uint8_t, 3> ColorMap::at(double t) const {
    if (!std::isfinite(t)) t = 0.0;
    const double position = std::clamp(t, 0.0, 1.0) * static_cast<double>(entries_.size() - 1);
    const size_t below = std::min(static_cast<size_t>(position), entries_.size() - 2);
    const double fraction = position - static_cast<double>(below);
    std::array<std::uint8_t, 3> rgb{};
    for (int c = 0; c < 3; ++c) {
        const double value = entries_[below][c] * (1.0 - fraction) + entries_[below + 1][c] * fraction;
        rgb[c] = static_cast<std::uint8_t>(std::lround(value * 255.0));
    }
    return rgb;
}

}  // namespace hopperlab::render
