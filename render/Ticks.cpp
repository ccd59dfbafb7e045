#include "Ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hopperlab::render {

namespace {

// floor(log10(x)) that is not fooled by 0.1 being stored as 0.09999...
int decade(double x) {
    return static_cast<int>(std::floor(std::log10(x) + 1e-9));
}

std::string superscript(int exponent) {
    static const char* const digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string text = exponent < 0 ? "⁻" : "";
    const std::string plain = std::to_string(std::abs(exponent));
    for (char c : plain) text += digits[c - '0'];
    return text;
}

std::string withTypographicMinus(std::string text) {
    if (!text.empty() && text[0] == '-') text.replace(0, 1, "−");
    return text;
}

}  // namespace

double niceStep(double rawStep) {
    const double magnitude = std::pow(10.0, decade(rawStep));
    for (double mantissa : {1.0, 2.0, 2.5, 5.0}) {
        if (mantissa * magnitude >= rawStep * (1.0 - 1e-9)) return mantissa * magnitude;
    }
    return 10.0 * magnitude;
}

TickSet niceTicks(double lo, double hi, int maxTicks) {
    maxTicks = std::max(maxTicks, 2);
    TickSet ticks;
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;  // no range, no ticks
    // Start from the step that would give maxTicks - 1 intervals and grow it
    // until the count fits (a nice step can land a tick on each end).
    double step = niceStep((hi - lo) / (maxTicks - 1));
    for (;;) {
        ticks.values.clear();
        const double first = std::ceil(lo / step - 1e-9);
        const double last = std::floor(hi / step + 1e-9);
        for (double k = first; k <= last; k += 1.0) {
            const double value = k * step;
            ticks.values.push_back(std::abs(value) < 1e-9 * step ? 0.0 : value);
        }
        if (static_cast<int>(ticks.values.size()) <= maxTicks) break;
        step = niceStep(step * 1.0001);
    }
    ticks.step = step;
    const int k = decade(step);
    const double mantissa = step / std::pow(10.0, k);
    ticks.decimals = std::max(0, -k + (std::abs(mantissa - 2.5) < 1e-6 ? 1 : 0));
    return ticks;
}

double niceCeil(double value) {
    const double step = niceStep(value / 5.0);
    return std::ceil(value / step - 1e-9) * step;
}

std::string formatTick(double value, const TickSet& ticks) {
    char buffer[64];
    const int k = decade(ticks.step);
    if (k >= 5 || k <= -5) {
        if (value == 0.0) return "0";
        const int exponent = decade(std::abs(value));
        const double mantissa = value / std::pow(10.0, exponent);
        std::snprintf(buffer, sizeof buffer, "%.*g", 3, mantissa);
        return withTypographicMinus(std::string(buffer) + "×10" + superscript(exponent));
    }
    std::snprintf(buffer, sizeof buffer, "%.*f", ticks.decimals, value);
    std::string text = buffer;
    // "-0.0" can come out of rounding a tiny negative value.
    if (text.find_first_not_of("-0.") == std::string::npos) text = text.substr(text[0] == '-');
    return withTypographicMinus(text);
}

}  // namespace hopperlab::render
