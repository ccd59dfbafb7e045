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
    const VelocityDensityFit& vd = analysis.velocityDensity;
    const BandWindows& w = vd.windows;
    PlotSpec spec = plotSpecOf(p);
    spec.title = "Velocity against density in the neck band";
    spec.xLabel = "band density ρ (m⁻²)";
    spec.yLabel = "band velocity V (m/s, downward)";
    // The cloud is of windowed averages (BandWindows.h), not of snapshots,
    // whose densities are whole multiples of 1 / (band area) and would stand
    // in stripes. Each scene's windows in its colour while every scene has
    // its own, else grey; translucent, so that where they pile up reads
    // darker and one scene's cloud shows through another's.
    const bool colourByPoint = r.points <= render::kCurveColorCount;
    // About 1 / alpha dots on one spot reach full colour.
    const double opacity =
        std::clamp(6.0 / std::sqrt(double(std::max<std::size_t>(w.windows.size(), 1))), 0.15, 0.6);
    char cloudLabel[64];
    std::snprintf(cloudLabel, sizeof cloudLabel, "%.2g s averages", w.seconds);
    Series all;
    all.kind = SeriesKind::Dots;
    all.colorIndex = kBlack;
    all.opacity = opacity;
    all.label = cloudLabel;
    std::vector<Series> clouds(colourByPoint ? r.points : 0);
    for (int k = 0; k < int(clouds.size()); ++k) {
        clouds[k].kind = SeriesKind::Dots;
        clouds[k].colorIndex = render::curveColor(k);
        clouds[k].opacity = opacity;
    }
    for (const BandWindow& window : w.windows) {
        Series& to = colourByPoint ? clouds[window.point] : all;
        to.x.push_back(window.density);
        to.y.push_back(window.velocity);
    }
    // One legend entry stands for the clouds of every scene.
    if (colourByPoint) all.x.clear(), all.y.clear();
    if (!w.windows.empty()) spec.series.push_back(std::move(all));
    for (Series& cloud : clouds)
        if (!cloud.x.empty()) spec.series.push_back(std::move(cloud));
    // Each scene's time average over the clouds: in its cloud's colour and
    // its own marker, named in the legend, while every scene has a colour;
    // else all black circles under one entry, as the clouds are all grey.
    Series averages;
    averages.kind = SeriesKind::Markers;
    averages.colorIndex = kBlack;
    averages.markerIndex = 0;
    averages.label = "time average of each scene";
    for (int k = 0; k < r.points; ++k) {
        if (!std::isfinite(r.bandDensityMean[k]) || !std::isfinite(r.bandVelocityMean[k])) continue;
        if (!colourByPoint) {
            averages.x.push_back(r.bandDensityMean[k]);
            averages.y.push_back(r.bandVelocityMean[k]);
            continue;
        }
        Series average;
        average.kind = SeriesKind::Markers;
        average.colorIndex = render::curveColor(k);
        average.markerIndex = k % render::kMarkerCount;
        average.label = pointCaption(e, k);
        if (average.label.empty()) average.label = "time average";
        average.x.push_back(r.bandDensityMean[k]);
        average.y.push_back(r.bandVelocityMean[k]);
        spec.series.push_back(std::move(average));
    }
    if (!averages.x.empty()) spec.series.push_back(std::move(averages));
    const PiecewiseLinearFit& fit = vd.fit;
    if (fit.ok) {
        Series line;
        line.kind = SeriesKind::Line;
        line.colorIndex = kBlack;
        line.label = "bilinear fit through the time averages";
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
        {
            // The error to two significant figures and the value to as many decimals (at least one).
            const int decimals = error > 0.0 ? std::clamp(1 - int(std::floor(std::log10(error))), 1, 4) : 1;
            std::snprintf(label, sizeof label, "ρ_c = %.*f ± %.*f m⁻²", decimals, fit.breakpoints[0], decimals,
                          error);
        }
        else
            std::snprintf(label, sizeof label, "ρ_c = %.1f m⁻²", fit.breakpoints[0]);
        spec.verticalMarkers.push_back({fit.breakpoints[0], label, kBlack});
    }
    out.save(spec, file);
}

}  // namespace hopperlab
