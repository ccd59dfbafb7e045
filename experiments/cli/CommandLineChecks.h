#pragma once
// What main checks on the command line before any command runs: the range
// of every numeric flag, and the nearest known name to an unknown command
// or flag.
#include <CLI/CLI.hpp>

#include <string>

namespace hopperlab {

// Every numeric flag is checked as a YAML field is: a finite number within
// a range, named in a one-line message (NaN, infinities, negatives and
// absurd magnitudes never reach the command). CLI11 runs validators on the
// text, before conversion, so "nan", "1e999" and "9999999999" get the same
// message as "0". `whole`: digits only, no fraction or exponent.
// The bounds read as a user would write them ("[1e-9, 1000000]").
CLI::Validator numberIn(double lo, double hi, const std::string& what, bool whole = false);
// The same for a range open at `lo`: "more than 5 and at most 3600".
CLI::Validator numberAbove(double lo, double hi, const std::string& what);

// Refuses "-" for an argument that cannot come from standard input (an
// HDF5 file is read by seeking), naming what it expects instead.
CLI::Validator notStandardInput(const std::string& what);

// An unknown command, or an unknown flag of a known one, named with the
// nearest known one ("did you mean"); "" when the command line has neither.
// Asked even when --help stopped the parse: `hopperlab study --help` names
// the unknown command rather than printing the main help.
std::string unknownWord(CLI::App& app, int argc, char** argv);

}  // namespace hopperlab
