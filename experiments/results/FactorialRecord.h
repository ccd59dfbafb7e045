#pragma once
#include <string>
#include <vector>

#include "results/VerdictFactorial.h"

namespace hopperlab {

// factorial.csv, the verdict factorial's table of measured cells as
// `hopperlab factorial` writes it: a header, then one row per cell with the
// five factor values as the YAML writes them (0.1585, same, rest, ...), the
// scan's numbers (open flowrate, best D and best H with their flowrates),
// whether it is confirmed, the confirmation's numbers, the gains, and last
// the scan's results file; every number with the digits that read back
// exactly (exactNumber, NumberText.h). A table written by an earlier summary stands in
// for results files no longer at hand (they stay out of git): `factorial
// --recorded` reads it back (readFactorialCsv).
std::string factorialCsv(const std::vector<GainCell>& cells);

// The cells of a factorial.csv, marked `recorded`. Their levels are not set
// (addRecordedCells sets them over every cell) and they carry no scan, so an
// unconfirmed one gets no confirmation file. Throws std::invalid_argument
// naming the file, the line and the column of anything that does not parse:
// a missing or reordered column, a value that is not a factor's, a number
// that is not one, a cell twice.
std::vector<GainCell> readFactorialCsv(const std::string& path);
// The same from the file's text; `path` names it in errors.
std::vector<GainCell> parseFactorialCsv(const std::string& text, const std::string& path);

}  // namespace hopperlab
