#include "results/NumberText.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <system_error>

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

std::string exactNumber(double v) {
    char text[40];
    for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, v);
        if (!std::isfinite(v) || std::strtod(text, nullptr) == v) break;
    }
    return text;
}

ExactNumber readExactNumber(const std::string& text) {
    ExactNumber n;
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, n.value);
    if (error == std::errc::result_out_of_range)
        n.refusal = "is out of the range of a double";
    else if (error != std::errc() || stop != end || text.empty())
        n.refusal = "is not a number";
    else if (std::isinf(n.value))
        n.refusal = "is not finite";
    return n;
}

}  // namespace hopperlab
