#include "figures/VelocityDensityPlot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "experiment/OutputNames.h"

namespace hopperlab {

using render::PlotSpec;
using render::Series;
using render::SeriesKind;

void drawVelocityDensity(const PlotOutputs& p, const StoredResults& r, const ResultsAnalysis& analysis,
                         const std::string& file, PlotWriter& out) {
    constexpr int kBlack = render::kBlackColor;  // the fit and its marker; the dots when there are many scenes
    const Experiment& e = r.experiment;
    PlotSpec spec = plotSpecOf(p);
    spec.title = "Velocity against density in the neck band";
    spec.xLabel = "band density ρ (m⁻²)";
    spec.yLabel = "band velocity V (m/s, downward)";
    // Each scene's time average in its own colour and marker
    // (over the dots); the dots in the scene's colour while
    // every scene has its own, else grey, and translucent so
    // that where they pile up reads darker.
    const bool colourByPoint = r.points <= render::kCurveColorCount;
    std::size_t dotCount = 0;
    for (double v : r.bandVelocity) dotCount += std::isfinite(v);
    // About 1 / alpha dots on one spot reach full colour.
    const double opacity = std::clamp(10.0 / std::sqrt(double(std::max<std::size_t>(dotCount, 1))), 0.08, 0.5);
    Series all;
    all.kind = SeriesKind::Dots;
    all.colorIndex = kBlack;
    all.opacity = opacity;
    all.label = "snapshots";
    std::vector<Series> averages;
    for (int k = 0; k < r.points; ++k) {
        Series dots;
        dots.kind = SeriesKind::Dots;
        dots.colorIndex = render::curveColor(k);
        dots.opacity = opacity;
        for (std::size_t j = 0; j < std::size_t(r.samples) * r.snapshots; ++j) {
            const std::size_t at = std::size_t(k) * r.samples * r.snapshots + j;
            if (!std::isfinite(r.bandVelocity[at])) continue;
            (colourByPoint ? dots : all).x.push_back(r.bandDensity[at]);
            (colourByPoint ? dots : all).y.push_back(r.bandVelocity[at]);
        }
        if (colourByPoint && !dots.x.empty()) spec.series.push_back(std::move(dots));
        if (std::isfinite(r.bandDensityMean[k]) && std::isfinite(r.bandVelocityMean[k])) {
            Series average;
            average.kind = SeriesKind::Markers;
            average.colorIndex = render::curveColor(k);
            average.markerIndex = k % render::kMarkerCount;
            average.label = pointCaption(e, k);
            if (average.label.empty()) average.label = "time average";
            average.x.push_back(r.bandDensityMean[k]);
            average.y.push_back(r.bandVelocityMean[k]);
            averages.push_back(std::move(average));
        }
    }
    // One grey legend entry stands for the dots of every scene.
    if (colourByPoint) all.x.clear(), all.y.clear();
    if (colourByPoint || !all.x.empty()) spec.series.insert(spec.series.begin(), std::move(all));
    const VelocityDensityFit& vd = analysis.velocityDensity;
    const PiecewiseLinearFit& fit = vd.fit;
    for (Series& average : averages) spec.series.push_back(std::move(average));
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
        const double error = fit.breakpointErrors.empty() ? NAN : fit.breakpointErrors[0];
        if (!fit.breakpointResolved[0])
            std::snprintf(label, sizeof label, "best break ρ = %.1f m⁻², not resolved", fit.breakpoints[0]);
        else if (std::isfinite(error))
            std::snprintf(label, sizeof label, "critical density ρc = %.1f ± %.1f m⁻²", fit.breakpoints[0],
                          error);
        else
            std::snprintf(label, sizeof label, "critical density ρc = %.1f m⁻²", fit.breakpoints[0]);
        spec.verticalMarkers.push_back({fit.breakpoints[0], label, kBlack});
    }
    out.save(spec, file);
}

}  // namespace hopperlab
