#pragma once
#include <string>
#include <vector>

namespace hopperlab {

// `hopperlab factorial`: the verdict factorial from finished runs
// (VerdictFactorial.h). Reads the scans' and the confirmations' results
// files, prints and writes the cell table (factorial.md, factorial.csv),
// writes confirm/<cell slug>.yaml for every cell not yet confirmed, and, once
// the design is complete and confirmed, the main effects and two-factor
// interactions on the open flowrate and on the gains, with the figures.
struct FactorialCommandArgs {
    std::vector<std::string> scans;          // results.h5 of the scan files
    std::vector<std::string> confirmations;  // results.h5 of the confirmation files
    std::string outDir = "out/verdict_factorial";
};
int factorialCommand(const FactorialCommandArgs& args);

}  // namespace hopperlab
