#include "PlotRenderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "PlotLegend.h"
#include "RenderError.h"
#include "Ticks.h"

namespace hopperlab::render {

static_assert(kMarkerCount == kMarkerShapeCount, "RenderApi.h and Canvas.h list the same markers");

namespace {

struct ResolvedSeries {
    const Series* series;
    Rgba color;
    MarkerShape marker;
};

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void include(double v) {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
};

// Type sizes and strokes, all proportional to the figure so a small plot
// is a scaled copy of a large one (19 px labels at 1000 x 700).
struct Typography {
    int tick, label, title, legend;
    double margin, frame, tickLength, pad;
    PlotStroke stroke;
    std::vector<double> markerDashes, seriesDashes;
    std::vector<double> referenceDashes[kReferenceDashCount];
    const std::vector<double>& referenceDash(int index) const {
        return referenceDashes[((index % kReferenceDashCount) + kReferenceDashCount) % kReferenceDashCount];
    }
};

Typography typography(const PlotSpec& spec) {
    const double base = std::max(11.0, std::round(0.019 * std::min<double>(spec.width, 1.4 * spec.height)));
    Typography t;
    t.tick = static_cast<int>(base);
    t.label = static_cast<int>(std::lround(1.1 * base));
    t.title = static_cast<int>(std::lround(1.2 * base));
    t.legend = static_cast<int>(std::lround(0.95 * base));
    t.margin = std::round(0.8 * base);
    t.frame = std::max(1.0, std::round(base / 12.0));
    t.tickLength = std::round(0.4 * base);
    t.pad = std::round(0.4 * base);
    t.stroke.lineWidth = std::max(1.5, 0.11 * base);
    t.stroke.markerRadius = std::round(0.36 * base);
    t.stroke.markerStroke = std::max(1.5, 0.1 * base);
    t.stroke.dotRadius = std::max(1.2, 0.1 * base);
    t.referenceDashes[0] = {0.6 * base, 0.35 * base};
    t.referenceDashes[1] = {0.15 * base, 0.3 * base};
    t.referenceDashes[2] = {1.4 * base, 0.4 * base};
    t.markerDashes = {0.6 * base, 0.25 * base, 0.12 * base, 0.25 * base};
    t.seriesDashes = {0.7 * base, 0.35 * base};
    return t;
}

// Whether v can be drawn on an axis: finite, and positive on a log axis.
bool onAxis(double v, bool log) { return std::isfinite(v) && (!log || v > 0.0); }

void validate(const PlotSpec& spec) {
    if (spec.width < 200 || spec.height < 150) {
        throw RenderError("plot: image size " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                          " is below 200x150");
    }
    for (size_t i = 0; i < spec.series.size(); ++i) {
        const Series& s = spec.series[i];
        const std::string name = "plot series " + std::to_string(i) + (s.label.empty() ? "" : " ('" + s.label + "')");
        if (s.x.size() != s.y.size()) {
            throw RenderError(name + ": x has " + std::to_string(s.x.size()) + " values, y has " +
                              std::to_string(s.y.size()));
        }
        if (!(s.opacity >= 0.0 && s.opacity <= 1.0))
            throw RenderError(name + ": opacity must lie in [0, 1] (0 picks the default)");
        if (!s.yerr.empty() && s.yerr.size() != s.y.size()) {
            throw RenderError(name + ": yerr has " + std::to_string(s.yerr.size()) + " values, y has " +
                              std::to_string(s.y.size()));
        }
    }
    const auto checkLimits = [](const std::optional<double>& lo, const std::optional<double>& hi, const char* axis) {
        if (lo && hi && !(*lo < *hi)) throw RenderError(std::string("plot: ") + axis + " axis minimum must be below its maximum");
    };
    checkLimits(spec.xMin, spec.xMax, "x");
    checkLimits(spec.yMin, spec.yMax, "y");
    const auto checkLogLimit = [](bool log, const std::optional<double>& limit, const char* name) {
        if (log && limit && !(*limit > 0.0)) {
            throw RenderError(std::string("plot: the ") + name[0] + " axis is logarithmic, so " + name +
                              " must be positive (got " + std::to_string(*limit) + ")");
        }
    };
    checkLogLimit(spec.xLog, spec.xMin, "xMin");
    checkLogLimit(spec.xLog, spec.xMax, "xMax");
    checkLogLimit(spec.yLog, spec.yMin, "yMin");
    checkLogLimit(spec.yLog, spec.yMax, "yMax");
    const auto checkTicks = [](const std::vector<AxisTick>& ticks, bool log, const char* axis) {
        for (size_t i = 0; i < ticks.size(); ++i) {
            const double v = ticks[i].value;
            if (!onAxis(v, log) || (i > 0 && !(v > ticks[i - 1].value))) {
                throw RenderError(std::string("plot: ") + axis + " tick " + std::to_string(i) + " ('" +
                                  ticks[i].label + "') must be finite, " + (log ? "positive, " : "") +
                                  "and above the tick before it");
            }
        }
    };
    checkTicks(spec.xTicks, spec.xLog, "x");
    checkTicks(spec.yTicks, spec.yLog, "y");
}

// Explicit indices are honoured; the others take the first curve colours
// (kCurveColors) and markers no explicit series uses, in order, so two
// curves never share a colour by accident.
std::vector<ResolvedSeries> resolveStyles(const PlotSpec& spec) {
    std::vector<int> usedColors, usedMarkers;
    for (const Series& s : spec.series) {
        if (s.colorIndex >= 0) usedColors.push_back(s.colorIndex % kPaletteSize);
        if (s.markerIndex >= 0) usedMarkers.push_back(s.markerIndex % kMarkerShapeCount);
    }
    // The cursor walks 0 .. count-1; value() turns a step into an index.
    const auto nextFree = [](int& cursor, const std::vector<int>& used, int count, auto value) {
        for (int tries = 0; tries < count; ++tries, ++cursor) {
            if (std::find(used.begin(), used.end(), value(cursor % count)) == used.end()) return value(cursor++ % count);
        }
        return value(cursor++ % count);
    };
    const auto same = [](int k) { return k; };
    int colorCursor = 0, markerCursor = 0;
    std::vector<ResolvedSeries> resolved;
    for (const Series& s : spec.series) {
        const int color = s.colorIndex >= 0 ? s.colorIndex
                                            : nextFree(colorCursor, usedColors, kCurveColorCount, curveColor);
        const bool hasMarkers = s.kind == SeriesKind::MarkersWithLine || s.kind == SeriesKind::Markers;
        const int marker = s.markerIndex >= 0 ? s.markerIndex
                         : hasMarkers         ? nextFree(markerCursor, usedMarkers, kMarkerShapeCount, same)
                                              : 0;
        resolved.push_back({&s, paletteColor(color), static_cast<MarkerShape>(marker % kMarkerShapeCount)});
    }
    return resolved;
}

std::pair<double, double> axisLimits(Range range, std::optional<double> lo, std::optional<double> hi) {
    if (!(range.lo <= range.hi)) range = {0.0, 1.0};
    if (range.hi - range.lo < 1e-12 * std::max(1.0, std::abs(range.lo))) {
        const double half = range.lo != 0.0 ? 0.1 * std::abs(range.lo) : 1.0;
        range = {range.lo - half, range.hi + half};
    }
    const double pad = 0.05 * (range.hi - range.lo);
    return {lo ? *lo : range.lo - pad, hi ? *hi : range.hi + pad};
}

// The same in log space: `range` holds only positive values; a single value
// gets half a decade either side, a range 5 % of its decades either side.
std::pair<double, double> logAxisLimits(Range range, std::optional<double> lo, std::optional<double> hi) {
    if (!(range.lo <= range.hi)) range = {1.0, 10.0};
    double a = std::log10(range.lo), b = std::log10(range.hi);
    if (b - a < 1e-9) {
        a -= 0.5;
        b += 0.5;
    }
    const double pad = 0.05 * (b - a);
    return {lo ? *lo : std::pow(10.0, a - pad), hi ? *hi : std::pow(10.0, b + pad)};
}

struct Axes {
    Rect area;                 // the framed plotting rectangle, whole pixels
    double x0, x1, y0, y1;     // data limits
    bool xLog = false, yLog = false;
    AxisTicks xTicks, yTicks;
    // Positions along the axes in [0, 1] (x from the left, y from the top);
    // log axes map log10 of the value linearly.
    double fractionX(double x) const {
        return xLog ? (std::log10(x) - std::log10(x0)) / (std::log10(x1) - std::log10(x0)) : (x - x0) / (x1 - x0);
    }
    double fractionY(double y) const {
        return yLog ? (std::log10(y1) - std::log10(y)) / (std::log10(y1) - std::log10(y0)) : (y1 - y) / (y1 - y0);
    }
    Point map(double x, double y) const {
        return {area.left + fractionX(x) * area.width(), area.top + fractionY(y) * area.height()};
    }
};

// Whether neighbouring labels of `ticks`, centred on their ticks along an
// axis `length` pixels long, keep `gap` pixels apart. size(label) is the
// label's extent along the axis.
template <typename Fraction, typename Size>
bool labelsKeepApart(const AxisTicks& ticks, double length, double gap, Fraction fraction, Size size) {
    for (size_t i = 1; i < ticks.values.size(); ++i) {
        const double distance = std::abs(fraction(ticks.values[i]) - fraction(ticks.values[i - 1])) * length;
        if (distance < 0.5 * (size(ticks.labels[i]) + size(ticks.labels[i - 1])) + gap) return false;
    }
    return true;
}

// Ticks given by hand, those inside [lo, hi], drawn where given.
AxisTicks handTicks(const std::vector<AxisTick>& given, double lo, double hi) {
    AxisTicks ticks;
    for (const AxisTick& tick : given) {
        if (tick.value < lo || tick.value > hi) continue;
        ticks.values.push_back(tick.value);
        ticks.labels.push_back(tick.label);
    }
    return ticks;
}

// Lays out the axes inside the image, leaving `reserveRight` pixels for an
// outside legend. Tick labels decide the left margin, and the x tick count
// drops until its labels no longer touch.
Axes layoutAxes(Canvas& canvas, const PlotSpec& spec, const Typography& t, std::pair<double, double> xLimits,
                std::pair<double, double> yLimits, double reserveRight) {
    Axes axes;
    std::tie(axes.x0, axes.x1) = xLimits;
    std::tie(axes.y0, axes.y1) = yLimits;
    axes.xLog = spec.xLog;
    axes.yLog = spec.yLog;
    // Each text band is a line high, plus however far subscripts in it reach
    // below the font's descender.
    const auto extraDescent = [&](const std::string& text, int size) {
        return static_cast<double>(canvas.measure(text, size).extraDescent());
    };
    double xTickDescent = 0.0;
    for (const AxisTick& tick : spec.xTicks) {
        if (tick.value >= axes.x0 && tick.value <= axes.x1)
            xTickDescent = std::max(xTickDescent, extraDescent(tick.label, t.tick));
    }
    const double top =
        t.margin + (spec.title.empty() ? 0.0 : canvas.lineHeight(t.title) + extraDescent(spec.title, t.title) + t.pad);
    const double bottom =
        spec.height - t.margin -
        (spec.xLabel.empty() ? 0.0 : canvas.lineHeight(t.label) + extraDescent(spec.xLabel, t.label) + 0.5 * t.pad) -
        canvas.lineHeight(t.tick) - xTickDescent - t.pad - t.frame;
    const int maxYTicks = std::max(3, static_cast<int>((bottom - top) / (2.8 * t.tick)));
    if (!spec.yTicks.empty()) {
        axes.yTicks = handTicks(spec.yTicks, axes.y0, axes.y1);
    } else if (spec.yLog) {
        // Log ticks at 1, 2, 5 x 10^k are unevenly spaced: keep a line and a half between labels.
        for (int maxTicks = maxYTicks;; --maxTicks) {
            axes.yTicks = logTicks(axes.y0, axes.y1, maxTicks);
            const auto fraction = [&](double v) { return axes.fractionY(v); };
            if (labelsKeepApart(axes.yTicks, bottom - top, 0.6 * t.tick, fraction,
                                [&](const std::string&) { return static_cast<double>(t.tick); }) ||
                maxTicks <= 2) {
                break;
            }
        }
    } else {
        axes.yTicks = linearTicks(axes.y0, axes.y1, maxYTicks);
    }
    double yLabelWidth = 0.0;
    for (const std::string& label : axes.yTicks.labels) {
        yLabelWidth = std::max<double>(yLabelWidth, canvas.measure(label, t.tick).width);
    }
    // The y label, turned, reaches right by its line height and subscripts.
    const double left =
        t.margin +
        (spec.yLabel.empty() ? 0.0 : canvas.lineHeight(t.label) + extraDescent(spec.yLabel, t.label) + 0.5 * t.pad) +
        yLabelWidth + t.pad + t.frame;
    double right = spec.width - t.margin - reserveRight - 0.5 * t.tick;
    for (int pass = 0; pass < 2; ++pass) {
        const double plotWidth = right - left;
        int maxXTicks = std::max(3, static_cast<int>(plotWidth / (4.5 * t.tick)));
        // Ticks given by hand are drawn where given; otherwise the tick
        // count drops until the labels keep apart.
        if (!spec.xTicks.empty()) {
            axes.xTicks = handTicks(spec.xTicks, axes.x0, axes.x1);
        } else {
            for (;; --maxXTicks) {
                if (spec.xLog) {
                    axes.xTicks = logTicks(axes.x0, axes.x1, maxXTicks);
                    const auto fraction = [&](double v) { return axes.fractionX(v); };
                    const auto width = [&](const std::string& label) {
                        return static_cast<double>(canvas.measure(label, t.tick).width);
                    };
                    if (labelsKeepApart(axes.xTicks, plotWidth, t.tick, fraction, width) || maxXTicks <= 2) break;
                    continue;
                }
                const TickSet ticks = niceTicks(axes.x0, axes.x1, maxXTicks);
                axes.xTicks = linearTicks(ticks);
                double widest = 0.0;
                for (const std::string& label : axes.xTicks.labels) {
                    widest = std::max<double>(widest, canvas.measure(label, t.tick).width);
                }
                const double stepPixels = ticks.step / (axes.x1 - axes.x0) * plotWidth;
                if (widest + t.tick <= stepPixels || maxXTicks <= 2) break;
            }
        }
        // The last label is centred on its tick and may overhang the frame.
        if (axes.xTicks.values.empty() || reserveRight > 0.0) break;
        const double last = axes.xTicks.values.back();
        const double overhang = left + axes.fractionX(last) * plotWidth +
                                0.5 * canvas.measure(axes.xTicks.labels.back(), t.tick).width -
                                (spec.width - t.margin);
        if (overhang <= 0.0) break;
        right -= overhang;
    }
    axes.area = {std::round(left), std::round(top), std::round(right), std::round(bottom)};
    return axes;
}

// A point is drawn when both coordinates are finite and, on a log axis, positive.
bool drawable(const Series& s, size_t i, bool xLog, bool yLog) { return onAxis(s.x[i], xLog) && onAxis(s.y[i], yLog); }
bool drawable(const Series& s, size_t i, const Axes& axes) { return drawable(s, i, axes.xLog, axes.yLog); }

// The ends of point i's error bar, or false when it has none. On a log y
// axis a lower end at or below zero runs out through the bottom of the axes
// (*lowClipped is then set, and the end gets no cap).
bool errorBar(const Series& s, size_t i, const Axes& axes, double overshoot, Point* low, Point* high,
              bool* lowClipped) {
    if (s.yerr.empty() || !std::isfinite(s.yerr[i]) || s.yerr[i] <= 0.0) return false;
    *high = axes.map(s.x[i], s.y[i] + s.yerr[i]);
    *lowClipped = !onAxis(s.y[i] - s.yerr[i], axes.yLog);
    *low = *lowClipped ? Point{high->x, axes.area.bottom + overshoot} : axes.map(s.x[i], s.y[i] - s.yerr[i]);
    return true;
}

// Runs of consecutive drawable points: a missing value (or, on a log axis, a
// value at or below zero) breaks the line. Segments are straight in the
// axes' (possibly logarithmic) coordinates.
std::vector<std::vector<Point>> polylines(const Series& s, const Axes& axes) {
    std::vector<std::vector<Point>> runs(1);
    for (size_t i = 0; i < s.x.size(); ++i) {
        if (drawable(s, i, axes)) runs.back().push_back(axes.map(s.x[i], s.y[i]));
        else if (!runs.back().empty()) runs.emplace_back();
    }
    return runs;
}

// Pixel samples of everything drawn inside the axes, for legend placement.
std::vector<Point> occupiedPixels(const PlotSpec& spec, const Axes& axes) {
    std::vector<Point> points;
    const auto sampleSegment = [&](Point a, Point b) {
        const int n = std::max(1, static_cast<int>(std::hypot(b.x - a.x, b.y - a.y) / 3.0));
        for (int k = 0; k <= n; ++k) points.push_back({a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n});
    };
    for (const Series& s : spec.series) {
        for (size_t i = 0; i < s.x.size(); ++i) {
            if (!drawable(s, i, axes)) continue;
            points.push_back(axes.map(s.x[i], s.y[i]));
            if (!axes.yLog) {
                if (!s.yerr.empty() && std::isfinite(s.yerr[i])) {
                    sampleSegment(axes.map(s.x[i], s.y[i] - s.yerr[i]), axes.map(s.x[i], s.y[i] + s.yerr[i]));
                }
            } else {
                Point low, high;
                bool lowClipped = false;
                if (errorBar(s, i, axes, 0.0, &low, &high, &lowClipped)) sampleSegment(low, high);
            }
        }
        if (s.kind == SeriesKind::MarkersWithLine || s.kind == SeriesKind::Line) {
            for (const auto& run : polylines(s, axes)) {
                for (size_t i = 1; i < run.size(); ++i) sampleSegment(run[i - 1], run[i]);
            }
        }
    }
    for (const ReferenceLine& line : spec.referenceLines) {
        if (onAxis(line.y, axes.yLog)) sampleSegment(axes.map(axes.x0, line.y), axes.map(axes.x1, line.y));
    }
    for (const VerticalMarker& marker : spec.verticalMarkers) {
        if (onAxis(marker.x, axes.xLog)) sampleSegment(axes.map(marker.x, axes.y0), axes.map(marker.x, axes.y1));
    }
    return points;
}

Rgba referenceColor(const ReferenceLine& line) {
    return line.colorIndex >= 0 ? paletteColor(line.colorIndex) : kDarkGrey;
}

// A band needs a positive, finite half-width; anything else draws none.
bool hasBand(const ReferenceLine& line) { return std::isfinite(line.halfWidth) && line.halfWidth > 0.0; }

std::vector<LegendEntry> legendEntries(const PlotSpec& spec, const std::vector<ResolvedSeries>& styles,
                                       const Typography& t) {
    std::vector<LegendEntry> entries;
    for (const ResolvedSeries& r : styles) {
        const Series& s = *r.series;
        if (s.label.empty()) continue;
        LegendEntry entry;
        entry.label = s.label;
        entry.color = r.color;
        entry.marker = r.marker;
        entry.openMarker = s.fill == MarkerFill::Open;
        switch (s.kind) {
        case SeriesKind::MarkersWithLine: entry.swatch = SwatchKind::MarkerOnLine; break;
        case SeriesKind::Markers: entry.swatch = SwatchKind::Marker; break;
        case SeriesKind::Dots: entry.swatch = SwatchKind::Dots; break;
        case SeriesKind::Line:
            entry.swatch = SwatchKind::Line;
            if (s.lineStyle == LineStyle::Dashed) entry.dashPattern = t.seriesDashes;
            break;
        }
        entries.push_back(entry);
    }
    for (const ReferenceLine& line : spec.referenceLines) {
        if (line.label.empty() || !(spec.yLog ? line.y > 0.0 : true)) continue;
        entries.push_back({hasBand(line) ? SwatchKind::DashesOverBand : SwatchKind::Dashes, line.label,
                           referenceColor(line), MarkerShape::Circle, false, t.referenceDash(line.dashIndex)});
    }
    for (const VerticalMarker& marker : spec.verticalMarkers) {
        if (marker.label.empty() || !(spec.xLog ? marker.x > 0.0 : true)) continue;
        entries.push_back({SwatchKind::Dashes, marker.label,
                           marker.colorIndex >= 0 ? paletteColor(marker.colorIndex) : kDarkGrey,
                           MarkerShape::Circle, false, t.markerDashes});
    }
    return entries;
}

void drawData(Canvas& canvas, const PlotSpec& spec, const std::vector<ResolvedSeries>& styles, const Axes& axes,
              const Typography& t) {
    const PlotStroke& st = t.stroke;
    // Bands behind everything, across the whole axes; on a log axis a lower
    // edge at or below zero runs out through the bottom.
    for (const ReferenceLine& line : spec.referenceLines) {
        if (!hasBand(line) || !onAxis(line.y, axes.yLog)) continue;
        const double upper = std::round(axes.map(axes.x0, line.y + line.halfWidth).y);
        const double lower = onAxis(line.y - line.halfWidth, axes.yLog)
                                 ? std::round(axes.map(axes.x0, line.y - line.halfWidth).y)
                                 : axes.area.bottom;
        const double top = std::max(upper, axes.area.top), bottom = std::min(lower, axes.area.bottom);
        if (top < bottom)
            canvas.fillRect({axes.area.left, top, axes.area.right, bottom},
                            withAlpha(referenceColor(line), kReferenceBandAlpha));
    }
    for (const ReferenceLine& line : spec.referenceLines) {
        if (!onAxis(line.y, axes.yLog)) continue;
        const Rgba color = referenceColor(line);
        canvas.dashedPolyline({axes.map(axes.x0, line.y), axes.map(axes.x1, line.y)}, st.lineWidth, color,
                              t.referenceDash(line.dashIndex));
    }
    for (const VerticalMarker& marker : spec.verticalMarkers) {
        if (!onAxis(marker.x, axes.xLog)) continue;
        const Rgba color = marker.colorIndex >= 0 ? paletteColor(marker.colorIndex) : kDarkGrey;
        canvas.dashedPolyline({axes.map(marker.x, axes.y1), axes.map(marker.x, axes.y0)}, st.lineWidth, color,
                              t.markerDashes);
    }
    // Clouds first so curves and markers stay readable on top of them.
    for (const ResolvedSeries& r : styles) {
        const Series& s = *r.series;
        if (s.kind != SeriesKind::Dots) continue;
        for (size_t i = 0; i < s.x.size(); ++i) {
            if (drawable(s, i, axes))
                canvas.disc(axes.map(s.x[i], s.y[i]), st.dotRadius, withAlpha(r.color, s.opacity > 0.0 ? s.opacity : 0.5));
        }
    }
    for (const ResolvedSeries& r : styles) {
        const Series& s = *r.series;
        if (s.kind != SeriesKind::MarkersWithLine && s.kind != SeriesKind::Line) continue;
        for (const auto& run : polylines(s, axes)) {
            if (s.lineStyle == LineStyle::Dashed) canvas.dashedPolyline(run, st.lineWidth, r.color, t.seriesDashes);
            else canvas.polyline(run, st.lineWidth, r.color);
        }
    }
    for (const ResolvedSeries& r : styles) {
        const Series& s = *r.series;
        if (s.kind != SeriesKind::MarkersWithLine && s.kind != SeriesKind::Markers) continue;
        for (size_t i = 0; i < s.x.size(); ++i) {
            if (!drawable(s, i, axes)) continue;
            canvas.marker(r.marker, axes.map(s.x[i], s.y[i]), st.markerRadius, s.fill == MarkerFill::Open,
                          st.markerStroke, r.color);
        }
    }
    // Error bars over the markers, caps wider than a marker: an error
    // smaller than the marker still shows as a cap sticking out each side.
    const double capHalf = st.markerRadius + 2.0;
    const double errorWidth = std::max(1.2, 0.75 * st.lineWidth);
    for (const ResolvedSeries& r : styles) {
        const Series& s = *r.series;
        if (s.yerr.empty() || s.kind == SeriesKind::Line) continue;
        for (size_t i = 0; i < s.x.size(); ++i) {
            Point low, high;
            bool lowClipped = false;
            if (!drawable(s, i, axes) || !errorBar(s, i, axes, 2.0 * capHalf, &low, &high, &lowClipped)) continue;
            canvas.line(low, high, errorWidth, r.color, Cap::Butt);
            if (!lowClipped) canvas.line({low.x - capHalf, low.y}, {low.x + capHalf, low.y}, errorWidth, r.color, Cap::Butt);
            canvas.line({high.x - capHalf, high.y}, {high.x + capHalf, high.y}, errorWidth, r.color, Cap::Butt);
        }
    }
}

void drawFrameAndTicks(Canvas& canvas, const Axes& axes, const Typography& t) {
    const Rect& a = axes.area;
    const double f = t.frame;
    canvas.fillRect({a.left - f, a.top - f, a.right + f, a.top}, kInk);
    canvas.fillRect({a.left - f, a.bottom, a.right + f, a.bottom + f}, kInk);
    canvas.fillRect({a.left - f, a.top, a.left, a.bottom}, kInk);
    canvas.fillRect({a.right, a.top, a.right + f, a.bottom}, kInk);
    // Inward ticks on all four sides, snapped to whole pixels so they stay
    // sharp; minor ticks (log axes) are a little over half as long.
    const double minorLength = std::round(0.55 * t.tickLength);
    for (size_t i = 0; i < axes.xTicks.values.size(); ++i) {
        const double x = std::round(axes.map(axes.xTicks.values[i], axes.y0).x - 0.5 * f);
        canvas.fillRect({x, a.bottom - t.tickLength, x + f, a.bottom}, kInk);
        canvas.fillRect({x, a.top, x + f, a.top + t.tickLength}, kInk);
        canvas.text(axes.xTicks.labels[i], t.tick, {x + 0.5 * f, a.bottom + f + t.pad}, HAlign::Center, VAlign::Top,
                    kInk);
    }
    for (double v : axes.xTicks.minor) {
        const double x = std::round(axes.map(v, axes.y0).x - 0.5 * f);
        canvas.fillRect({x, a.bottom - minorLength, x + f, a.bottom}, kInk);
        canvas.fillRect({x, a.top, x + f, a.top + minorLength}, kInk);
    }
    for (size_t i = 0; i < axes.yTicks.values.size(); ++i) {
        const double y = std::round(axes.map(axes.x0, axes.yTicks.values[i]).y - 0.5 * f);
        canvas.fillRect({a.left, y, a.left + t.tickLength, y + f}, kInk);
        canvas.fillRect({a.right - t.tickLength, y, a.right, y + f}, kInk);
        canvas.text(axes.yTicks.labels[i], t.tick, {a.left - f - t.pad, y + 0.5 * f}, HAlign::Right, VAlign::Middle,
                    kInk);
    }
    for (double v : axes.yTicks.minor) {
        const double y = std::round(axes.map(axes.x0, v).y - 0.5 * f);
        canvas.fillRect({a.left, y, a.left + minorLength, y + f}, kInk);
        canvas.fillRect({a.right - minorLength, y, a.right, y + f}, kInk);
    }
}

}  // namespace

Image renderPlot(Renderer& renderer, const PlotSpec& spec) {
    validate(spec);
    const Typography t = typography(spec);
    const std::vector<ResolvedSeries> styles = resolveStyles(spec);
    Canvas canvas = renderer.beginImage(spec.width, spec.height);

    // Only what can be drawn counts: on a log axis values at or below zero
    // (and the lower ends of error bars that reach them) are left out.
    Range xRange, yRange;
    const auto includeX = [&](double v) { if (onAxis(v, spec.xLog)) xRange.include(v); };
    const auto includeY = [&](double v) { if (onAxis(v, spec.yLog)) yRange.include(v); };
    for (const Series& s : spec.series) {
        for (size_t i = 0; i < s.x.size(); ++i) {
            if (!drawable(s, i, spec.xLog, spec.yLog)) continue;
            includeX(s.x[i]);
            const double e = !s.yerr.empty() && std::isfinite(s.yerr[i]) ? std::abs(s.yerr[i]) : 0.0;
            includeY(s.y[i]);  // the point itself, even where its error bar reaches zero
            includeY(s.y[i] - e);
            includeY(s.y[i] + e);
        }
    }
    for (const ReferenceLine& line : spec.referenceLines) {
        if (!onAxis(line.y, spec.yLog)) continue;
        includeY(line.y);
        if (hasBand(line)) {
            includeY(line.y - line.halfWidth);
            includeY(line.y + line.halfWidth);
        }
    }
    for (const VerticalMarker& marker : spec.verticalMarkers) includeX(marker.x);
    const auto xLimits = spec.xLog ? logAxisLimits(xRange, spec.xMin, spec.xMax) : axisLimits(xRange, spec.xMin, spec.xMax);
    const auto yLimits = spec.yLog ? logAxisLimits(yRange, spec.yMin, spec.yMax) : axisLimits(yRange, spec.yMin, spec.yMax);
    // One given limit can land beyond all the data on the other side.
    for (const auto& [limits, axis] : {std::pair{xLimits, "x"}, std::pair{yLimits, "y"}}) {
        if (!(limits.first < limits.second) || !std::isfinite(limits.first) || !std::isfinite(limits.second)) {
            throw RenderError(std::string("plot: the ") + axis + " axis limits leave an empty range");
        }
    }

    PlotLegend legend(canvas, legendEntries(spec, styles, t), t.legend, t.stroke);
    Axes axes = layoutAxes(canvas, spec, t, xLimits, yLimits, 0.0);
    Point legendAt{};
    if (!legend.empty()) {
        int covered = 0;
        legendAt = legend.bestPlacement(axes.area, occupiedPixels(spec, axes), &covered);
        // No free corner, or taller than the axes: move the legend beside
        // them rather than over data, in columns if it is taller than the
        // image below the axes' top (the axes keep at least 40% of the width).
        if (covered > 0 || legend.height() > axes.area.bottom - axes.area.top) {
            legend.wrapWithin(canvas, 0.6 * spec.width, spec.height - axes.area.top - t.margin);
            axes = layoutAxes(canvas, spec, t, xLimits, yLimits, legend.width() + t.margin);
            legendAt = {axes.area.right + t.frame + t.margin, axes.area.top};
        }
    }

    canvas.setClip(axes.area);
    drawData(canvas, spec, styles, axes, t);
    canvas.clearClip();
    drawFrameAndTicks(canvas, axes, t);

    // The title and the x label are centred over the axes, but moved in
    // where the axes are narrower than the text (a wide legend), so that
    // neither runs off the image.
    const double middleX = 0.5 * (axes.area.left + axes.area.right);
    auto centreWithin = [&](const std::string& text, int size) {
        const double half = 0.5 * canvas.measure(text, size).width;
        const double lo = t.margin + half, hi = spec.width - t.margin - half;
        return lo > hi ? 0.5 * spec.width : std::clamp(middleX, lo, hi);
    };
    if (!spec.title.empty())
        canvas.text(spec.title, t.title, {centreWithin(spec.title, t.title), t.margin}, HAlign::Center, VAlign::Top,
                    kInk);
    if (!spec.xLabel.empty()) {
        canvas.text(spec.xLabel, t.label, {centreWithin(spec.xLabel, t.label), spec.height - t.margin}, HAlign::Center,
                    VAlign::Bottom, kInk);
    }
    if (!spec.yLabel.empty()) {
        canvas.text(spec.yLabel, t.label, {t.margin, 0.5 * (axes.area.top + axes.area.bottom)}, HAlign::Center,
                    VAlign::Top, kInk, TextDirection::Up);
    }
    if (!legend.empty()) legend.draw(canvas, legendAt);
    return canvas.finish();
}

}  // namespace hopperlab::render
