#pragma once
#include <string>
#include <vector>

#include "results/VerdictFactorial.h"

namespace hopperlab {

// What `hopperlab factorial` reports: the cells whose effects are estimated
// and the cells measured outside a half fraction, if one was chosen.
struct FactorialReportInput {
    std::vector<GainCell> cells;
    std::vector<GainCell> outside;
    std::string fraction;  // "I = -ABCDE (...)", or "" for every cell
    std::size_t scanFiles = 0, confirmationFiles = 0;
    // The earlier summaries' tables the recorded cells come from (--recorded).
    std::string recordedTables;
};

// The cell table as factorial.md shows it (markdown), for the terminal too.
std::string factorialCellTable(const std::vector<GainCell>& cells);

// factorial.md (the cell table; once every cell is confirmed, the main
// effects and two-factor interactions on the open flowrate and the gains,
// with gain_effects.png and gain_interaction.png) and factorial.csv (every
// cell measured, inside the fraction or not), each file written whole or
// not at all, one at a time.
// Returns "" when the effects were estimated, else why not ("effects not
// estimated yet: ..."). Throws std::runtime_error when a file cannot be written.
std::string writeFactorialReport(const FactorialReportInput& input, const std::string& outDir);

// The names of every file writeFactorialReport may write, relative to its
// folder, for the command to check before it writes any.
std::vector<std::string> factorialReportFiles();

}  // namespace hopperlab
