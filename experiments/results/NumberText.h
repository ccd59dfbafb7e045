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

// What is written to be read back (factorial.csv, a confirmation's YAML,
// the export) is written exactly and read exactly, so that a number
// survives its round trip bit for bit.

// The fewest significant digits, 15 to 17, that read back as the same
// double, as printf's %g writes them: "0.2" (not 0.20000000000000001),
// "1.8350000000000002", "1e-05"; "nan", "inf" or "-inf" when not finite.
std::string exactNumber(double v);

// The double a whole text spells, read exactly (std::from_chars: no
// leading space or '+', no hex, nothing after the number) or the reason it
// is none: "is not a number", "is out of the range of a double" (1e999,
// which strtod would read as inf), "is not finite" (inf). "nan" is read
// as NaN: the writers spell a missing value so.
struct ExactNumber {
    double value = 0.0;
    std::string refusal;  // empty when `value` is the text's number
};
ExactNumber readExactNumber(const std::string& text);

}  // namespace hopperlab
