#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "cli/Commands.h"
#include "execution/CostEstimate.h"
#include "experiment/ExperimentLoader.h"
#include "figures/Figures.h"
#include "results/Hdf5Writing.h"
#include "sim/Hopper.h"
#include "studies/Optimize.h"
#include "execution/OutputLock.h"
#include "execution/ParallelFor.h"
#include "execution/Runner.h"
#include "sim/Random.h"
#include "results/ResultsFile.h"
#include "sim/Sample.h"
#include "experiment/SceneParameters.h"

// `hopperlab optimize FILE.yaml`: the obstacle diameter (or height) with the
// highest flowrate for the file's hopper, within a budget of samples, and
// whether it beats no obstacle (Optimize.h has the search). Writes
// optimize.h5, optimize.md and the flowrate plot.
namespace hopperlab {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::string fmt(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}
std::string num(double v) { return fmt("%.4g", v); }
std::string exact(double v) { return fmt("%.10g", v); }  // for a command that repeats the search

// Does an obstacle with `parameter` at v fit this hopper? The loader's
// geometric checks (validatePoints): no overlap with a wall, not past the top.
bool obstacleFits(SceneDef scene, const SceneParameter& parameter, double v, std::string* why = nullptr) {
    if (!(v > 0.0)) {
        if (why) *why = "must be positive";
        return false;
    }
    parameter.set(scene, v);
    const ObstacleProblem::Kind problem = obstacleProblem(scene).kind;
    if (why && problem == ObstacleProblem::Kind::PastTop) *why = "reaches past the top of the box";
    if (why && problem == ObstacleProblem::Kind::OverlapsWall) *why = "overlaps a hopper wall";
    return problem == ObstacleProblem::Kind::None;
}

// [lo, hi] narrowed to the obstacles that fit: the longest run of fitting
// values on a fine scan, its ends found by bisection. Empty when none fits.
std::optional<std::pair<double, double>> fittingRange(const SceneDef& scene, const SceneParameter& p, double lo,
                                                      double hi) {
    constexpr int kScan = 400;
    int bestFrom = -1, bestLen = 0;
    for (int i = 0, from = -1; i <= kScan + 1; ++i) {
        const bool ok = i <= kScan && obstacleFits(scene, p, lo + (hi - lo) * i / kScan);
        if (ok && from < 0) from = i;
        if (!ok && from >= 0) {
            if (i - from > bestLen) bestFrom = from, bestLen = i - from;
            from = -1;
        }
    }
    if (bestLen == 0) return std::nullopt;
    auto edge = [&](double in, double out) {  // in fits, out does not
        for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (in + out);
            (obstacleFits(scene, p, mid) ? in : out) = mid;
        }
        return in;
    };
    const int last = bestFrom + bestLen - 1;
    double a = bestFrom == 0 ? lo : lo + (hi - lo) * bestFrom / kScan;
    double b = last == kScan ? hi : lo + (hi - lo) * last / kScan;
    if (bestFrom > 0) a = edge(a, lo + (hi - lo) * (bestFrom - 1) / kScan);
    if (last < kScan) b = edge(b, lo + (hi - lo) * (last + 1) / kScan);
    // A narrowed end on a whole millimetre inside the limit.
    if (bestFrom > 0)
        for (a = std::ceil(a * 1000.0) / 1000.0; !obstacleFits(scene, p, a) && a < b;) a += 0.001;
    if (last < kScan)
        for (b = std::floor(b * 1000.0) / 1000.0; !obstacleFits(scene, p, b) && b > a;) b -= 0.001;
    if (!(a < b)) return std::nullopt;
    return std::make_pair(a, b);
}

std::pair<double, double> parseRange(const std::string& text) {
    const auto colon = text.find(':');
    double lo = NAN, hi = NAN;
    if (colon != std::string::npos) {
        try {
            std::size_t used = 0;
            lo = std::stod(text.substr(0, colon), &used);
            if (used != colon) lo = NAN;
            const std::string rest = text.substr(colon + 1);
            hi = std::stod(rest, &used);
            if (used != rest.size()) hi = NAN;
        } catch (const std::exception&) {
            lo = hi = NAN;
        }
    }
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi) || !(lo > 0.0))
        throw InputError("command line", {}, "--range",
                         "expected LO:HI with 0 < LO < HI in metres, e.g. 1:3; got '" + text + "'");
    return {lo, hi};
}

struct SampleRecord {
    double wallSeconds = NAN;
    bool failed = false;
    std::string failure;
};

// What the command knows beyond the search result: the scene, the records
// of every sample, the cost.
struct Study {
    Experiment experiment;      // the base scene, no sweep
    const SceneParameter* parameter = nullptr;
    std::string over;           // "diameter" or "height"
    OptimizeSettings settings;
    std::string commandLine;    // the search as a command, for optimize.md and optimize.h5
    Provenance provenance;      // the build and the command line that ran it
    std::map<std::pair<int, int>, SampleRecord> records;  // (point, sample)
    double wallSeconds = 0.0;
    int jobs = 1;

    SceneDef sceneAt(const SweepValue& v) const {
        SceneDef s = experiment.scene;
        if (!v)
            s.hopper.obstacle.reset();
        else
            parameter->set(s, *v);
        return s;
    }
    double apertureOverD(const SweepValue& v) const {
        return Hopper(sceneAt(v).hopper).aperture() / experiment.scene.particles.diameter;
    }
    std::string symbol() const { return parameter->symbol; }
    // The other obstacle dimension, fixed: "H = 3 m".
    std::string fixedCaption() const {
        const ObstacleDef& o = *experiment.scene.hopper.obstacle;
        return over == "diameter" ? "H = " + num(o.height) + " m" : "D = " + num(o.diameter) + " m";
    }
};

// "D = 2.14 +- 0.08 m" (the fitted optimum), with where it was confirmed
// when that differs; "D = 1 m, at the end of the searched range".
std::string locationText(const Study& st, const OptimizeResult& r) {
    const double x = *r.points[r.best].value;
    if (!r.interior) return st.symbol() + " = " + num(x) + " m, at the end of the searched range";
    std::string s = st.symbol() + " = " + fmt("%.3g", r.peak.location);
    if (std::isfinite(r.peak.locationError)) s += " +- " + fmt("%.2g", r.peak.locationError);
    s += " m";
    if (std::fabs(r.peak.location - x) >= 0.5 * r.plan.resolution) s += ", confirmed at " + num(x) + " m";
    return s;
}

std::string verdictLine(const Study& st, const OptimizeResult& r) {
    const Verdict& v = r.verdict;
    char tail[160];
    std::snprintf(tail, sizeof tail, "%.2f +- %.2f 1/s (%.1f combined standard errors)", v.difference,
                  v.combinedError, v.sigmas);
    if (!std::isfinite(v.difference))
        return "no verdict: every sample of the best obstacle or of no obstacle failed";
    if (v.beats) return "the best obstacle (" + locationText(st, r) + ") beats no obstacle by " + tail;
    return "the best obstacle (" + locationText(st, r) +
           ") does not beat no obstacle by more than two combined standard errors: it differs by " + tail;
}

// Rows sorted by value, the reference first.
std::vector<int> tableOrder(const OptimizeResult& r) {
    std::vector<int> order;
    for (std::size_t k = 0; k < r.points.size(); ++k) order.push_back(int(k));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const SweepValue &x = r.points[a].value, &y = r.points[b].value;
        if (!x || !y) return !x && y;
        return *x < *y;
    });
    return order;
}

void printTable(std::FILE* out, const Study& st, const OptimizeResult& r) {
    std::fprintf(out, "%-18s %9s %7s %18s %8s\n", "stage", (st.symbol() + " (m)").c_str(), "A/d", "Q (1/s)",
                 "samples");
    for (int k : tableOrder(r)) {
        const EvaluatedPoint& p = r.points[k];
        const MeanError m = p.flowrate();
        char q[48];
        std::snprintf(q, sizeof q, "%.2f +- %.2f", m.mean, m.stderror);
        std::fprintf(out, "%-18s %9s %7.2f %18s %8zu%s\n", p.stage.c_str(), p.value ? num(*p.value).c_str() : "none",
                     st.apertureOverD(p.value), q, p.flowrates.size(), k == r.best ? "  <- best" : "");
    }
}

void printSummary(std::FILE* out, const Study& st, const OptimizeResult& r) {
    printTable(out, st, r);
    const PeakEstimate& pk = r.peak;
    if (pk.ok)
        std::fprintf(out, "fitted optimum: %s = %s +- %.2g m, Q = %.2f +- %.2f 1/s (parabola through the best mean "
                          "and its neighbours, bootstrap over samples)%s\n",
                     st.symbol().c_str(), num(pk.location).c_str(), pk.locationError, pk.value, pk.valueError,
                     r.interior ? "" : "; at the end of the range: the optimum may lie beyond (a wider --range)");
    const MeanError all = r.points[r.best].flowrate();
    std::fprintf(out,
                 "best obstacle:  %s = %s m, Q = %.2f +- %.2f 1/s over its %d confirmation samples (fresh, not the "
                 "ones that chose it; all %d there: %.2f +- %.2f)\n",
                 st.symbol().c_str(), num(*r.points[r.best].value).c_str(), r.bestFlowrate.mean,
                 r.bestFlowrate.stderror, r.bestFlowrate.count, all.count, all.mean, all.stderror);
    std::fprintf(out, "no obstacle:    Q = %.2f +- %.2f 1/s over %d samples\n", r.referenceFlowrate.mean,
                 r.referenceFlowrate.stderror, r.referenceFlowrate.count);
    std::fprintf(out, "difference:     %.2f +- %.2f 1/s (combined standard error sqrt(se1^2 + se2^2))\n",
                 r.verdict.difference, r.verdict.combinedError);
    std::fprintf(out, "samples used:   %d of a budget of %d, %.1f s wall on %d thread(s)\n", r.samplesUsed, r.budget,
                 st.wallSeconds, st.jobs);
    std::fprintf(out, "verdict: %s\n", verdictLine(st, r).c_str());
}

// ---- optimize.h5 -----------------------------------------------------------

using namespace hdf5;  // the helpers results.h5 is written with

// Written as results.h5 is (writePartialFile, then commitResults): a failure
// removes the partial file and leaves an earlier optimize.h5 as it was.
void writeOptimizeFile(const std::string& path, const Study& st, const OptimizeResult& r) {
    commitResults(writePartialFile(path, [&](hid_t file) {
        const Experiment& e = st.experiment;
        stringAttribute(file, "experiment", resolvedYaml(e));
        stringAttribute(file, "experiment_source", e.sourceText);
        stringAttribute(file, "experiment_file", e.sourcePath);
        stringAttribute(file, "name", e.name);
        stringAttribute(file, "parameter", st.parameter->path);
        stringAttribute(file, "command", st.commandLine);
        provenanceAttributes(file, st.provenance);
        // Format 2: counts, flags and the seed as integers (format 1: doubles).
        integerAttribute(file, "format_version", 2);
        stringAttribute(file, "Conventions", "CF-1.8");
        numberAttribute(file, "range_lo", st.settings.lo);
        numberAttribute(file, "range_hi", st.settings.hi);
        numberAttribute(file, "resolution", r.plan.resolution);
        numberAttribute(file, "budget", r.budget);
        integerAttribute(file, "samples_used", (long long)r.samplesUsed);
        integerAttribute(file, "samples_per_point", (long long)st.settings.samplesPerPoint);
        numberAttribute(file, "duration", e.run.duration);
        numberAttribute(file, "warmup", e.run.warmup);
        unsignedAttribute(file, "seed", e.run.seed);
        integerAttribute(file, "jobs", (long long)st.jobs);
        numberAttribute(file, "wall_seconds", st.wallSeconds);
        numberAttribute(file, "best_value", *r.points[r.best].value);
        numberAttribute(file, "fitted_optimum", r.peak.ok ? r.peak.location : NAN);
        numberAttribute(file, "fitted_optimum_error", r.peak.ok ? r.peak.locationError : NAN);
        numberAttribute(file, "fitted_peak_flowrate", r.peak.ok ? r.peak.value : NAN);
        numberAttribute(file, "fitted_peak_flowrate_error", r.peak.ok ? r.peak.valueError : NAN);
        integerAttribute(file, "interior", r.interior ? 1 : 0);
        numberAttribute(file, "q_best", r.bestFlowrate.mean);
        numberAttribute(file, "q_best_stderr", r.bestFlowrate.stderror);
        numberAttribute(file, "q_none", r.referenceFlowrate.mean);
        numberAttribute(file, "q_none_stderr", r.referenceFlowrate.stderror);
        numberAttribute(file, "difference", r.verdict.difference);
        numberAttribute(file, "combined_stderr", r.verdict.combinedError);
        numberAttribute(file, "sigmas", r.verdict.sigmas);
        integerAttribute(file, "beats_no_obstacle", r.verdict.beats ? 1 : 0);
        stringAttribute(file, "verdict", verdictLine(st, r));

        const hsize_t P = r.points.size();
        hsize_t S = 0;
        for (const EvaluatedPoint& p : r.points) S = std::max<hsize_t>(S, p.flowrates.size());
        const Dim point = indexScale(file, "/point", P, "the evaluated point, in the order evaluated (0-based)");
        const Dim sample = indexScale(file, "/sample", S, "the sample of a point (0-based)");
        std::vector<double> value, seedIndex, mean, stderror, count, aperture, best(P, 0.0);
        std::vector<double> samples(P * S, NAN), wall(P * S, NAN), failed(P * S, 0.0);
        std::vector<std::string> stage, failure(P * S);
        std::vector<std::uint64_t> seeds(P * S, 0);
        for (hsize_t k = 0; k < P; ++k) {
            const EvaluatedPoint& p = r.points[k];
            const MeanError m = p.flowrate();
            value.push_back(p.value ? *p.value : NAN);
            seedIndex.push_back(p.point);
            mean.push_back(m.mean);
            stderror.push_back(m.stderror);
            count.push_back(double(p.flowrates.size()));
            aperture.push_back(st.apertureOverD(p.value));
            stage.push_back(p.stage);
            best[k] = int(k) == r.best ? 1.0 : 0.0;
            for (std::size_t s = 0; s < p.flowrates.size(); ++s) {
                samples[k * S + s] = p.flowrates[s];
                seeds[k * S + s] = sampleSeed(e.run.seed, std::uint64_t(p.point), s);
                const auto it = st.records.find({p.point, int(s)});
                if (it == st.records.end()) continue;
                wall[k * S + s] = it->second.wallSeconds;
                failed[k * S + s] = it->second.failed ? 1.0 : 0.0;
                failure[k * S + s] = it->second.failure;
            }
        }
        doubles(file, "/points/value", {point}, value, "m",
                  "the searched parameter at each evaluated point, in the order evaluated; NaN = no obstacle");
        strings(file, "/points/stage", {point}, stage, "grid, refine k, sharpen k, confirm or reference");
        integers(file, "/points/seed_index", {point}, std::vector<long long>(seedIndex.begin(), seedIndex.end()), "1",
                 "sample s of the point has the seed sampleSeed(run.seed, seed_index, s)");
        doubles(file, "/points/aperture_over_d", {point}, aperture, "1", "smallest obstacle-wall gap A over d");
        flags(file, "/points/best", {point}, std::vector<bool>(best.begin(), best.end()), "best",
              "1 for the confirmed best obstacle");
        doubles(file, "/flowrate/samples", {point, sample}, samples, "1/s",
                  "refills per second over [warmup, duration]; NaN for a failed sample or past the point's count");
        doubles(file, "/flowrate/mean", {point}, mean, "1/s", "mean over the valid samples");
        doubles(file, "/flowrate/stderr", {point}, stderror, "1/s", "sigma / sqrt(valid samples)");
        integers(file, "/flowrate/count", {point}, std::vector<long long>(count.begin(), count.end()), "1",
                 "samples simulated at this point");
        doubles(file, "/timing/wall_seconds", {point, sample}, wall, "s", "wall time of each sample on its thread");
        flags(file, "/samples/failed", {point, sample}, std::vector<bool>(failed.begin(), failed.end()), "failed",
              "1 where a guard stopped the sample");
        strings(file, "/samples/failure", {point, sample}, failure, "the guard's message where a sample failed");
        unsignedIntegers(file, "/samples/seed", {point, sample}, seeds,
                         "the sample's random seed, sampleSeed(run.seed, seed_index, s); 0 past the point's count");
        integerAttribute(file, "complete", 1);
    }), path);
}

// ---- optimize.md and the plot ----------------------------------------------

std::string plotName(const Study& st) { return "flowrate_vs_obstacle_" + st.over + ".png"; }

void writePlot(const std::string& outDir, const Study& st, const OptimizeResult& r) {
    using namespace render;
    PlotSpec spec;
    spec.width = 1100;
    spec.height = 720;
    const Experiment& e = st.experiment;
    spec.title = "Flowrate against obstacle " + st.over + ", θ = " + num(e.scene.hopper.angleDeg) + "°, " +
                 st.fixedCaption();
    spec.xLabel = axisLabelFor(st.parameter->path);
    spec.yLabel = "flowrate Q (s⁻¹)";
    Series points;
    points.kind = SeriesKind::MarkersWithLine;
    points.colorIndex = 0;
    points.markerIndex = 0;
    points.label = "obstacle: Q ± standard error";
    for (int k : tableOrder(r)) {
        const EvaluatedPoint& p = r.points[k];
        const MeanError m = p.flowrate();
        if (!p.value || !std::isfinite(m.mean)) continue;
        points.x.push_back(*p.value);
        points.y.push_back(m.mean);
        points.yerr.push_back(std::isfinite(m.stderror) ? m.stderror : 0.0);
    }
    spec.series.push_back(points);
    Series best;
    best.kind = SeriesKind::Markers;
    best.colorIndex = 1;
    best.markerIndex = 1;
    best.label = "best, " + st.symbol() + " = " + num(*r.points[r.best].value) + " m: " +
                 std::to_string(r.bestFlowrate.count) + " confirmation samples";
    best.x = {*r.points[r.best].value};
    best.y = {r.bestFlowrate.mean};
    best.yerr = {std::isfinite(r.bestFlowrate.stderror) ? r.bestFlowrate.stderror : 0.0};
    spec.series.push_back(best);
    const MeanError& none = r.referenceFlowrate;
    if (std::isfinite(none.mean)) {
        constexpr int kBlack = render::kBlackColor;
        char label[96];
        std::snprintf(label, sizeof label, "no obstacle, Q = %.2f ± %.2f s⁻¹ (%d samples)", none.mean,
                      none.stderror, none.count);
        spec.referenceLines.push_back({none.mean, label, kBlack});
        if (std::isfinite(none.stderror) && none.stderror > 0.0)
            for (double sign : {-1.0, 1.0}) {
                Series band;
                band.kind = SeriesKind::Line;
                band.colorIndex = 5;
                band.label = sign < 0 ? "no obstacle ± standard error" : "";
                band.x = {st.settings.lo, st.settings.hi};
                band.y = {none.mean + sign * none.stderror, none.mean + sign * none.stderror};
                spec.series.push_back(band);
            }
    }
    if (r.interior) {
        char label[96];
        std::snprintf(label, sizeof label, "fitted optimum %s = %.3g ± %.2g m", st.symbol().c_str(),
                      r.peak.location, r.peak.locationError);
        spec.verticalMarkers.push_back({r.peak.location, label, 1});
    }
    const render::Api& api = renderer();
    Image image;
    std::string error;
    const std::string name = plotName(st);
    if (!api.plot(spec, &image, &error)) throw std::runtime_error(name + ": " + error);
    if (!api.writePng((fs::path(outDir) / name).string(), image, &error)) throw std::runtime_error(error);
}

void writeMarkdown(const std::string& path, const Study& st, const OptimizeResult& r, bool withPlot) {
    const Experiment& e = st.experiment;
    const SceneDef& s = e.scene;
    std::ostringstream md;
    md << "# Optimum obstacle " << st.over << ": " << e.name << "\n\n";
    md << "`" << st.commandLine << "`\n\n";
    md << "Scene: θ = " << num(s.hopper.angleDeg) << "°, neck W = " << num(s.hopper.neckWidth) << " m, "
       << st.fixedCaption() << ", N = " << s.particles.count << " discs of d = " << num(s.particles.diameter)
       << " m; samples of " << num(e.run.duration) << " s (" << num(e.run.warmup) << " s warm-up), seed "
       << e.run.seed << ".\n\n";
    md << "Search: " << st.symbol() << " in [" << num(st.settings.lo) << ", " << num(st.settings.hi)
       << "] m, a budget of " << r.budget << " samples (" << r.samplesUsed << " used), "
       << st.settings.samplesPerPoint << " per new point: a grid of " << r.plan.gridPoints << " points, "
       << r.refinements << " zoom round(s) down to a resolution of " << num(r.plan.resolution) << " m, "
       << r.sharpenings << " round(s) adding samples to the best point and its neighbours, then the fitted optimum "
       << "and no obstacle with half of what was left each (" << r.plan.reserve << " or more samples reserved).\n\n";
    md << "| stage | " << st.symbol() << " (m) | A/d | Q (1/s) | samples |\n|---|---|---|---|---|\n";
    for (int k : tableOrder(r)) {
        const EvaluatedPoint& p = r.points[k];
        const MeanError m = p.flowrate();
        char row[200];
        std::snprintf(row, sizeof row, "| %s | %s | %.2f | %.2f +- %.2f | %zu |\n",
                      (p.stage + (k == r.best ? " (best)" : "")).c_str(), p.value ? num(*p.value).c_str() : "none",
                      st.apertureOverD(p.value), m.mean, m.stderror, p.flowrates.size());
        md << row;
    }
    md << "\n";
    char line[400];
    if (r.peak.ok) {
        std::snprintf(line, sizeof line,
                      "Fitted optimum (parabola through the best mean and up to two neighbours on each side, "
                      "bootstrap over samples): %s = %.3f +- %.3f m, Q = %.2f +- %.2f 1/s%s.\n\n",
                      st.symbol().c_str(), r.peak.location, r.peak.locationError, r.peak.value, r.peak.valueError,
                      r.interior ? "" : " (at an end of the range: the optimum may lie beyond it)");
        md << line;
    }
    md << "The verdict compares the best obstacle's confirmation samples, drawn after it was chosen (the "
          "samples that chose it favour it: the best of several noisy means), with as many samples without "
          "an obstacle.\n\n";
    md << "| | Q (1/s) | samples |\n|---|---|---|\n";
    std::snprintf(line, sizeof line, "| best obstacle, %s = %s m, confirmation samples | %.2f +- %.2f | %d |\n",
                  st.symbol().c_str(), num(*r.points[r.best].value).c_str(), r.bestFlowrate.mean,
                  r.bestFlowrate.stderror, r.bestFlowrate.count);
    md << line;
    std::snprintf(line, sizeof line, "| no obstacle | %.2f +- %.2f | %d |\n", r.referenceFlowrate.mean,
                  r.referenceFlowrate.stderror, r.referenceFlowrate.count);
    md << line;
    std::snprintf(line, sizeof line, "| difference (combined standard error) | %.2f +- %.2f (%.1f standard errors) | |\n\n",
                  r.verdict.difference, r.verdict.combinedError, r.verdict.sigmas);
    md << line;
    md << "**Verdict:** " << verdictLine(st, r) << ".\n\n";
    if (withPlot) md << "![flowrate against " << st.over << "](" << plotName(st) << ")\n\n";
    std::snprintf(line, sizeof line, "Wall time: %.1f s on %d thread(s).\n", st.wallSeconds, st.jobs);
    md << line;
    const std::string partial = path + ".partial";
    {
        std::ofstream out(partial);
        out << md.str();
        out.close();
        if (!out) throw std::runtime_error(partial + ": cannot write");
    }
    std::error_code ec;
    fs::rename(partial, path, ec);
    if (ec) throw std::runtime_error(path + ": " + ec.message());
}

// The time budget, as for `run`: refuse (or ask, on a terminal) when the
// estimate exceeds --max-hours / HOPPERLAB_BUDGET_HOURS / 24 h.
std::optional<int> checkTime(const Experiment& proxy, int jobs, const OptimizeCommandArgs& args, bool quiet) {
    double budget = 0.0;
    try {
        budget = budgetHours(args.maxHours);
    } catch (const InputError& err) {
        std::fprintf(stderr, "error: %s\n", err.what());
        return kExitBadInput;
    }
    double wall = 0.0;
    const int workers = std::min(jobs, std::max(1, proxy.run.samples));
    const double seconds = totalParticleSteps(proxy) / calibrateRate(proxy, 2.0, wall) / workers;
    if (!quiet)
        std::fprintf(stderr, "estimated: at least %s for %d samples of %g s on %d thread(s)\n",
                     formatDuration(seconds).c_str(), proxy.run.samples, proxy.run.duration, workers);
    if (args.yes || seconds <= budget * 3600.0) return std::nullopt;
    const std::string what = "this search is estimated to take at least " + formatDuration(seconds) +
                             ", more than the budget of " + formatDuration(budget * 3600.0) +
                             " (--max-hours, HOPPERLAB_BUDGET_HOURS)";
    if (askToStartAnyway(what, "lower --budget or --duration")) return std::nullopt;
    return kExitBadInput;
}

}  // namespace

int optimizeCommand(const OptimizeCommandArgs& args) {
    Study st;
    st.over = args.over;
    st.jobs = defaultJobs(args.jobs);
    const bool quiet = args.quiet;
    std::string outDir;
    Experiment& e = st.experiment;
    try {
        e = loadExperiment(args.experimentFile);
        applyOverrides(e, {std::nullopt, args.duration});
        if (args.angle) {
            const std::string expected = checkValue(ValueRule::Angle, *args.angle);
            if (!expected.empty())
                throw InputError("command line", {}, "--angle", "expected " + expected + " (degrees from the vertical)");
            e.scene.hopper.angleDeg = *args.angle;
        }
        if (st.over != "diameter" && st.over != "height")
            throw InputError("command line", {}, "--over", "expected diameter or height, got '" + st.over + "'");
        const std::string path = "obstacle." + st.over;
        st.parameter = findSceneParameter(path);
        // One scene: sweeps over the obstacle (and over the angle, with
        // --angle) are the search's business; any other axis is refused.
        for (std::size_t a = 0; a < e.sweep.size(); ++a) {
            const SweepAxis& axis = e.sweep[a];
            std::vector<std::string> swept;
            for (const SweepAxis& m : axis.members) swept.push_back(m.parameter);
            if (axis.members.empty()) swept.push_back(axis.parameter);
            std::string names;
            for (const std::string& p : swept) {
                names += (names.empty() ? "" : ", ") + p;
                if (p.rfind("obstacle.", 0) == 0 || (p == "hopper.angle" && args.angle)) continue;
                throw InputError(e.sourcePath, axis.mark, "sweep[" + std::to_string(a) + "] (" + p + ")",
                                 "optimize searches one scene: remove this axis and set the value under scene:" +
                                     std::string(p == "hopper.angle" ? " (or pass --angle)" : ""));
            }
            std::fprintf(stderr, "note: ignoring the file's sweep over %s: optimize chooses its own points\n",
                         names.c_str());
        }
        e.sweep.clear();
        e.outputs = OutputsDef{};
        e.accuracy.reset();
        if (!e.scene.hopper.obstacle) {
            e.scene.hopper.obstacle = ObstacleDef{};
            std::fprintf(stderr, "note: the file has no obstacle; the %s stays at the default %s\n",
                         st.over == "diameter" ? "height" : "diameter", st.fixedCaption().c_str());
        }
        // The range, narrowed to obstacles that fit the hopper.
        const std::pair<double, double> asked =
            args.range.empty() ? (st.over == "diameter" ? std::make_pair(1.0, 3.0) : std::make_pair(1.5, 6.0))
                               : parseRange(args.range);
        const auto fits = fittingRange(e.scene, *st.parameter, asked.first, asked.second);
        if (!fits) {
            std::string why;
            obstacleFits(e.scene, *st.parameter, 0.5 * (asked.first + asked.second), &why);
            throw InputError("command line", {}, "--range",
                             "no obstacle with " + st.symbol() + " in [" + num(asked.first) + ", " +
                                 num(asked.second) + "] m fits this hopper (" + st.fixedCaption() + ": the obstacle " +
                                 why + ")");
        }
        st.settings.lo = fits->first;
        st.settings.hi = fits->second;
        if (fits->first != asked.first || fits->second != asked.second) {
            std::string reasons;
            for (const double out : {asked.first, asked.second}) {
                std::string why;
                if (obstacleFits(e.scene, *st.parameter, out, &why)) continue;
                reasons += (reasons.empty() ? "at " : "; at ") + st.symbol() + " = " + num(out) + " m the obstacle " + why;
            }
            std::fprintf(stderr, "note: range %s:%s narrowed to %s:%s m (%s)\n", num(asked.first).c_str(),
                         num(asked.second).c_str(), num(st.settings.lo).c_str(), num(st.settings.hi).c_str(),
                         reasons.c_str());
        }
        // Every other check of the loader at both ends and without obstacle.
        for (const SweepValue v : {SweepValue(st.settings.lo), SweepValue(st.settings.hi), SweepValue()}) {
            Experiment one = e;
            one.scene = st.sceneAt(v);
            try {
                validatePoints(one);
            } catch (const InputError& err) {
                throw InputError("command line", {}, "--range",
                                 (v ? "at " + st.symbol() + " = " + num(*v) + " m: " : std::string("without obstacle: ")) +
                                     err.what());
            }
        }
        st.settings.budget = args.budget;
        st.settings.samplesPerPoint = args.samplesPerPoint;
        st.settings.bootstrapSeed = e.run.seed;
        try {
            planOptimize(st.settings);
        } catch (const std::invalid_argument& err) {
            throw InputError("command line", {}, "--budget", err.what());
        }
    } catch (const InputError& err) {
        std::fprintf(stderr, "error: %s\n", err.what());
        return kExitBadInput;
    }
    st.provenance = args.provenance;
    // What decides the numbers (not --jobs, --out or --quiet).
    st.commandLine = "hopperlab optimize " + e.sourcePath + " --over " + st.over + " --range " +
                     exact(st.settings.lo) + ":" + exact(st.settings.hi) + " --budget " +
                     std::to_string(st.settings.budget) + " --samples-per-point " +
                     std::to_string(st.settings.samplesPerPoint) + " --duration " + exact(e.run.duration) +
                     (args.angle ? " --angle " + exact(*args.angle) : std::string());
    try {
        Experiment proxy = e;
        proxy.scene = st.sceneAt(0.5 * (st.settings.lo + st.settings.hi));
        proxy.run.samples = st.settings.budget;
        if (const std::optional<int> stop = checkTime(proxy, st.jobs, args, quiet)) return *stop;
    } catch (const std::exception& err) {
        std::fprintf(stderr, "error: estimating the cost: %s\n", err.what());
        return kExitFailure;
    }
    outDir = args.outDir.empty() ? "out/" + e.name + "/optimize-" + st.over : args.outDir;
    // The folder is this search's before anything is written there; the
    // lock is held to the end.
    std::unique_ptr<OutputLock> lock;
    {
        std::error_code ec;
        fs::create_directories(outDir, ec);
        if (!ec) {
            try {
                lock = std::make_unique<OutputLock>(outDir, "optimize");
            } catch (const std::exception& err) {
                std::fprintf(stderr, "error: %s\n", err.what());
                return kExitBadInput;
            }
        }
        std::ofstream probe(fs::path(outDir) / ".hopperlab-write-test");
        if (ec || !probe) {
            std::fprintf(stderr, "error: %s: --out: cannot create or write the output folder%s\n", outDir.c_str(),
                         ec ? (": " + ec.message()).c_str() : "");
            return kExitBadInput;
        }
        probe.close();
        fs::remove(fs::path(outDir) / ".hopperlab-write-test", ec);
    }
    // A build or machine without the renderer still gets the numbers.
    bool withPlot = true;
    try {
        renderer();
    } catch (const std::exception& err) {
        withPlot = false;
        std::fprintf(stderr, "note: no plot (the renderer is not available: %s)\n", err.what());
    }

    const OptimizePlan plan = planOptimize(st.settings);
    if (!quiet)
        std::fprintf(stderr,
                     "%s: optimizing %s over [%s, %s] m at θ = %s°, %s: a budget of %d samples of %g s, %d per new "
                     "point, a grid of %d points, then zooming to %s m, on %d thread(s)\n",
                     e.name.c_str(), st.parameter->path, num(st.settings.lo).c_str(), num(st.settings.hi).c_str(),
                     num(e.scene.hopper.angleDeg).c_str(), st.fixedCaption().c_str(), st.settings.budget,
                     e.run.duration, st.settings.samplesPerPoint, plan.gridPoints, num(plan.resolution).c_str(),
                     st.jobs);

    const auto start = Clock::now();
    std::mutex mutex;
    int done = 0;
    double lastLine = 0.0;
    const bool tty = isatty(STDERR_FILENO);
    // Runs every sample of a round on the threads; a sample's seed depends
    // only on (run.seed, point, sample).
    const Evaluator evaluate = [&](const std::vector<EvaluationRequest>& requests) {
        struct Task {
            std::size_t request;
            int sample;
        };
        std::vector<Task> tasks;
        std::vector<std::vector<double>> out(requests.size());
        for (std::size_t i = 0; i < requests.size(); ++i) {
            std::string why;
            if (requests[i].value && !obstacleFits(e.scene, *st.parameter, *requests[i].value, &why))
                throw std::runtime_error("internal: the obstacle at " + num(*requests[i].value) + " m " + why);
            out[i].assign(requests[i].count, NAN);
            for (int s = 0; s < requests[i].count; ++s) tasks.push_back({i, requests[i].firstSample + s});
        }
        parallelFor(int(tasks.size()), st.jobs, [&](int t) {
            const EvaluationRequest& q = requests[tasks[t].request];
            const int sample = tasks[t].sample;
            SampleRecord rec;
            double flowrate = NAN;
            const auto t0 = Clock::now();
            try {
                const SampleResult r =
                    runSample(st.sceneAt(q.value), e.run, sampleSeed(e.run.seed, std::uint64_t(q.point), sample));
                rec.failed = r.failed;
                rec.failure = r.failure;
                if (!r.failed) flowrate = r.flowrate;
            } catch (const std::exception& ex) {
                rec.failed = true;
                rec.failure = ex.what();
            }
            rec.wallSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
            std::lock_guard<std::mutex> lock(mutex);
            out[tasks[t].request][sample - q.firstSample] = flowrate;
            st.records[{q.point, sample}] = rec;
            ++done;
            // In place on a terminal; in a log, a line every 10 s at most.
            const double wall = std::chrono::duration<double>(Clock::now() - start).count();
            if (!quiet && (tty || wall >= lastLine + 10.0)) {
                lastLine = wall;
                std::fprintf(stderr, "%ssamples %d/%d, %s, ETA %s%s", tty ? "\r" : "", done, st.settings.budget,
                             formatClock(wall).c_str(), formatClock(wall / done * (st.settings.budget - done)).c_str(),
                             tty ? "   " : "\n");
            }
        });
        return out;
    };
    // One line per round: the points that got samples in it.
    std::vector<std::size_t> seen;
    const auto onRound = [&](const OptimizeResult& r, const std::string& stage) {
        if (quiet) return;
        std::ostringstream line;
        line << (tty ? "\r" : "") << stage << ":";
        for (std::size_t k = 0; k < r.points.size(); ++k) {
            const EvaluatedPoint& p = r.points[k];
            if (k < seen.size() && seen[k] == p.flowrates.size()) continue;
            const MeanError m = p.flowrate();
            line << " " << (p.value ? st.symbol() + " = " + num(*p.value) : std::string("none")) << ": "
                 << fmt("%.2f", m.mean) << " +- " << fmt("%.2f", m.stderror) << " (" << p.flowrates.size() << ");";
        }
        seen.clear();
        for (const EvaluatedPoint& p : r.points) seen.push_back(p.flowrates.size());
        const double wall = std::chrono::duration<double>(Clock::now() - start).count();
        line << " " << r.samplesUsed << "/" << r.budget << " samples, " << formatClock(wall);
        std::fprintf(stderr, "%s\n", line.str().c_str());
    };
    OptimizeResult result;
    try {
        result = optimize(st.settings, evaluate, onRound);
    } catch (const std::exception& err) {
        std::fprintf(stderr, "\nerror: %s\n", err.what());
        return kExitFailure;
    }
    st.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    printSummary(stdout, st, result);
    try {
        const std::string h5 = (fs::path(outDir) / "optimize.h5").string();
        writeOptimizeFile(h5, st, result);
        std::printf("results: %s\n", h5.c_str());
        if (withPlot) {
            writePlot(outDir, st, result);
        }
        const std::string md = (fs::path(outDir) / "optimize.md").string();
        writeMarkdown(md, st, result, withPlot);
        std::printf("report: %s\n", md.c_str());
        if (withPlot) std::printf("figure: %s\n", (fs::path(outDir) / plotName(st)).string().c_str());
    } catch (const std::exception& err) {
        std::fprintf(stderr, "error: %s\n", err.what());
        return kExitFailure;
    }
    return kExitDone;
}

}  // namespace hopperlab
