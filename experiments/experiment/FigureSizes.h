#pragma once
#include <optional>
#include <string>

#include "experiment/Experiment.h"

namespace hopperlab {

// Image sizes the renderer can draw, known when the file is read, so a size
// it would refuse stops the run before the simulation, not after it.
// render/PlotRenderer.cpp draws plots from 200 x 150 px; SnapshotRenderer.cpp
// draws frames and panels from 64 px a side, and only as wide as their
// margins, the gaps between scenes and the colour bar, whose type grows with
// the height (2 % of it, at least 11 px). The colour bar's labels are
// measured by the font only when drawn: the width here is the renderer's
// layout with the label widths measured once (FigureSizes.cpp), a few
// pixels to the safe side.

// "" when `scenes` scenes side by side fit `size`; else what does not,
// with the width that would.
std::string snapshotSizeProblem(const ImageSize& size, int scenes, const std::optional<double>& speedMax);
// "" when a plot can be drawn at `size`; else why not.
std::string plotSizeProblem(const ImageSize& size);

}  // namespace hopperlab
