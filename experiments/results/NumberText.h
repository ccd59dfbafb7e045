#pragma once
#include <string>

namespace hopperlab {

// How the reports, tables, figure labels and messages write a number, in
// one place, so that one value reads the same everywhere. A number that is
// not finite (a missing value: NaN, or an infinity) is written "-".

// printf's `pattern` applied to v: numberText(74.2, "%.2f") is "74.20".
std::string numberText(double v, const char* pattern);
// "74.20 +- 0.10", `pattern` for both; v alone when e is not finite.
std::string withError(double v, double e, const char* pattern = "%.2f");
// Six significant digits without trailing zeros, as a stream writes a
// double by default: "1.6", "0.1585", "2", "1e-05".
std::string plainNumber(double v);
// Four significant digits: "2.143", "30", "1e-05".
std::string shortNumber(double v);

}  // namespace hopperlab
