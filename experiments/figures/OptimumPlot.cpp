#include "figures/OptimumPlot.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "experiment/OutputNames.h"
#include "experiment/SceneParameters.h"
#include "figures/ReferenceFlowrates.h"

namespace hopperlab {

using render::PlotSpec;
using render::Series;
using render::SeriesKind;

namespace {

constexpr int kBlack = render::kBlackColor;  // the no-obstacle line when it is the only one

// One curve of the optimum plot: the best over one obstacle dimension at
// each x, with where it lies and A/d there.
struct OptimumPoint {
    double x, y, error;
    bool interior;
};
struct OptimumCurve {
    std::string symbol, held, rest;
    std::vector<OptimumPoint> best, location, aperture;
};

// Interior optima as markers joined by a line; optima at an end of the
// scanned range (the true optimum may lie beyond) as open markers apart.
void addOptimumSeries(PlotSpec& spec, std::vector<OptimumPoint> points, const std::string& label, int index) {
    std::sort(points.begin(), points.end(), [](const OptimumPoint& a, const OptimumPoint& b) { return a.x < b.x; });
    Series inside, edge;
    inside.kind = SeriesKind::MarkersWithLine;
    edge.kind = SeriesKind::Markers;
    edge.fill = render::MarkerFill::Open;
    inside.colorIndex = edge.colorIndex = render::curveColor(index);
    inside.markerIndex = edge.markerIndex = index % render::kMarkerCount;
    inside.label = label;
    edge.label = label + ", at an end of the range";
    for (const OptimumPoint& p : points) {
        Series& s = p.interior ? inside : edge;
        s.x.push_back(p.x);
        s.y.push_back(p.y);
        s.yerr.push_back(std::isfinite(p.error) ? p.error : 0.0);
    }
    if (!inside.x.empty()) spec.series.push_back(std::move(inside));
    if (!edge.x.empty()) spec.series.push_back(std::move(edge));
}

}  // namespace

void drawOptimum(const PlotOutputs& p, const ResultsAnalysis& a, const std::string& file, PlotWriter& out) {
    const std::vector<std::string>& parameters = a.parameters;
    const int xIndex = int(std::find(parameters.begin(), parameters.end(), p.x) - parameters.begin());
    std::vector<OptimumCurve> curves;
    std::map<std::string, std::size_t> curveIndex;
    std::vector<std::pair<std::string, std::map<double, std::pair<double, double>>>> references;
    for (const OptimumSummary& o : a.optima) {
        if (xIndex >= int(parameters.size())) break;
        const double x = o.shared[xIndex];
        if (!std::isfinite(x)) continue;
        // Other swept values split the curves; the obstacle's are in `held`.
        std::string rest;
        for (std::size_t i = 0; i < parameters.size(); ++i)
            if (int(i) != xIndex && parameters[i].rfind("obstacle.", 0) != 0 && std::isfinite(o.shared[i]))
                rest += ", " + captionFor(parameters[i], o.shared[i]);
        const std::string key = o.parameter + "|" + o.held + "|" + rest;
        auto [it, added] = curveIndex.emplace(key, curves.size());
        if (added) curves.push_back({findSceneParameter(o.parameter)->symbol, o.held, rest, {}, {}, {}});
        OptimumCurve& c = curves[it->second];
        if (std::isfinite(o.best)) {
            c.best.push_back({x, o.best, o.bestError, o.interior});
            c.location.push_back({x, o.location, o.locationError, o.interior});
            c.aperture.push_back({x, o.apertureOverD, o.apertureOverDError, o.interior});
        }
        if (std::isfinite(o.noObstacle)) {
            auto ref = std::find_if(references.begin(), references.end(), [&](const auto& r) { return r.first == rest; });
            if (ref == references.end()) ref = references.insert(references.end(), {rest, {}});
            ref->second.emplace(x, std::make_pair(o.noObstacle, o.noObstacleError));
        }
    }
    const std::string xLabel = axisLabelFor(p.x);
    const std::string against = " against " + lowerFirst(xLabel.substr(0, xLabel.find(" (")));
    auto held = [](const OptimumCurve& c) { return (c.held.empty() ? "" : " (" + c.held + ")") + c.rest; };

    PlotSpec q = plotSpecOf(p);
    q.title = "Best flowrate" + against;
    q.xLabel = xLabel;
    q.yLabel = "flowrate Q (s⁻¹)";
    for (std::size_t c = 0; c < curves.size(); ++c)
        addOptimumSeries(q, curves[c].best, "best Q over " + curves[c].symbol + held(curves[c]), int(c));
    // Without obstacle: a dashed line (so drawn in the legend too) through open markers.
    for (std::size_t k = 0; k < references.size(); ++k) {
        Series line, none;
        line.kind = SeriesKind::Line;
        line.lineStyle = render::LineStyle::Dashed;
        none.kind = SeriesKind::Markers;
        none.fill = render::MarkerFill::Open;
        line.colorIndex = none.colorIndex = references.size() == 1 ? kBlack : render::curveColor(int(curves.size() + k));
        none.markerIndex = 0;
        line.label = "no obstacle" + references[k].first;
        for (const auto& [x, value] : references[k].second) {
            line.x.push_back(x);
            line.y.push_back(value.first);
            none.x.push_back(x);
            none.y.push_back(value.first);
            none.yerr.push_back(std::isfinite(value.second) ? value.second : 0.0);
        }
        q.series.push_back(std::move(line));
        q.series.push_back(std::move(none));
    }
    addReferenceFlowrates(q, p.references);
    tickSweptValues(q);
    out.save(q, plotFileWithSuffix(file, "_flowrate"));

    PlotSpec where = plotSpecOf(p);
    where.title = "Optimal obstacle" + against;
    where.xLabel = xLabel;
    std::string symbols;
    for (const OptimumCurve& c : curves)
        if (symbols.find(c.symbol) == std::string::npos) symbols += (symbols.empty() ? "" : " or ") + c.symbol;
    where.yLabel = "optimal " + symbols + " (m)";
    for (std::size_t c = 0; c < curves.size(); ++c)
        addOptimumSeries(where, curves[c].location, "optimal " + curves[c].symbol + held(curves[c]), int(c));
    tickSweptValues(where);
    out.save(where, plotFileWithSuffix(file, "_location"));

    PlotSpec aperture = plotSpecOf(p);
    aperture.title = "Normalised aperture at the optimum" + against;
    aperture.xLabel = xLabel;
    aperture.yLabel = "aperture A/d at the best flowrate";
    for (std::size_t c = 0; c < curves.size(); ++c)
        addOptimumSeries(aperture, curves[c].aperture, "at the optimal " + curves[c].symbol + held(curves[c]), int(c));
    tickSweptValues(aperture);
    out.save(aperture, plotFileWithSuffix(file, "_aperture"));
}
}  // namespace hopperlab
