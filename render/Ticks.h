#pragma once
// Axis ticks at round numbers, shared by plot axes and the colour bar.
// Pure arithmetic (no GL), so the tests link it directly.

#include <string>
#include <vector>

namespace hopperlab::render {

struct TickSet {
    double step = 1.0;
    std::vector<double> values;  // multiples of step inside [lo, hi]
    int decimals = 0;            // digits after the point that show every value exactly
};

// The smallest of {1, 2, 2.5, 5, 10} x 10^k that is >= rawStep (rawStep > 0).
double niceStep(double rawStep);

// Ticks at multiples of a nice step, no more than maxTicks of them (>= 2)
// inside [lo, hi]. Values within 1e-9 step of zero are exactly 0. An empty or
// non-finite range gives no ticks.
TickSet niceTicks(double lo, double hi, int maxTicks);

// A round number >= value > 0 suitable as an axis end, e.g. 3.7 -> 4, 0.62 -> 0.8 (a multiple of the
// nice step for about five ticks).
double niceCeil(double value);

// Formats a tick with the set's decimals, a typographic minus (U+2212) and,
// for very large or small steps, "m×10ⁿ" with a Unicode superscript exponent.
std::string formatTick(double value, const TickSet& ticks);

}  // namespace hopperlab::render
