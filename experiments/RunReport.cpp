#include "RunReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "Fits.h"
#include "FrameCapture.h"
#include "Hopper.h"
#include "SceneParameters.h"
#include "Statistics.h"

namespace hopperlab {

namespace fs = std::filesystem;

bool OptimumSummary::beatsNoObstacle() const {
    return std::isfinite(best) && std::isfinite(noObstacle) &&
           best - noObstacle > std::hypot(std::isfinite(bestError) ? bestError : 0.0,
                                          std::isfinite(noObstacleError) ? noObstacleError : 0.0);
}

std::vector<OptimumSummary> summarizeOptima(const StoredResults& r) {
    const Experiment& e = r.experiment;
    std::vector<OptimumSummary> out;
    for (std::size_t axis = 0; axis < e.sweep.size(); ++axis) {
        const std::string parameter = e.sweep[axis].parameter;
        if (parameter != "obstacle.diameter" && parameter != "obstacle.height") continue;
        // Group the points by every other axis.
        std::map<std::string, std::vector<int>> groups;
        for (int k = 0; k < r.points; ++k) {
            std::string key;
            const std::vector<SweepValue> v = e.pointValues(k);
            for (std::size_t a = 0; a < e.sweep.size(); ++a)
                if (a != axis) key += (key.empty() ? "" : ", ") + captionFor(e.sweep[a].parameter, v[a]);
            groups[key].push_back(k);
        }
        for (const auto& [group, points] : groups) {
            OptimumSummary s;
            s.group = group.empty() ? "all points" : group;
            s.parameter = parameter;
            std::vector<std::pair<double, int>> curve;  // (value, point), obstacle present
            for (int k : points) {
                if (!e.sceneAt(k).hopper.obstacle) {
                    s.noObstacle = r.flowrateMean[k];
                    s.noObstacleError = r.flowrateStderr[k];
                } else {
                    curve.push_back({*e.pointValues(k)[axis], k});
                }
            }
            std::sort(curve.begin(), curve.end());
            std::vector<double> x;
            std::vector<std::vector<double>> q;
            for (const auto& [value, k] : curve) {
                x.push_back(value);
                q.emplace_back(r.flowrateSamples.begin() + std::size_t(k) * r.samples,
                               r.flowrateSamples.begin() + std::size_t(k + 1) * r.samples);
            }
            const PeakEstimate peak = estimatePeak(x, q);
            if (peak.ok) {
                s.best = peak.value;
                s.bestError = peak.valueError;
                s.location = peak.location;
                s.locationError = peak.locationError;
                s.interior = peak.interior;
                // A/d at the optimum, from the geometry of the nearest point's scene.
                SceneDef scene = e.sceneAt(curve.front().second);
                auto apertureAt = [&](double value) {
                    findSceneParameter(parameter)->set(scene, value);
                    return Hopper(scene.hopper).aperture() / scene.particles.diameter;
                };
                s.apertureOverD = apertureAt(peak.location);
                s.apertureOverDError = 0.5 * std::fabs(apertureAt(peak.location + peak.locationError) -
                                                       apertureAt(peak.location - peak.locationError));
            }
            out.push_back(s);
        }
    }
    return out;
}

VelocityDensityFit fitVelocityDensity(const StoredResults& r) {
    std::vector<double> rho, v;
    for (std::size_t at = 0; at < r.bandVelocity.size(); ++at)
        if (std::isfinite(r.bandVelocity[at])) {
            rho.push_back(r.bandDensity[at]);
            v.push_back(r.bandVelocity[at]);
        }
    VelocityDensityFit out;
    out.fit = fitPiecewiseLinear(rho, v, {}, 1);
    out.snapshots = rho.size();
    if (!rho.empty()) {
        const auto [lo, hi] = std::minmax_element(rho.begin(), rho.end());
        out.densityMin = *lo;
        out.densityMax = *hi;
    }
    return out;
}

std::string writeRunReport(const StoredResults& r, const std::vector<std::string>& figures,
                           const std::string& outDir) {
    const Experiment& e = r.experiment;
    std::ofstream md(fs::path(outDir) / "report.md");
    md << "# " << e.name << "\n\n";
    md << r.points << " point(s) x " << r.samples << " sample(s) of " << e.run.duration << " s (warm-up "
       << e.run.warmup << " s), dt = " << (e.dtAuto ? "t_c * " + std::to_string(e.run.dtFraction) : std::to_string(e.run.dt))
       << ", seed " << e.run.seed << ". Errors are standard errors over samples unless said.\n\n";
    md << "## Flowrate per point\n\n| point | A/d | Q (1/s) | J = rho V W (1/s) | rho (1/m^2) | V (m/s) |\n|---|---|---|---|---|---|\n";
    char line[512];
    for (int k = 0; k < r.points; ++k) {
        std::string label = pointCaption(e, k);
        if (label.empty()) label = "base scene";
        std::snprintf(line, sizeof line, "| %s | %.2f | %.2f +- %.2f | %.2f | %.2f | %.2f |\n", label.c_str(),
                      r.apertureOverD[k], r.flowrateMean[k], r.flowrateStderr[k], r.hydrodynamicFlowrate[k],
                      r.bandDensityMean[k], r.bandVelocityMean[k]);
        md << line;
    }
    const std::vector<OptimumSummary> optima = summarizeOptima(r);
    if (!optima.empty()) {
        md << "\n## Optimum obstacle\n\nBest flowrate from a parabola through the best mean and its neighbours; "
              "errors from 400 bootstrap resamples of the samples.\n\n"
              "| group | swept | Q without obstacle (1/s) | best Q (1/s) | at | A/d there | beats no obstacle? |\n"
              "|---|---|---|---|---|---|---|\n";
        for (const OptimumSummary& s : optima) {
            std::snprintf(line, sizeof line, "| %s | %s | %.2f +- %.2f | %.2f +- %.2f | %.3f +- %.3f m%s | %.2f +- %.2f | %s |\n",
                          s.group.c_str(), s.parameter.c_str(), s.noObstacle, s.noObstacleError, s.best, s.bestError,
                          s.location, s.locationError, s.interior ? "" : " (edge of range)", s.apertureOverD,
                          s.apertureOverDError, s.beatsNoObstacle() ? "yes" : "no");
            md << line;
        }
    }
    // Zone breakpoints of the band against the first swept axis, and the critical density.
    if (!e.sweep.empty() && r.snapshots > 0) {
        const int axis = 0;
        std::vector<double> x, v, rho;
        for (int k = 0; k < r.points; ++k) {
            const SweepValue value = e.pointValues(k)[axis];
            if (!value) continue;
            x.push_back(*value);
            v.push_back(r.bandVelocityMean[k]);
            rho.push_back(r.bandDensityMean[k]);
        }
        const PiecewiseLinearFit fv = fitPiecewiseLinear(x, v, {}, 2), fr = fitPiecewiseLinear(x, rho, {}, 2);
        if (fv.ok || fr.ok) {
            md << "\n## Zones of the neck band against " << e.sweep[axis].parameter
               << "\n\nContinuous three-zone linear fits with fitted breakpoints (all points of that axis pooled).\n\n";
            if (fv.ok)
                md << "- V: breakpoints " << fv.breakpoints[0] << ", " << fv.breakpoints[1] << "; slopes "
                   << fv.slopes[0] << ", " << fv.slopes[1] << ", " << fv.slopes[2] << "\n";
            if (fr.ok)
                md << "- rho: breakpoints " << fr.breakpoints[0] << ", " << fr.breakpoints[1] << "; slopes "
                   << fr.slopes[0] << ", " << fr.slopes[1] << ", " << fr.slopes[2] << "\n";
        }
    }
    if (r.snapshots > 0) {
        const VelocityDensityFit vd = fitVelocityDensity(r);
        const PiecewiseLinearFit& f = vd.fit;
        if (f.ok)
            md << "\n## Critical density\n\nBilinear V(rho) over " << vd.snapshots
               << " band snapshots: rho_c = " << f.breakpoints[0] << " 1/m^2, slopes " << f.slopes[0] << " and "
               << f.slopes[1] << " m^3/s.\n";
    }
    if (!figures.empty()) {
        md << "\n## Figures\n\n";
        for (const std::string& f : figures)
            if (f.rfind("snapshots/", 0) != 0) md << "![" << f << "](" << f << ")\n\n";
        int snapshots = 0;
        for (const std::string& f : figures) snapshots += f.rfind("snapshots/", 0) == 0;
        if (snapshots) md << snapshots << " snapshot(s) in `snapshots/`.\n";
    }
    return "report.md";
}

}  // namespace hopperlab
