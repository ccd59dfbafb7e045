#include "figures/AngleFigures.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "figures/ReferenceFlowrates.h"
#include "results/NumberText.h"
#include "results/VerdictFactorial.h"

namespace hopperlab {

using render::PlotSpec;
using render::Series;
using render::SeriesKind;

std::vector<AngleReading> angleReadings(const std::vector<AnglePart>& parts) {
    std::vector<AngleReading> readings;
    for (const AnglePart& p : parts) {
        if (readings.empty() || readings.back().slug != p.slug) readings.push_back({p.slug, "", {}});
        readings.back().parts.push_back(&p);
    }
    for (AngleReading& r : readings) {
        const std::vector<double>& values = r.parts.front()->cell.values;
        for (std::size_t f = 0; f < values.size(); ++f) {
            const bool differs = std::any_of(readings.begin(), readings.end(), [&](const AngleReading& other) {
                return !sameFactorValue(other.parts.front()->cell.values[f], values[f]);
            });
            if (differs) r.name += (r.name.empty() ? "" : ", ") + factorSetting(int(f), values[f]);
        }
    }
    return readings;
}

namespace {

// ", μ = 0.3" after a curve's label; nothing for a reading alone.
std::string suffix(const AngleReading& r) { return r.name.empty() ? "" : ", " + r.name; }

Series curve(SeriesKind kind, int index, const std::string& label) {
    Series s;
    s.kind = kind;
    s.colorIndex = render::curveColor(index);
    s.markerIndex = index % render::kMarkerCount;
    s.label = label;
    return s;
}

// A no-obstacle line's band: its standard error (none where unknown).
double bandOf(const MeanError& m) { return std::isfinite(m.stderror) && m.stderror > 0.0 ? m.stderror : 0.0; }

void add(Series& s, double x, const MeanError& m) {
    s.x.push_back(x);
    s.y.push_back(m.mean);
    s.yerr.push_back(std::isfinite(m.stderror) ? m.stderror : 0.0);
}

// A/d falls as D grows and rises with H: each scan drawn in the order of A/d.
Series inOrderOfX(Series s) {
    std::vector<std::size_t> order(s.x.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
    Series sorted = s;
    for (std::size_t k = 0; k < order.size(); ++k) {
        sorted.x[k] = s.x[order[k]];
        sorted.y[k] = s.y[order[k]];
        sorted.yerr[k] = s.yerr[order[k]];
    }
    return sorted;
}

// Two degrees beyond the angles drawn, so a marker at an end stays clear of
// the axes, and ticked at the measured angles only: a study of a few angles
// shows where it has data rather than a scale that suggests more.
void angleAxis(PlotSpec& spec, const std::vector<AngleReading>& readings) {
    std::set<double> angles;
    for (const AngleReading& r : readings)
        for (const AnglePart* p : r.parts) angles.insert(p->angle);
    spec.xMin = *angles.begin() - 2.0;
    spec.xMax = *angles.rbegin() + 2.0;
    for (double angle : angles) spec.xTicks.push_back({angle, plainNumber(angle)});
}

PlotSpec figure(const std::string& title, const std::string& xLabel, const std::string& yLabel) {
    PlotSpec spec;
    spec.width = 1200;
    spec.height = 800;
    spec.title = title;
    spec.xLabel = xLabel;
    spec.yLabel = yLabel;
    return spec;
}

// The published values at `angle` (the `optimum` references whose x is the
// angle), as lines across a scan's figure.
std::vector<ReferenceFlowrate> publishedAt(const ReferenceSet& refs, double angle) {
    std::vector<ReferenceFlowrate> lines;
    for (ReferenceFlowrate r : refs.optimum)
        if (r.x && *r.x == angle) r.x.reset(), lines.push_back(r);
    return lines;
}

}  // namespace

void drawOptimumVsAngle(PlotWriter& plots, const std::vector<AngleReading>& readings, const ReferenceSet& refs,
                        const std::string& name) {
    PlotSpec spec = figure("Best flowrate against the hopper angle (fresh seeds)", "hopper angle θ (°)",
                           "flowrate Q (s⁻¹)");
    int index = 0;
    for (const AngleReading& r : readings) {
        const AnglePart& first = *r.parts.front();
        Series d = curve(SeriesKind::MarkersWithLine, index++,
                         "best Q over D (H = " + plainNumber(first.heldH) + " m)" + suffix(r));
        Series h = curve(SeriesKind::MarkersWithLine, index++,
                         "best Q over H (D = " + plainNumber(first.heldD) + " m)" + suffix(r));
        Series open = curve(SeriesKind::MarkersWithLine, index++, "no obstacle" + suffix(r));
        open.lineStyle = render::LineStyle::Dashed;
        open.fill = render::MarkerFill::Open;
        for (const AnglePart* p : r.parts) {
            add(d, p->angle, p->cell.bestDFresh);
            add(h, p->angle, p->cell.bestHFresh);
            add(open, p->angle, p->cell.openFresh);
        }
        spec.series.push_back(d);
        spec.series.push_back(h);
        spec.series.push_back(open);
    }
    addReferenceFlowrates(spec, refs.optimum);
    angleAxis(spec, readings);
    plots.save(spec, name);
}

void drawGainVsAngle(PlotWriter& plots, const std::vector<AngleReading>& readings, const ReferenceSet& refs,
                     const std::string& name) {
    PlotSpec spec = figure("Gain of the best obstacle over the open hopper against the hopper angle",
                           "hopper angle θ (°)", "gain G = Q(best) - Q(no obstacle) (s⁻¹)");
    int index = 0;
    for (const AngleReading& r : readings) {
        Series d = curve(SeriesKind::MarkersWithLine, index++, "G_D, over D" + suffix(r));
        Series h = curve(SeriesKind::MarkersWithLine, index++, "G_H, over H" + suffix(r));
        for (const AnglePart* p : r.parts) {
            add(d, p->angle, {p->cell.gainD, p->cell.gainDError, 0});
            add(h, p->angle, {p->cell.gainH, p->cell.gainHError, 0});
        }
        spec.series.push_back(d);
        spec.series.push_back(h);
    }
    spec.referenceLines.push_back({0.0, "no gain", -1});
    addReferenceFlowrates(spec, refs.gain);
    angleAxis(spec, readings);
    plots.save(spec, name);
}

void drawFlowrateVsAperture(PlotWriter& plots, const AngleReading& r, const ReferenceSet& refs, const std::string& name) {
    PlotSpec spec = figure(
        "Flowrate against the normalised aperture" + (r.name.empty() ? std::string() : " (" + r.name + ")"),
        "nominal aperture A/d (filled: D scan at H = " + plainNumber(r.parts.front()->heldH) + " m; open: H scan at D = " +
            plainNumber(r.parts.front()->heldD) + " m; dashed: no obstacle)",
        "flowrate Q (s⁻¹)");
    int index = 0;
    for (const AnglePart* p : r.parts) {
        Series d = curve(SeriesKind::MarkersWithLine, index, "θ = " + plainNumber(p->angle) + "°");
        Series h = curve(SeriesKind::MarkersWithLine, index, "");
        h.fill = render::MarkerFill::Open;
        ++index;
        // The open hopper of each angle, dashed in its colour with its error
        // as a band (out of the legend: the axis label says what dashes are).
        spec.referenceLines.push_back({p->cell.openFresh.mean, "", d.colorIndex, 0, bandOf(p->cell.openFresh)});
        for (const ScanPoint& s : p->diameterScan) add(d, s.apertureOverD, {s.flowrate, s.error, 0});
        for (const ScanPoint& s : p->heightScan) add(h, s.apertureOverD, {s.flowrate, s.error, 0});
        spec.series.push_back(inOrderOfX(d));
        spec.series.push_back(inOrderOfX(h));
    }
    addReferenceFlowrates(spec, refs.aperture);
    // From zero: the jammed scans at the smallest apertures read against
    // no flow, and the legend finds room under the curves.
    spec.yMin = 0.0;
    plots.save(spec, name);
}

bool drawScansAtAngle(PlotWriter& plots, const std::vector<AngleReading>& readings, double angle, bool overDiameter,
                      const ReferenceSet& refs, const std::string& name) {
    const std::string axis = overDiameter ? "obstacle diameter D" : "obstacle height H";
    const AnglePart& any = *readings.front().parts.front();  // the scans hold H (or D) at one value
    PlotSpec spec = figure("Flowrate against " + axis + " at θ = " + plainNumber(angle) + "° (dashed: no obstacle)",
                           axis + " (m), at " +
                               (overDiameter ? "H = " + plainNumber(any.heldH) : "D = " + plainNumber(any.heldD)) + " m",
                           "flowrate Q (s⁻¹)");
    int index = 0;
    for (const AngleReading& r : readings) {
        const auto at = std::find_if(r.parts.begin(), r.parts.end(), [&](const AnglePart* p) { return p->angle == angle; });
        if (at == r.parts.end()) {
            ++index;  // a reading keeps its colour from figure to figure
            continue;
        }
        const AnglePart& p = **at;
        Series s = curve(SeriesKind::MarkersWithLine, index++, r.name.empty() ? "flowrate Q" : r.name);
        // A reading whose scan holds H (or D) elsewhere than the axis says names it.
        const double held = overDiameter ? p.heldH : p.heldD;
        if (held != (overDiameter ? any.heldH : any.heldD))
            s.label += std::string(overDiameter ? ", H = " : ", D = ") + plainNumber(held) + " m";
        for (const ScanPoint& point : overDiameter ? p.diameterScan : p.heightScan)
            add(s, point.value, {point.flowrate, point.error, 0});
        spec.referenceLines.push_back({p.cell.openFresh.mean, "", s.colorIndex, 0, bandOf(p.cell.openFresh)});
        spec.series.push_back(s);
    }
    if (spec.series.empty()) return false;
    addReferenceFlowrates(spec, publishedAt(refs, angle));
    plots.save(spec, name);
    return true;
}

}  // namespace hopperlab
