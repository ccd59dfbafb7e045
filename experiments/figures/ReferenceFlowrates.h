#pragma once
#include <vector>

#include "experiment/Experiment.h"
#include "render/RenderApi.h"

namespace hopperlab {

// The plot entry's reference flowrates (PlotOutputs::references) added to a
// flowrate figure after its measured curves, in black (the palette's colour
// for references, never a curve's): each one with an x as an open diamond
// with its error bar, each one without as a horizontal reference line across
// the axes. The legend names every one by its label.
void addReferenceFlowrates(render::PlotSpec& spec, const std::vector<ReferenceFlowrate>& references);

}  // namespace hopperlab
