#pragma once
#include <string>
#include <vector>

#include "results/Analysis.h"
#include "experiment/Experiment.h"
#include "experiment/OutputNames.h"
#include "figures/FrameCapture.h"
#include "render/RenderApi.h"
#include "results/StoredResults.h"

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


// Every plot of outputs.plots, drawn from stored results and their analysis
// (fits, optima). Returns the files written (relative to outDir).
std::vector<std::string> writePlots(const StoredResults& results, const std::string& outDir);
std::vector<std::string> writePlots(const StoredResults& results, const ResultsAnalysis& analysis,
                                    const std::string& outDir);
// What one plot file shows ("" for a file no plot writes).
std::string plotCaption(const Experiment& e, const std::string& file);

// The smallest of 1, 2, 2.5, 5 x 10^k at or above v: colour bars end on a
// round number.
double roundUp(double v);

// v rounded up to a tenth of roundUp(v): 7.3 -> 8, 3.1 -> 3.5, 0.62 -> 0.7;
// the top of a snapshot's speed scale.
double speedScaleTop(double v);

}  // namespace hopperlab
