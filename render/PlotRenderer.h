#pragma once
#include "RenderApi.h"
#include "Renderer.h"

namespace hopperlab::render {

// A 2D line/scatter plot in the style of a physics paper: framed axes with
// inward ticks at round numbers, error bars with caps, dashed reference
// lines, a legend placed where it hides no data. Throws RenderError on
// invalid input.
Image renderPlot(Renderer& renderer, const PlotSpec& spec);

}  // namespace hopperlab::render
