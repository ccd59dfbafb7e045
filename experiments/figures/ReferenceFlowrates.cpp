#include "figures/ReferenceFlowrates.h"

namespace hopperlab {

void addReferenceFlowrates(render::PlotSpec& spec, const std::vector<ReferenceFlowrate>& references) {
    constexpr int kDiamond = 3;  // render::kMarkerCount's order: circle, square, triangle, diamond, ...
    // Every published line is black: the k-th gets the k-th dash pattern.
    int lines = 0;
    for (const ReferenceFlowrate& r : references) {
        if (!r.x) {
            spec.referenceLines.push_back({r.flowrate, r.label, render::kBlackColor, lines++});
            continue;
        }
        render::Series s;
        s.kind = render::SeriesKind::Markers;
        s.fill = render::MarkerFill::Open;
        s.colorIndex = render::kBlackColor;
        s.markerIndex = kDiamond;
        s.label = r.label;
        s.x = {*r.x};
        s.y = {r.flowrate};
        s.yerr = {r.error};
        spec.series.push_back(s);
    }
}

}  // namespace hopperlab
