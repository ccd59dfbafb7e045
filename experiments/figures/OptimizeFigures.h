#pragma once
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "results/OptimizeResult.h"
#include "results/OptimizeStudy.h"

namespace hopperlab {

// What `hopperlab optimize` shows a reader: the summary it prints, the
// flowrate plot and optimize.md.

// The table of evaluated points (sorted by value, the best marked), the
// fitted optimum, the confirmation against no obstacle, the cost and the verdict.
void printOptimizeSummary(std::FILE* out, const OptimizeStudy& study, const OptimizeResult& result);

// One line per round of the search on stderr (unless quiet): the points
// that got samples in it with their Q so far, the samples used, the wall
// time. For optimize()'s onRound.
class OptimizeRoundLines {
public:
    OptimizeRoundLines(const OptimizeStudy& study, bool quiet);
    void operator()(const OptimizeResult& result, const std::string& stage);

private:
    const OptimizeStudy& st_;
    bool quiet_, tty_;
    std::vector<std::size_t> seen_;  // each point's samples at the last line
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// "flowrate_vs_obstacle_<over>.png".
std::string optimizePlotName(const OptimizeStudy& study);

// Q +- standard error against the searched parameter, the confirmed best,
// no obstacle as a line with its error band, the fitted optimum when it is
// interior. Throws std::runtime_error when the renderer fails.
void writeOptimizePlot(const std::string& outDir, const OptimizeStudy& study, const OptimizeResult& result);

// optimize.md: the command, the scene, the search, the table, the fit, the
// verdict and (withPlot) the plot; written as report.md is
// (writeFileReplacing: whole or not at all).
void writeOptimizeReport(const std::string& path, const OptimizeStudy& study, const OptimizeResult& result,
                         bool withPlot);

}  // namespace hopperlab
