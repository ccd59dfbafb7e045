#pragma once
#include <string>
#include <vector>

#include "Experiment.h"
#include "FrameCapture.h"
#include "RenderApi.h"
#include "StoredResults.h"

namespace hopperlab {

// The renderer module, loaded on first use; throws std::runtime_error with
// every place it looked when it cannot be loaded.
const render::Api& renderer();

// Snapshot series and panels from the frames a run captured. File names:
//   snapshots/point<PPP>_sample<SSS>_t<TTTT.TTT>.png   (one per frame)
//   panel_sample<SSS>_t<TTTT.TTT>.png                  (one per panel)
// Returns the files written (relative to outDir).
std::vector<std::string> writeSnapshotFigures(const Experiment& e, const FrameCapture& frames,
                                              const std::string& outDir);

// Every plot of outputs.plots, drawn from stored results. Returns the files
// written (relative to outDir).
std::vector<std::string> writePlots(const StoredResults& results, const std::string& outDir);

// The smallest of 1, 2, 2.5, 5 x 10^k at or above v: colour bars end on a
// round number.
double roundUp(double v);

}  // namespace hopperlab
