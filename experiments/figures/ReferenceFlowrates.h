#pragma once
#include <vector>

#include "experiment/Experiment.h"
#include "render/RenderApi.h"

namespace hopperlab {

// The plot entry's reference flowrates (PlotOutputs::references) added to a
// flowrate figure after its measured curves, in black (the palette's colour
// for references, never a curve's): each one with an x as an open marker
// with its error bar, one shape each, shapes the figure's curves do not use
// first; each one without as a horizontal reference line across the axes,
// one dash pattern each. The legend names every one by its label.
void addReferenceFlowrates(render::PlotSpec& spec, const std::vector<ReferenceFlowrate>& references);

}  // namespace hopperlab
