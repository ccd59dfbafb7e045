#include "Ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <utility>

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

// Labels are plain decimals when every labelled value lies in this range.
constexpr double kPlainLow = 1e-3, kPlainHigh = 1e4;

// m x 10^k, for log ticks.
struct LogTick {
    int mantissa, exponent;
    double value() const { return mantissa * std::pow(10.0, exponent); }
};

bool inside(double value, double lo, double hi) { return value >= lo * (1.0 - 1e-9) && value <= hi * (1.0 + 1e-9); }

std::vector<LogTick> mantissaTicks(double lo, double hi, std::initializer_list<int> mantissas) {
    std::vector<LogTick> ticks;
    for (int k = decade(lo); k <= decade(hi); ++k) {
        for (int m : mantissas) {
            const LogTick tick{m, k};
            if (inside(tick.value(), lo, hi)) ticks.push_back(tick);
        }
    }
    return ticks;
}

std::string logLabel(const LogTick& tick, bool plain) {
    if (!plain) {
        const std::string power = "10" + superscript(tick.exponent);
        return tick.mantissa == 1 ? power : std::to_string(tick.mantissa) + "×" + power;
    }
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", std::max(0, -tick.exponent), tick.value());
    return buffer;
}

AxisTicks labelled(const std::vector<LogTick>& ticks, std::vector<double> minor) {
    AxisTicks axis;
    const bool plain = std::all_of(ticks.begin(), ticks.end(),
                                   [](const LogTick& t) { return inside(t.value(), kPlainLow, kPlainHigh); });
    for (const LogTick& tick : ticks) {
        axis.values.push_back(tick.value());
        axis.labels.push_back(logLabel(tick, plain));
    }
    axis.minor = std::move(minor);
    return axis;
}

// The m x 10^k (m = 1..9) inside [lo, hi] that `ticks` does not label.
std::vector<double> otherMantissas(double lo, double hi, const std::vector<LogTick>& ticks) {
    std::vector<double> minor;
    for (const LogTick& t : mantissaTicks(lo, hi, {1, 2, 3, 4, 5, 6, 7, 8, 9})) {
        const bool taken = std::any_of(ticks.begin(), ticks.end(), [&](const LogTick& u) {
            return u.mantissa == t.mantissa && u.exponent == t.exponent;
        });
        if (!taken) minor.push_back(t.value());
    }
    return minor;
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

AxisTicks linearTicks(double lo, double hi, int maxTicks) { return linearTicks(niceTicks(lo, hi, maxTicks)); }

AxisTicks linearTicks(const TickSet& ticks) {
    AxisTicks axis;
    axis.values = ticks.values;
    for (double v : ticks.values) axis.labels.push_back(formatTick(v, ticks));
    return axis;
}

AxisTicks logTicks(double lo, double hi, int maxTicks) {
    maxTicks = std::max(maxTicks, 2);
    if (!(lo > 0.0) || !(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {};
    const double a = std::log10(lo), b = std::log10(hi);
    const int firstDecade = static_cast<int>(std::ceil(a - 1e-9));
    const int lastDecade = static_cast<int>(std::floor(b + 1e-9));
    const int decadesInside = std::max(0, lastDecade - firstDecade + 1);

    if (decadesInside < 3) {
        std::vector<LogTick> fewest;
        for (const auto& mantissas : {std::initializer_list<int>{1, 2, 5}, std::initializer_list<int>{1, 3}}) {
            const std::vector<LogTick> ticks = mantissaTicks(lo, hi, mantissas);
            if (ticks.size() >= 2 && static_cast<int>(ticks.size()) <= maxTicks) {
                return labelled(ticks, otherMantissas(lo, hi, ticks));
            }
            if (ticks.size() >= 2 && (fewest.empty() || ticks.size() < fewest.size())) fewest = ticks;
        }
        if (decadesInside < 2) {
            // Too narrow for two round ticks: the range is nearly linear anyway.
            if (fewest.empty()) return linearTicks(lo, hi, maxTicks);
            return labelled(fewest, otherMantissas(lo, hi, fewest));  // over maxTicks, but the fewest there are
        }
    }

    // Powers of ten, every `step` decades (1, 2, 3, 5, 10, 20, 30, 50, ...).
    int step = 1;
    const auto multiples = [&](int s) {
        const int first = static_cast<int>(std::ceil(static_cast<double>(firstDecade) / s));
        const int last = static_cast<int>(std::floor(static_cast<double>(lastDecade) / s));
        return std::pair{first, last};
    };
    for (int scale = 1;; scale *= 10) {
        bool found = false;
        for (int m : {1, 2, 3, 5}) {
            step = m * scale;
            const auto [first, last] = multiples(step);
            if (last - first + 1 <= maxTicks) {
                found = true;
                break;
            }
        }
        if (found) break;
    }
    std::vector<LogTick> ticks;
    const auto [first, last] = multiples(step);
    for (int i = first; i <= last; ++i) ticks.push_back({1, i * step});
    std::vector<double> minor;
    if (step == 1) {
        if (b - a <= kMinorTickDecades + 1e-9) minor = otherMantissas(lo, hi, ticks);
    } else {
        for (int k = firstDecade; k <= lastDecade; ++k) {
            if (k % step != 0) minor.push_back(std::pow(10.0, k));
        }
    }
    return labelled(ticks, minor);
}

}  // namespace hopperlab::render
