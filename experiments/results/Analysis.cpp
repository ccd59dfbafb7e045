#include "results/Analysis.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "sim/Hopper.h"
#include "experiment/SceneParameters.h"

namespace hopperlab {

namespace {

bool isObstacleParameter(const std::string& p) { return p.rfind("obstacle.", 0) == 0; }

// Per swept parameter, the value every listed point shares (NaN where they
// differ or have none); NaN for `skip`.
std::vector<double> sharedValues(const Experiment& e, const std::vector<std::string>& parameters,
                                 const std::vector<int>& points, const std::string& skip) {
    std::vector<double> shared;
    for (const std::string& p : parameters) {
        double value = NAN;
        bool first = true;
        for (int k : points) {
            const SweepValue v = e.parameterValue(k, p);
            const double x = v ? *v : NAN;
            if (first)
                value = x;
            else if (!(x == value))
                value = NAN;
            first = false;
        }
        shared.push_back(p == skip ? NAN : value);
    }
    return shared;
}

}  // namespace

std::vector<PointGroup> groupPoints(const Experiment& e, const std::set<std::string>& excluded, const std::string& x) {
    std::vector<PointGroup> groups;
    std::map<std::string, std::size_t> index;
    const int xAxis = x.empty() ? -1 : e.axisOf(x);
    for (int k = 0; k < e.pointCount(); ++k) {
        const std::vector<SweepSetting> settings = e.pointSettings(k);
        if (xAxis >= 0 && settings[xAxis].parameter != x &&
            !(isObstacleParameter(x) && !e.sceneAt(k).hopper.obstacle))
            continue;
        std::string label, reference;
        for (std::size_t a = 0; a < settings.size(); ++a) {
            if (int(a) == xAxis) continue;
            const SweepSetting& s = settings[a];
            if (!excluded.count(s.parameter)) {
                const std::string part = captionFor(s.parameter, s.value);
                label += (label.empty() ? "" : ", ") + part;
                reference += (reference.empty() ? "" : ", ") + part;
            } else if (e.sweep[a].isUnion()) {
                const SceneParameter* p = findSceneParameter(s.parameter);
                label += (label.empty() ? "" : ", ") + std::string(p ? p->symbol : s.parameter.c_str()) + " varied";
            }
        }
        auto [it, added] = index.emplace(label, groups.size());
        if (added) groups.push_back({label, reference, {}});
        groups[it->second].points.push_back(k);
    }
    return groups;
}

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

bool OptimumSummary::beatsNoObstacle() const {
    return std::isfinite(best) && std::isfinite(noObstacle) &&
           best - noObstacle > std::hypot(std::isfinite(bestError) ? bestError : 0.0,
                                          std::isfinite(noObstacleError) ? noObstacleError : 0.0);
}

bool OptimumSummary::peakBeatsNoObstacle(const LocalPeak& peak) const {
    return std::isfinite(noObstacle) &&
           peak.value - noObstacle > std::hypot(std::isfinite(peak.valueError) ? peak.valueError : 0.0,
                                                std::isfinite(noObstacleError) ? noObstacleError : 0.0);
}

std::vector<OptimumSummary> summarizeOptima(const StoredResults& r) {
    const Experiment& e = r.experiment;
    const std::vector<std::string> parameters = e.sweptParameters();
    std::vector<OptimumSummary> out;
    for (std::size_t axis = 0; axis < e.sweep.size(); ++axis) {
        const SweepAxis& a = e.sweep[axis];
        // A plain axis is one curve (member -1); a union gives one per member.
        std::vector<std::pair<int, std::string>> slots;
        if (!a.isUnion()) slots.push_back({-1, a.parameter});
        for (std::size_t m = 0; m < a.members.size(); ++m) slots.push_back({int(m), a.members[m].parameter});
        for (const auto& [member, parameter] : slots) {
            if (parameter != "obstacle.diameter" && parameter != "obstacle.height") continue;
            const std::string held = parameter == "obstacle.diameter" ? "obstacle.height" : "obstacle.diameter";
            // Group the points by every other axis; a point without obstacle
            // there is the group's reference, whichever member it belongs to.
            std::vector<std::string> order;
            std::map<std::string, std::vector<int>> curves;
            std::map<std::string, int> reference;
            for (int k = 0; k < r.points; ++k) {
                const std::vector<SweepSetting> settings = e.pointSettings(k);
                std::string key;
                for (std::size_t b = 0; b < settings.size(); ++b)
                    if (b != axis) key += (key.empty() ? "" : ", ") + captionFor(settings[b].parameter, settings[b].value);
                const bool hasObstacle = e.sceneAt(k).hopper.obstacle.has_value();
                if (!hasObstacle && !reference.count(key)) reference[key] = k;
                if (hasObstacle && settings[axis].member == member) {
                    if (!curves.count(key)) order.push_back(key);
                    curves[key].push_back(k);
                }
            }
            for (const std::string& group : order) {
                std::vector<int> points = curves[group];
                OptimumSummary s;
                s.group = group.empty() ? "all points" : group;
                s.parameter = parameter;
                s.shared = sharedValues(e, parameters, points, parameter);
                s.points = int(points.size());
                if (auto it = reference.find(group); it != reference.end()) {
                    s.noObstacle = r.flowrateMean[it->second];
                    s.noObstacleError = r.flowrateStderr[it->second];
                }
                const SceneParameter* heldParameter = findSceneParameter(held);
                const double heldValue = heldParameter->get(e.sceneAt(points.front()));
                bool heldShared = true;
                for (int k : points) heldShared = heldShared && heldParameter->get(e.sceneAt(k)) == heldValue;
                if (heldShared) s.held = captionFor(held, heldValue);
                std::sort(points.begin(), points.end(), [&](int i, int j) {
                    return *e.pointSettings(i)[axis].value < *e.pointSettings(j)[axis].value;
                });
                std::vector<double> x;
                std::vector<std::vector<double>> q;
                for (int k : points) {
                    x.push_back(*e.pointSettings(k)[axis].value);
                    q.emplace_back(r.flowrateSamples.begin() + std::size_t(k) * r.samples,
                                   r.flowrateSamples.begin() + std::size_t(k + 1) * r.samples);
                }
                s.localPeaks = findLocalPeaks(x, q, kOptimumResamples);
                // One value scanned locates no optimum: best, where and A/d stay NaN.
                const PeakEstimate peak = x.size() >= 2 ? estimatePeak(x, q, kOptimumResamples) : PeakEstimate{};
                if (peak.ok) {
                    s.best = peak.value;
                    s.bestError = peak.valueError;
                    s.location = peak.location;
                    s.locationError = peak.locationError;
                    s.interior = peak.interior;
                    // A/d at the optimum, from the geometry of the curve's first point's scene.
                    SceneDef scene = e.sceneAt(points.front());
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
    }
    return out;
}

VelocityDensityFit fitVelocityDensity(const StoredResults& r) {
    VelocityDensityFit out;
    out.windows = bandWindows(r);
    std::vector<std::tuple<double, double, double>> points;  // rho, V, weight
    for (int k = 0; k < r.points && std::size_t(k) < r.bandDensityMean.size(); ++k) {
        const double rho = r.bandDensityMean[k], v = r.bandVelocityMean[k];
        if (!std::isfinite(rho) || !std::isfinite(v)) continue;
        const double se = bandAverage(r, r.bandVelocity, k).stderror;
        points.emplace_back(rho, v, std::isfinite(se) && se > 0.0 ? 1.0 / (se * se) : 1.0);
    }
    out.points = int(points.size());
    if (out.points < kVelocityDensityMinPoints) return out;
    std::sort(points.begin(), points.end());
    std::vector<double> rho, v, w;
    for (const auto& [x, y, weight] : points) rho.push_back(x), v.push_back(y), w.push_back(weight);
    out.fit = fitPiecewiseLinear(rho, v, w, 1);
    out.densityMin = rho.front();
    out.densityMax = rho.back();
    return out;
}

namespace {

// The fits of one band quantity against x, on exactly the points the band
// plot draws (finite x and mean, sorted by x; error bars as weights).
std::vector<ZoneFit> zoneFits(const StoredResults& r, const std::vector<std::string>& parameters,
                              const std::string& x, const std::vector<double>& data) {
    const Experiment& e = r.experiment;
    std::vector<ZoneFit> fits;
    for (const PointGroup& g : groupPoints(e, {x}, x)) {
        std::vector<std::tuple<double, double, double>> xy;
        std::vector<int> used;
        for (int k : g.points) {
            const SweepValue v = e.parameterValue(k, x);
            const MeanError m = bandAverage(r, data, k);
            if (!v || !std::isfinite(*v) || !std::isfinite(m.mean)) continue;
            xy.emplace_back(*v, m.mean, std::isfinite(m.stderror) ? m.stderror : 0.0);
            used.push_back(k);
        }
        if (xy.empty()) continue;
        std::sort(xy.begin(), xy.end());
        std::vector<double> xs, ys, w;
        for (const auto& [xv, y, err] : xy) {
            xs.push_back(xv);
            ys.push_back(y);
            w.push_back(err > 0 ? 1.0 / (err * err) : 1.0);
        }
        fits.push_back({g.label, sharedValues(e, parameters, used, x), fitPiecewiseLinear(xs, ys, w, kBandBreakpoints)});
    }
    return fits;
}

}  // namespace

const ZoneAnalysis* ResultsAnalysis::zonesAgainst(const std::string& parameter) const {
    for (const ZoneAnalysis& z : zones)
        if (z.parameter == parameter) return &z;
    return nullptr;
}

std::vector<int> pointsWithoutValidSample(const StoredResults& r) {
    std::vector<int> none;
    for (int k = 0; k < r.points; ++k) {
        bool any = false;
        for (int s = 0; s < r.samples; ++s) {
            const std::size_t at = std::size_t(k) * r.samples + s;
            any = any || (at < r.flowrateSamples.size() && std::isfinite(r.flowrateSamples[at]));
        }
        if (!any) none.push_back(k);
    }
    return none;
}

std::string noValidSampleNote(const StoredResults& r) {
    const std::size_t n = pointsWithoutValidSample(r).size();
    if (n == 0) return "";
    return "no valid sample at " + (n == std::size_t(r.points) ? std::string(r.points == 1 ? "the point" : "any point")
                                                                : std::to_string(n) + " of " + std::to_string(r.points) +
                                                                      " points");
}

ResultsAnalysis analyzeResults(const StoredResults& r) {
    const Experiment& e = r.experiment;
    ResultsAnalysis a;
    a.parameters = e.sweptParameters();
    a.optima = summarizeOptima(r);
    if (r.snapshots > 0) {
        std::vector<std::string> against;
        for (const std::string& p : a.parameters)
            if (isObstacleParameter(p)) against.push_back(p);
        for (const PlotOutputs& p : e.outputs.plots)
            if (p.type == PlotType::BandVsParameter && std::find(against.begin(), against.end(), p.x) == against.end())
                against.push_back(p.x);
        for (const std::string& x : against)
            a.zones.push_back({x, zoneFits(r, a.parameters, x, r.bandVelocity), zoneFits(r, a.parameters, x, r.bandDensity)});
    }
    a.velocityDensity = fitVelocityDensity(r);
    a.steadiness = checkSteadiness(r);
    return a;
}

}  // namespace hopperlab
