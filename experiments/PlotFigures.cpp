#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

#include "ExperimentLoader.h"
#include "Fits.h"
#include "RunReport.h"
#include "Figures.h"
#include "SceneParameters.h"
#include "Statistics.h"

namespace hopperlab {

namespace fs = std::filesystem;
using render::PlotSpec;
using render::ReferenceLine;
using render::Series;
using render::SeriesKind;

namespace {

constexpr int kBlack = 6;  // palette index of black: time averages

// Points that share the values of every axis not in `excluded`; each group
// becomes one curve, labelled by those values.
struct Group {
    std::string label;
    std::vector<int> points;
};

std::vector<Group> groupPoints(const Experiment& e, const std::set<std::string>& excluded) {
    std::vector<Group> groups;
    std::map<std::string, std::size_t> index;
    for (int k = 0; k < e.pointCount(); ++k) {
        const std::vector<SweepValue> values = e.pointValues(k);
        std::string label;
        for (std::size_t a = 0; a < e.sweep.size(); ++a) {
            if (excluded.count(e.sweep[a].parameter)) continue;
            label += (label.empty() ? "" : ", ") + captionFor(e.sweep[a].parameter, values[a]);
        }
        auto [it, added] = index.emplace(label, groups.size());
        if (added) groups.push_back({label, {}});
        groups[it->second].points.push_back(k);
    }
    return groups;
}

std::set<std::string> obstacleAxes(const Experiment& e) {
    std::set<std::string> axes;
    for (const SweepAxis& a : e.sweep)
        if (a.parameter.rfind("obstacle.", 0) == 0) axes.insert(a.parameter);
    return axes;
}

int axisOf(const Experiment& e, const std::string& parameter) {
    for (std::size_t a = 0; a < e.sweep.size(); ++a)
        if (e.sweep[a].parameter == parameter) return int(a);
    return -1;
}

// Mean and standard error over samples of each sample's time average of a
// band quantity ([P, S, K] data).
MeanError bandAverage(const StoredResults& r, const std::vector<double>& data, int point) {
    std::vector<double> perSample;
    for (int s = 0; s < r.samples; ++s) {
        double sum = 0.0;
        int n = 0;
        for (int k = 0; k < r.snapshots; ++k) {
            const double v = data[(std::size_t(point) * r.samples + s) * r.snapshots + k];
            if (std::isfinite(v)) sum += v, ++n;
        }
        perSample.push_back(n ? sum / n : NAN);
    }
    return meanAndError(perSample);
}

struct Quantity {
    std::string name;  // legend and axis
    std::function<MeanError(int point)> at;
};

// One curve per group of `quantity` against x (an axis value or A/d); the
// points of a group that have no obstacle give a dashed reference line.
void addCurves(PlotSpec& spec, const StoredResults& r, const std::vector<Group>& groups,
               const std::function<double(int)>& xOf, const Quantity& q, SeriesKind kind,
               render::MarkerFill fill, int colorOffset, const std::string& suffix,
               bool referenceLines = true) {
    const Experiment& e = r.experiment;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        Series s;
        s.kind = kind;
        s.fill = fill;
        s.colorIndex = int(g + colorOffset) % 6;
        s.label = groups[g].label.empty() ? q.name : groups[g].label;
        if (!suffix.empty()) s.label += suffix;
        std::vector<std::tuple<double, double, double>> xy;
        for (int point : groups[g].points) {
            const MeanError m = q.at(point);
            const double x = xOf(point);
            if (!e.sceneAt(point).hopper.obstacle && obstacleAxes(e).size() > 0 && !std::isfinite(x)) {
                if (referenceLines && std::isfinite(m.mean))
                    spec.referenceLines.push_back(
                        {m.mean, "no obstacle" + (groups[g].label.empty() ? "" : ", " + groups[g].label) + suffix,
                         s.colorIndex});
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

// A fitted continuous piecewise-linear curve through each group's series
// (weights 1/stderr^2), drawn as a line, with its breakpoints as vertical
// markers for the first group. Zones: the study's three.
constexpr int kBandBreakpoints = 2;

void addZoneFits(PlotSpec& spec, const std::string& unit) {
    const std::size_t count = spec.series.size();
    for (std::size_t k = 0; k < count; ++k) {
        const Series s = spec.series[k];  // a copy: push_back below may move the series
        std::vector<double> w;
        for (double e : s.yerr) w.push_back(e > 0 ? 1.0 / (e * e) : 1.0);
        const PiecewiseLinearFit fit = fitPiecewiseLinear(s.x, s.y, w, kBandBreakpoints);
        if (!fit.ok) continue;
        Series line;
        line.kind = SeriesKind::Line;
        line.colorIndex = s.colorIndex;
        line.lineStyle = render::LineStyle::Dashed;
        char label[128];
        std::snprintf(label, sizeof label, "zone fit, breaks at %.2f and %.2f %s", fit.breakpoints[0],
                      fit.breakpoints[1], unit.c_str());
        line.label = count == 1 ? label : "";
        const double lo = s.x.front(), hi = s.x.back();
        for (int i = 0; i <= 200; ++i) {
            line.x.push_back(lo + (hi - lo) * i / 200.0);
            line.y.push_back(fit.at(line.x.back()));
        }
        spec.series.push_back(std::move(line));
        if (k == 0)
            for (double b : fit.breakpoints) spec.verticalMarkers.push_back({b, "", s.colorIndex});
    }
}

std::string defaultName(const PlotOutputs& p) {
    std::string x = p.x;
    std::replace(x.begin(), x.end(), '.', '_');
    switch (p.type) {
        case PlotType::FlowrateVsParameter: return "flowrate_vs_" + x + ".png";
        case PlotType::FlowrateVsAperture: return "flowrate_vs_aperture.png";
        case PlotType::BandVsParameter: return "band_vs_" + x + ".png";
        case PlotType::VelocityDensity: return "velocity_density.png";
    }
    return "plot.png";
}

// "band.png" + "_velocity" -> "band_velocity.png"
std::string withSuffix(const std::string& file, const std::string& suffix) {
    return file.substr(0, file.size() - 4) + suffix + ".png";
}

void save(const PlotSpec& spec, const std::string& outDir, const std::string& name,
          std::vector<std::string>& written) {
    render::Image image;
    std::string error;
    const render::Api& api = renderer();
    if (!api.plot(spec, &image, &error)) throw std::runtime_error(name + ": " + error);
    if (!api.writePng((fs::path(outDir) / name).string(), image, &error)) throw std::runtime_error(error);
    written.push_back(name);
}

PlotSpec specOf(const PlotOutputs& p) {
    PlotSpec spec;
    spec.width = p.size.width;
    spec.height = p.size.height;
    return spec;
}

std::string unitOf(const std::string& parameter) {
    const SceneParameter* p = findSceneParameter(parameter);
    if (!p) return "";
    return std::string(p->unit) == "deg" ? "°" : p->unit;
}

std::string lowerFirst(std::string s) {
    if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = char(s[0] - 'A' + 'a');
    return s;
}

}  // namespace

std::vector<std::string> writePlots(const StoredResults& r, const std::string& outDir) {
    const Experiment& e = r.experiment;
    std::vector<std::string> written;
    const Quantity flowrate{"flowrate Q", [&](int k) {
                                return MeanError{r.flowrateMean[k], r.flowrateStderr[k], 1};
                            }};
    const Quantity velocity{"band velocity V", [&](int k) { return bandAverage(r, r.bandVelocity, k); }};
    const Quantity density{"band density ρ", [&](int k) { return bandAverage(r, r.bandDensity, k); }};
    const Quantity hydrodynamic{"J = ρVW", [&](int k) {
                                    return MeanError{r.hydrodynamicFlowrate[k], NAN, 1};
                                }};
    for (const PlotOutputs& p : e.outputs.plots) {
        const std::string file = p.file.empty() ? defaultName(p) : p.file;
        const int xAxis = axisOf(e, p.x);
        auto sweptX = [&](int point) {
            const SweepValue v = e.pointValues(point)[xAxis];
            return v ? *v : NAN;
        };
        switch (p.type) {
            case PlotType::FlowrateVsParameter: {
                PlotSpec spec = specOf(p);
                spec.title = "Flowrate against " + lowerFirst(axisLabelFor(p.x).substr(0, axisLabelFor(p.x).find(" (")));
                spec.xLabel = axisLabelFor(p.x);
                spec.yLabel = "flowrate Q (s⁻¹)";
                addCurves(spec, r, groupPoints(e, {p.x}), sweptX, flowrate, SeriesKind::MarkersWithLine,
                          render::MarkerFill::Filled, 0, "");
                save(spec, outDir, file, written);
                break;
            }
            case PlotType::FlowrateVsAperture: {
                PlotSpec spec = specOf(p);
                spec.title = "Flowrate against the normalised aperture";
                spec.xLabel = "aperture A/d";
                spec.yLabel = "flowrate Q (s⁻¹)";
                std::set<std::string> excluded = obstacleAxes(e);
                if (!p.curves.empty())
                    for (const SweepAxis& a : e.sweep)
                        if (a.parameter != p.curves) excluded.insert(a.parameter);
                auto apertureX = [&](int point) {
                    return e.sceneAt(point).hopper.obstacle ? r.apertureOverD[point] : NAN;
                };
                addCurves(spec, r, groupPoints(e, excluded), apertureX, flowrate, SeriesKind::MarkersWithLine,
                          render::MarkerFill::Filled, 0, "");
                save(spec, outDir, file, written);
                break;
            }
            case PlotType::BandVsParameter: {
                const std::vector<Group> groups = groupPoints(e, {p.x});
                const std::string xLabel = axisLabelFor(p.x);
                PlotSpec v = specOf(p);
                v.title = "Mean velocity in the neck band";
                v.xLabel = xLabel;
                v.yLabel = "band velocity V (m/s, downward)";
                addCurves(v, r, groups, sweptX, velocity, SeriesKind::Markers, render::MarkerFill::Filled, 0, "");
                addZoneFits(v, unitOf(p.x));
                save(v, outDir, withSuffix(file, "_velocity"), written);
                PlotSpec rho = specOf(p);
                rho.title = "Density in the neck band";
                rho.xLabel = xLabel;
                rho.yLabel = "band density ρ (m⁻²)";
                addCurves(rho, r, groups, sweptX, density, SeriesKind::Markers, render::MarkerFill::Filled, 0, "");
                addZoneFits(rho, unitOf(p.x));
                save(rho, outDir, withSuffix(file, "_density"), written);
                PlotSpec q = specOf(p);
                q.title = "Counted flowrate Q and hydrodynamic J = ρVW";
                q.xLabel = xLabel;
                q.yLabel = "flowrate (s⁻¹)";
                addCurves(q, r, groups, sweptX, flowrate, SeriesKind::MarkersWithLine, render::MarkerFill::Filled, 0,
                          groups.size() > 1 ? " (Q)" : "");
                if (groups.size() == 1) q.series.back().label = "counted Q";
                const std::size_t before = q.series.size();
                addCurves(q, r, groups, sweptX, hydrodynamic, SeriesKind::Markers, render::MarkerFill::Open,
                          groups.size() > 1 ? 0 : 1, groups.size() > 1 ? " (J)" : "", false);
                if (groups.size() == 1 && q.series.size() > before) q.series.back().label = "J = ρVW";
                save(q, outDir, withSuffix(file, "_flowrate"), written);
                break;
            }
            case PlotType::VelocityDensity: {
                PlotSpec spec = specOf(p);
                spec.title = "Velocity against density in the neck band";
                spec.xLabel = "band density ρ (m⁻²)";
                spec.yLabel = "band velocity V (m/s, downward)";
                const bool colourByPoint = r.points <= 6;
                Series averages;
                averages.kind = SeriesKind::Markers;
                averages.fill = render::MarkerFill::Open;
                averages.colorIndex = kBlack;
                averages.markerIndex = 0;
                averages.label = "time averages";
                Series all;
                all.kind = SeriesKind::Dots;
                all.colorIndex = 0;
                all.label = "snapshots";
                for (int k = 0; k < r.points; ++k) {
                    Series dots;
                    dots.kind = SeriesKind::Dots;
                    dots.colorIndex = k % 6;
                    dots.label = pointCaption(e, k);
                    if (dots.label.empty()) dots.label = "snapshots";
                    for (std::size_t j = 0; j < std::size_t(r.samples) * r.snapshots; ++j) {
                        const std::size_t at = std::size_t(k) * r.samples * r.snapshots + j;
                        if (!std::isfinite(r.bandVelocity[at])) continue;
                        (colourByPoint ? dots : all).x.push_back(r.bandDensity[at]);
                        (colourByPoint ? dots : all).y.push_back(r.bandVelocity[at]);
                    }
                    if (colourByPoint && !dots.x.empty()) spec.series.push_back(std::move(dots));
                    if (std::isfinite(r.bandDensityMean[k]) && std::isfinite(r.bandVelocityMean[k])) {
                        averages.x.push_back(r.bandDensityMean[k]);
                        averages.y.push_back(r.bandVelocityMean[k]);
                    }
                }
                const VelocityDensityFit vd = fitVelocityDensity(r);
                const PiecewiseLinearFit& fit = vd.fit;
                if (!colourByPoint && !all.x.empty()) spec.series.push_back(std::move(all));
                if (!averages.x.empty()) spec.series.push_back(std::move(averages));
                if (fit.ok) {
                    Series line;
                    line.kind = SeriesKind::Line;
                    line.colorIndex = kBlack;
                    line.label = "bilinear fit";
                    const double lo = vd.densityMin, hi = vd.densityMax;
                    for (int i = 0; i <= 200; ++i) {
                        line.x.push_back(lo + (hi - lo) * i / 200.0);
                        line.y.push_back(fit.at(line.x.back()));
                    }
                    spec.series.push_back(std::move(line));
                    char label[96];
                    std::snprintf(label, sizeof label, "critical density ρc = %.1f m⁻²", fit.breakpoints[0]);
                    spec.verticalMarkers.push_back({fit.breakpoints[0], label, kBlack});
                }
                save(spec, outDir, file, written);
                break;
            }
        }
    }
    return written;
}

}  // namespace hopperlab
