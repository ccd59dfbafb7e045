#include "results/NumberText.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace hopperlab {

std::string numberText(double v, const char* pattern) {
    if (!std::isfinite(v)) return "-";
    char text[64];
    std::snprintf(text, sizeof text, pattern, v);
    return text;
}

std::string withError(double v, double e, const char* pattern) {
    if (!std::isfinite(v)) return "-";
    return std::isfinite(e) ? numberText(v, pattern) + " +- " + numberText(e, pattern) : numberText(v, pattern);
}

std::string plainNumber(double v) {
    if (!std::isfinite(v)) return "-";
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string shortNumber(double v) { return numberText(v, "%.4g"); }

}  // namespace hopperlab
