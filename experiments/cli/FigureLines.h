#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace hopperlab {

// The lines naming a run's figures (`figures`: paths relative to `outDir`).
// A snapshot series is one line, however many frames it has:
//   figures: 41 snapshots in OUT/snapshots/ (point000_sample000_t0000.500.png ... point000_sample000_t0020.500.png)
// and every other figure (panels, plots: a few) one line each:
//   figure: OUT/flowrate_vs_obstacle_diameter.png
void printFigureLines(std::FILE* to, const std::string& outDir, const std::vector<std::string>& figures);

}  // namespace hopperlab
