#pragma once
#include <string>
#include <vector>

#include "experiment/Experiment.h"
#include "results/AccuracyResult.h"

namespace hopperlab {

// accuracy.md (tables) and accuracy.csv, each written whole or not at all
// (DurableFile.h), and three log-log plots; returns the files written.
std::vector<std::string> writeAccuracyReport(const AccuracyReport& report, const Experiment& experiment,
                                             const std::string& outDir);

// The names of every file writeAccuracyReport may write, relative to its
// folder, for the command to check before it writes any.
std::vector<std::string> accuracyReportFiles();

}  // namespace hopperlab
