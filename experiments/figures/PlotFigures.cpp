#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

#include "results/Analysis.h"
#include "experiment/ExperimentLoader.h"
#include "figures/Figures.h"
#include "figures/OptimumPlot.h"
#include "figures/PlotWriter.h"
#include "figures/ReferenceFlowrates.h"
#include "figures/VelocityDensityPlot.h"
#include "results/Fits.h"
#include "experiment/SceneParameters.h"
#include "results/Statistics.h"

namespace hopperlab {

namespace fs = std::filesystem;
using render::PlotSpec;
using render::ReferenceLine;
using render::Series;
using render::SeriesKind;

namespace {

constexpr int kBlack = render::kBlackColor;  // fits, time averages, a lone reference

bool hasObstacleAxis(const Experiment& e) {
    for (const std::string& p : e.sweptParameters())
        if (p.rfind("obstacle.", 0) == 0) return true;
    return false;
}

std::set<std::string> obstacleParameters(const Experiment& e) {
    std::set<std::string> parameters;
    for (const std::string& p : e.sweptParameters())
        if (p.rfind("obstacle.", 0) == 0) parameters.insert(p);
    return parameters;
}

struct Quantity {
    std::string name;  // legend and axis
    std::function<MeanError(int point)> at;
};

// The significant local flowrate peaks along x (LocalPeaks.h), as large
// open black markers over the curves, one legend entry for all; nothing
// when there are none, so plots without peaks are drawn as before.
void addSignificantPeaks(PlotSpec& spec, const ResultsAnalysis& analysis, const std::string& x) {
    render::Series peaks;
    peaks.kind = SeriesKind::Markers;
    peaks.fill = render::MarkerFill::Open;
    peaks.colorIndex = kBlack;
    peaks.markerIndex = 3;  // diamond
    for (const OptimumSummary& o : analysis.optima) {
        if (o.parameter != x) continue;
        for (const LocalPeak& lp : o.localPeaks)
            if (lp.significant()) {
                peaks.x.push_back(lp.x);
                peaks.y.push_back(lp.value);
            }
    }
    if (peaks.x.empty()) return;
    peaks.label = "local peak (prominence > 2 errors)";
    spec.series.push_back(peaks);
}

// A/d is the nominal aperture (to the walls' core lines); with thick walls
// the label says so and gives the clear aperture's offset, which is the
// same at every point of one wall thickness.
std::string apertureAxisLabel(const Experiment& e) {
    std::set<double> thickness;
    for (int k = 0; k < e.pointCount(); ++k) {
        const SceneDef s = e.sceneAt(k);
        if (s.hopper.wallThickness > 0.0) thickness.insert(s.hopper.wallThickness / s.particles.diameter);
    }
    if (thickness.empty()) return "aperture A/d";
    char label[160];
    if (thickness.size() == 1)
        std::snprintf(label, sizeof label, "nominal aperture A/d, to the walls' core lines (clear: A/d − %.3g)",
                      *thickness.begin());
    else
        std::snprintf(label, sizeof label, "nominal aperture A/d, to the walls' core lines (clear: A/d − r_w/d)");
    return label;
}

// One curve per group of `quantity` against x (an axis value or A/d); the
// points of a group that have no obstacle give a dashed reference line.
void addCurves(PlotSpec& spec, const StoredResults& r, const std::vector<PointGroup>& groups,
               const std::function<double(int)>& xOf, const Quantity& q, SeriesKind kind,
               render::MarkerFill fill, int colorOffset, const std::string& suffix,
               bool referenceLines = true) {
    const Experiment& e = r.experiment;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        Series s;
        s.kind = kind;
        s.fill = fill;
        s.colorIndex = render::curveColor(int(g) + colorOffset);
        s.markerIndex = (int(g) + colorOffset) % render::kMarkerCount;
        s.label = groups[g].label.empty() ? q.name : groups[g].label;
        if (!suffix.empty()) s.label += suffix;
        std::vector<std::tuple<double, double, double>> xy;
        for (int point : groups[g].points) {
            const MeanError m = q.at(point);
            const double x = xOf(point);
            if (!e.sceneAt(point).hopper.obstacle && hasObstacleAxis(e) && !std::isfinite(x)) {
                // Dashed, with its standard error as a band, as the curves carry theirs as bars.
                if (referenceLines && std::isfinite(m.mean))
                    spec.referenceLines.push_back(
                        {m.mean, "no obstacle" + (groups[g].reference.empty() ? "" : ", " + groups[g].reference) + suffix,
                         s.colorIndex, 0, std::isfinite(m.stderror) ? m.stderror : 0.0});
                continue;
            }
            if (std::isfinite(x) && std::isfinite(m.mean)) xy.emplace_back(x, m.mean, m.stderror);
        }
        std::sort(xy.begin(), xy.end());
        for (const auto& [x, y, err] : xy) {
            s.x.push_back(x);
            s.y.push_back(y);
            s.yerr.push_back(std::isfinite(err) ? err : 0.0);
        }
        if (!s.x.empty()) spec.series.push_back(std::move(s));
    }
}

// The analysis's zone fit of each series (one per group that has points,
// in order), drawn as a solid line in the curve's colour (dashes are the
// no-obstacle lines'), with its breakpoints as dash-dotted vertical markers
// for the first group. Zones: the study's three.
void addZoneFits(PlotSpec& spec, const std::vector<ZoneFit>& fits, const std::string& unit) {
    const std::size_t count = spec.series.size();
    if (fits.size() != count) return;  // not the analysis of these curves
    for (std::size_t k = 0; k < count; ++k) {
        const Series s = spec.series[k];  // a copy: push_back below may move the series
        const PiecewiseLinearFit& fit = fits[k].fit;
        if (!fit.ok) continue;
        Series line;
        line.kind = SeriesKind::Line;
        line.colorIndex = s.colorIndex;
        char label[128];
        std::snprintf(label, sizeof label, "zone fit, breaks at %.2f and %.2f %s", fit.breakpoints[0],
                      fit.breakpoints[1], unit.c_str());
        line.label = count == 1 ? label : k == 0 ? "zone fits (solid lines)" : "";
        const double lo = s.x.front(), hi = s.x.back();
        for (int i = 0; i <= 200; ++i) {
            line.x.push_back(lo + (hi - lo) * i / 200.0);
            line.y.push_back(fit.at(line.x.back()));
        }
        spec.series.push_back(std::move(line));
        if (k == 0)
            for (std::size_t b = 0; b < fit.breakpoints.size(); ++b)
                spec.verticalMarkers.push_back(
                    {fit.breakpoints[b], b == 0 && count > 1 ? "breakpoints of " + s.label : "", s.colorIndex});
    }
}


}  // namespace

std::string plotCaption(const Experiment& e, const std::string& name) {
    for (const PlotOutputs& p : e.outputs.plots) {
        const std::vector<std::string> files = plotFiles(p);
        const auto at = std::find(files.begin(), files.end(), name);
        if (at == files.end()) continue;
        const std::size_t part = std::size_t(at - files.begin());
        const std::string x = p.x.empty() ? "" : axisLabelFor(p.x);
        const std::string curves = "one curve per value of the other swept parameters";
        switch (p.type) {
            case PlotType::FlowrateVsParameter:
                return "Flowrate Q (mean and standard error over samples) against " + x + ", " + curves +
                       "; dashed lines: the flowrate without obstacle.";
            case PlotType::FlowrateVsAperture:
                return "Flowrate Q against the normalised aperture A/d, " + curves + "; dashed lines: without obstacle.";
            case PlotType::BandVsParameter:
                if (part == 0)
                    return "Time-averaged downward velocity V in the neck band against " + x +
                           ", with continuous three-zone linear fits (fitted breakpoints dash-dotted).";
                if (part == 1)
                    return "Time-averaged density rho in the neck band against " + x + ", with three-zone fits.";
                return "Counted flowrate Q beside the hydrodynamic J = rho V W against " + x + ".";
            case PlotType::VelocityDensity:
                return "V against rho in the neck band: one dot per second of a sample (windowed averages of the "
                       "band snapshots), each scene's time average as a marker, and, with 4 scenes or more, the "
                       "bilinear fit through the time averages and its breakpoint, the critical density.";
            case PlotType::OptimumVsParameter:
                if (part == 0)
                    return "Best flowrate over D (H held) and over H (D held), and the flowrate without obstacle, "
                           "against " + x + ". Best: the peak of a parabola through the best mean and its "
                           "neighbours, errors from bootstrap resamples of the samples; open markers: the best "
                           "mean at an end of the scanned range.";
                if (part == 1) return "Where the best flowrate lies, the optimal D and H, against " + x + " (bootstrap errors).";
                return "The normalised aperture A/d at the optimal D and H against " + x + ".";
        }
    }
    return "";
}

std::vector<std::string> writePlots(const StoredResults& r, const std::string& outDir) {
    return writePlots(r, analyzeResults(r), outDir);
}

std::vector<std::string> writePlots(const StoredResults& r, const ResultsAnalysis& analysis, const std::string& outDir) {
    const Experiment& e = r.experiment;
    PlotWriter out(outDir, noValidSampleNote(r));
    const Quantity flowrate{"flowrate Q", [&](int k) {
                                return MeanError{r.flowrateMean[k], r.flowrateStderr[k], 1};
                            }};
    const Quantity velocity{"band velocity V", [&](int k) { return bandAverage(r, r.bandVelocity, k); }};
    const Quantity density{"band density ρ", [&](int k) { return bandAverage(r, r.bandDensity, k); }};
    const Quantity hydrodynamic{"J = ρVW", [&](int k) {
                                    return MeanError{r.hydrodynamicFlowrate[k], NAN, 1};
                                }};
    for (const PlotOutputs& p : e.outputs.plots) {
        const std::string file = p.file.empty() ? defaultPlotName(p) : p.file;
        auto sweptX = [&](int point) {
            const SweepValue v = e.parameterValue(point, p.x);
            return v ? *v : NAN;
        };
        switch (p.type) {
            case PlotType::FlowrateVsParameter: {
                PlotSpec spec = plotSpecOf(p);
                spec.title = "Flowrate against " + lowerFirst(axisLabelFor(p.x).substr(0, axisLabelFor(p.x).find(" (")));
                spec.xLabel = axisLabelFor(p.x);
                spec.yLabel = "flowrate Q (s⁻¹)";
                addCurves(spec, r, groupPoints(e, {p.x}, p.x), sweptX, flowrate, SeriesKind::MarkersWithLine,
                          render::MarkerFill::Filled, 0, "");
                addSignificantPeaks(spec, analysis, p.x);
                addReferenceFlowrates(spec, p.references);
                tickSweptValues(spec);
                out.save(spec, file);
                break;
            }
            case PlotType::FlowrateVsAperture: {
                PlotSpec spec = plotSpecOf(p);
                spec.title = "Flowrate against the normalised aperture";
                spec.xLabel = apertureAxisLabel(e);
                spec.yLabel = "flowrate Q (s⁻¹)";
                std::set<std::string> excluded = obstacleParameters(e);
                if (!p.curves.empty())
                    for (const std::string& parameter : e.sweptParameters())
                        if (parameter != p.curves) excluded.insert(parameter);
                auto apertureX = [&](int point) {
                    return e.sceneAt(point).hopper.obstacle ? r.apertureOverD[point] : NAN;
                };
                addCurves(spec, r, groupPoints(e, excluded), apertureX, flowrate, SeriesKind::MarkersWithLine,
                          render::MarkerFill::Filled, 0, "");
                addReferenceFlowrates(spec, p.references);
                out.save(spec, file);
                break;
            }
            case PlotType::BandVsParameter: {
                const std::vector<PointGroup> groups = groupPoints(e, {p.x}, p.x);
                const ZoneAnalysis* zones = analysis.zonesAgainst(p.x);
                const std::string xLabel = axisLabelFor(p.x);
                // One band quantity against x, with its three-zone fits.
                auto bandPlot = [&](const char* title, const char* yLabel, const Quantity& quantity,
                                    const std::vector<ZoneFit>* fits, const char* suffix) {
                    PlotSpec spec = plotSpecOf(p);
                    spec.title = title;
                    spec.xLabel = xLabel;
                    spec.yLabel = yLabel;
                    addCurves(spec, r, groups, sweptX, quantity, SeriesKind::Markers, render::MarkerFill::Filled, 0,
                              "");
                    if (fits) addZoneFits(spec, *fits, parameterUnit(p.x));
                    tickSweptValues(spec);
                    out.save(spec, plotFileWithSuffix(file, suffix));
                };
                bandPlot("Mean velocity in the neck band", "band velocity V (m/s, downward)", velocity,
                         zones ? &zones->velocity : nullptr, "_velocity");
                bandPlot("Density in the neck band", "band density ρ (m⁻²)", density,
                         zones ? &zones->density : nullptr, "_density");
                PlotSpec q = plotSpecOf(p);
                q.title = "Counted flowrate Q and hydrodynamic J = ρVW";
                q.xLabel = xLabel;
                q.yLabel = "flowrate (s⁻¹)";
                addCurves(q, r, groups, sweptX, flowrate, SeriesKind::MarkersWithLine, render::MarkerFill::Filled, 0,
                          groups.size() > 1 ? " (Q)" : "");
                if (groups.size() == 1 && !q.series.empty()) q.series.back().label = "counted Q";
                const std::size_t before = q.series.size();
                addCurves(q, r, groups, sweptX, hydrodynamic, SeriesKind::Markers, render::MarkerFill::Open,
                          groups.size() > 1 ? 0 : 1, groups.size() > 1 ? " (J)" : "", false);
                if (groups.size() == 1 && q.series.size() > before) q.series.back().label = "J = ρVW";
                tickSweptValues(q);
                out.save(q, plotFileWithSuffix(file, "_flowrate"));
                break;
            }
            case PlotType::VelocityDensity:
                drawVelocityDensity(p, r, analysis, file, out);
                break;
            case PlotType::OptimumVsParameter:
                drawOptimum(p, analysis, file, out);
                break;
        }
    }
    return out.written();
}

}  // namespace hopperlab
