#pragma once
#include <string>
#include <vector>

#include "results/Analysis.h"
#include "results/StoredResults.h"

namespace hopperlab {

// Writes report.md beside the results: the headline numbers a reader sets
// beside the published study (flowrate per point; without an obstacle; the
// best flowrate over D and over H with where it is and A/d there, with
// their errors; the band's zone breakpoints; the critical density), then
// every figure with what it shows and its PNG. `figures` are the files the
// run wrote (relative to outDir); panels and snapshots already in outDir
// from an earlier run are listed too, so `hopperlab plot` in place keeps
// them. Returns the file name.
std::string writeRunReport(const StoredResults& results, const std::vector<std::string>& figures,
                           const std::string& outDir);
// The same from an analysis already made of these results.
std::string writeRunReport(const StoredResults& results, const ResultsAnalysis& analysis,
                           const std::vector<std::string>& figures, const std::string& outDir);

}  // namespace hopperlab
