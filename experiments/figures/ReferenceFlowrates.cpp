#include "figures/ReferenceFlowrates.h"

#include <algorithm>
#include <array>

namespace hopperlab {

namespace {

// The shapes for the published markers, best first. They are open and
// black, so a shape no curve of the figure uses is best; next one that only
// filled curves use (the fill and the colour still tell them apart); last
// one an open curve uses (the colour alone does). Within each rank the order
// is render::kMarkerCount's from the diamond on (diamond, inverted, right-
// and left-pointing triangle, then circle, square, triangle), since curves
// without a chosen shape start at the circle. Curves without a chosen shape
// (-1) leave the references' shapes free in the renderer, so only chosen
// shapes count here.
std::array<int, render::kMarkerCount> referenceShapes(const render::PlotSpec& spec) {
    constexpr int kDiamond = 3;
    std::array<int, render::kMarkerCount> rank{};  // 0 unused, 1 filled curves only, 2 an open curve
    for (const render::Series& s : spec.series) {
        const bool hasMarkers = s.kind == render::SeriesKind::Markers || s.kind == render::SeriesKind::MarkersWithLine;
        if (!hasMarkers || s.markerIndex < 0) continue;
        int& r = rank[std::size_t(s.markerIndex % render::kMarkerCount)];
        r = std::max(r, s.fill == render::MarkerFill::Open ? 2 : 1);
    }
    std::array<int, render::kMarkerCount> shapes{};
    for (int k = 0; k < render::kMarkerCount; ++k) shapes[std::size_t(k)] = (kDiamond + k) % render::kMarkerCount;
    std::stable_sort(shapes.begin(), shapes.end(),
                     [&](int a, int b) { return rank[std::size_t(a)] < rank[std::size_t(b)]; });
    return shapes;
}

}  // namespace

void addReferenceFlowrates(render::PlotSpec& spec, const std::vector<ReferenceFlowrate>& references) {
    const std::array<int, render::kMarkerCount> shapes = referenceShapes(spec);
    // Every published value is black: the k-th line gets the k-th dash
    // pattern from the second on (the first, plain dashes, is the measured
    // no-obstacle lines'), the k-th marker the k-th of `shapes`, so no two
    // share one. A line's stated error is its band.
    int lines = 0, markers = 0;
    for (const ReferenceFlowrate& r : references) {
        if (!r.x) {
            const int dash = (1 + lines++) % render::kReferenceDashCount;
            spec.referenceLines.push_back({r.flowrate, r.label, render::kBlackColor, dash, r.error > 0.0 ? r.error : 0.0});
            continue;
        }
        render::Series s;
        s.kind = render::SeriesKind::Markers;
        s.fill = render::MarkerFill::Open;
        s.colorIndex = render::kBlackColor;
        s.markerIndex = shapes[std::size_t(markers++ % render::kMarkerCount)];
        s.label = r.label;
        s.x = {*r.x};
        s.y = {r.flowrate};
        s.yerr = {r.error};
        spec.series.push_back(s);
    }
}

}  // namespace hopperlab
