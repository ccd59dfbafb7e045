#include "figures/ReferenceFlowrates.h"

namespace hopperlab {

void addReferenceFlowrates(render::PlotSpec& spec, const std::vector<ReferenceFlowrate>& references) {
    // render::kMarkerCount's order: circle, square, triangle (the curves'
    // first shapes), then diamond, inverted, right- and left-pointing triangle.
    constexpr int kDiamond = 3;
    // Every published value is black: the k-th line gets the k-th dash
    // pattern, the k-th marker the k-th shape from the diamond on.
    int lines = 0, markers = 0;
    for (const ReferenceFlowrate& r : references) {
        if (!r.x) {
            spec.referenceLines.push_back({r.flowrate, r.label, render::kBlackColor, lines++});
            continue;
        }
        render::Series s;
        s.kind = render::SeriesKind::Markers;
        s.fill = render::MarkerFill::Open;
        s.colorIndex = render::kBlackColor;
        s.markerIndex = kDiamond + markers++ % (render::kMarkerCount - kDiamond);
        s.label = r.label;
        s.x = {*r.x};
        s.y = {r.flowrate};
        s.yerr = {r.error};
        spec.series.push_back(s);
    }
}

}  // namespace hopperlab
