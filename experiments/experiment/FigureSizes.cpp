#include "experiment/FigureSizes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hopperlab {

namespace {

constexpr int kSmallestFrameSide = 64;
constexpr int kSmallestPlotWidth = 200, kSmallestPlotHeight = 150;
// The renderer draws a scene of any positive width; one column is the least.
constexpr double kSmallestSceneWidth = 1.0;

// The widths render/SnapshotRenderer.cpp and ColorBar.cpp lay out, in
// units of the type size f: the colour bar, its ticks, gaps and rotated
// title 2.9 f, and its widest label, 0.64 f per character of "≥ 4.5" (the
// top of the speed scale; four characters after "≥ " when speed_max is
// not given). Measured: the narrowest frame the renderer draws at 1400 and
// 16384 px high with speed_max 0.5, 0.25 and 0.123456 (222, 2594, 2813 and
// 3693 px) is 1-2 % narrower than these ask for.
double fixedWidth(const ImageSize& size, int scenes, const std::optional<double>& speedMax, double& type) {
    type = std::max(11.0, double(std::lround(0.02 * size.height)));
    const double margin = std::round(0.025 * std::min(size.width, size.height));
    const double gap = std::round(1.5 * type);
    int characters = 6;
    if (speedMax) {
        char text[32];
        characters = 2 + std::snprintf(text, sizeof text, "%g", *speedMax);
    }
    const double colourBar = (2.9 + 0.64 * characters) * type;
    return 2 * margin + (scenes - 1) * gap + gap + colourBar;
}

}  // namespace

std::string snapshotSizeProblem(const ImageSize& size, int scenes, const std::optional<double>& speedMax) {
    char text[320];
    if (size.width < kSmallestFrameSide || size.height < kSmallestFrameSide) {
        std::snprintf(text, sizeof text, "%d x %d px is below the smallest frame the renderer draws, %d x %d px",
                      size.width, size.height, kSmallestFrameSide, kSmallestFrameSide);
        return text;
    }
    double type = 0.0;
    if (size.width >= fixedWidth(size, scenes, speedMax, type) + kSmallestSceneWidth * scenes) return "";
    // The margins grow with the width: the least width that fits, and what
    // the margins, gaps and colour bar take there.
    ImageSize wider = size;
    double fixed = 0.0;
    while (wider.width < (fixed = fixedWidth(wider, scenes, speedMax, type)) + kSmallestSceneWidth * scenes)
        ++wider.width;
    const double needed = wider.width;
    std::snprintf(text, sizeof text,
                  "%d x %d px leaves no room for %s: at this height the type is %.0f px and the margins, gaps and "
                  "colour bar take about %.0f px; make it at least %.0f px wide%s",
                  size.width, size.height, scenes == 1 ? "the scene" : (std::to_string(scenes) + " scenes side by side").c_str(),
                  type, fixed, needed,
                  scenes > 1 ? ", or list fewer points" : type > 11.0 ? ", or lower the height" : "");
    return text;
}

std::string plotSizeProblem(const ImageSize& size) {
    if (size.width >= kSmallestPlotWidth && size.height >= kSmallestPlotHeight) return "";
    char text[160];
    std::snprintf(text, sizeof text, "%d x %d px is below the smallest plot the renderer draws, %d x %d px",
                  size.width, size.height, kSmallestPlotWidth, kSmallestPlotHeight);
    return text;
}

}  // namespace hopperlab
