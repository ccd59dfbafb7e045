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

// Ticks of one axis ready to draw: labelled ticks with their text, and
// unlabelled minor ticks (drawn shorter).
struct AxisTicks {
    std::vector<double> values;       // labelled ticks, ascending, inside [lo, hi]
    std::vector<std::string> labels;  // one per value
    std::vector<double> minor;        // unlabelled ticks, ascending, inside [lo, hi]
};

// Linear axis: niceTicks() labelled with formatTick(), no minor ticks.
AxisTicks linearTicks(const TickSet& ticks);
AxisTicks linearTicks(double lo, double hi, int maxTicks);

// Logarithmic axis over [lo, hi] (0 < lo < hi), at most maxTicks labelled ticks:
//  - three or more powers of ten inside the range: labelled ticks at powers
//    10^k, every decade or, when that is more than maxTicks, every 2nd, 3rd,
//    5th, 10th, ... decade (exponents multiple of the step). Minor ticks at
//    2..9 x 10^k when every decade is labelled and the range spans at most
//    kMinorTickDecades decades; at the skipped decades otherwise.
//  - fewer than three powers of ten inside: labelled ticks at 1, 2, 5 x 10^k
//    (or 1, 3 x 10^k if those are too many), minor ticks at the other
//    m x 10^k, m = 2..9; with two decades inside and neither fitting, decades
//    as above. A range too narrow for two such ticks (under a factor of
//    about 2.5) falls back to linearTicks().
// Labels: when every labelled value lies in [10^-3, 10^4] they are plain
// decimals ("0.001", "0.02", "1", "10", "5000"); otherwise every label of the
// axis is a power of ten, "10⁻⁴", "10⁰", "10²", or "m×10ⁿ" ("2×10⁻⁵") for
// 1, 2, 5 ticks. One axis never mixes the two styles. An empty, non-positive
// or non-finite range gives no ticks.
inline constexpr double kMinorTickDecades = 6.0;
AxisTicks logTicks(double lo, double hi, int maxTicks);

}  // namespace hopperlab::render
