#include "figures/OptimizeFigures.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "execution/DurableFile.h"
#include "execution/Runner.h"
#include "figures/PlotWriter.h"
#include "render/RenderApi.h"
#include "results/NumberText.h"

namespace hopperlab {

namespace fs = std::filesystem;

static void printTable(std::FILE* out, const OptimizeStudy& st, const OptimizeResult& r) {
    std::fprintf(out, "%-18s %9s %7s %18s %8s\n", "stage", (st.symbol() + " (m)").c_str(), "A/d", "Q (1/s)",
                 "samples");
    for (int k : tableOrder(r)) {
        const EvaluatedPoint& p = r.points[k];
        const MeanError m = p.flowrate();
        char q[48];
        std::snprintf(q, sizeof q, "%.2f +- %.2f", m.mean, m.stderror);
        std::fprintf(out, "%-18s %9s %7.2f %18s %8zu%s\n", p.stage.c_str(), p.value ? shortNumber(*p.value).c_str() : "none",
                     st.apertureOverD(p.value), q, p.flowrates.size(), k == r.best ? "  <- best" : "");
    }
}

void printOptimizeSummary(std::FILE* out, const OptimizeStudy& st, const OptimizeResult& r) {
    printTable(out, st, r);
    const PeakEstimate& pk = r.peak;
    if (pk.ok)
        std::fprintf(out, "fitted optimum: %s = %s +- %.2g m, Q = %.2f +- %.2f 1/s (parabola through the best mean "
                          "and its neighbours, bootstrap over samples)%s\n",
                     st.symbol().c_str(), shortNumber(pk.location).c_str(), pk.locationError, pk.value, pk.valueError,
                     r.interior ? "" : "; at the end of the range: the optimum may lie beyond (a wider --range)");
    const MeanError all = r.points[r.best].flowrate();
    std::fprintf(out,
                 "best obstacle:  %s = %s m, Q = %.2f +- %.2f 1/s over its %d confirmation samples (fresh, not the "
                 "ones that chose it; all %d there: %.2f +- %.2f)\n",
                 st.symbol().c_str(), shortNumber(*r.points[r.best].value).c_str(), r.bestFlowrate.mean,
                 r.bestFlowrate.stderror, r.bestFlowrate.count, all.count, all.mean, all.stderror);
    std::fprintf(out, "no obstacle:    Q = %.2f +- %.2f 1/s over %d samples\n", r.referenceFlowrate.mean,
                 r.referenceFlowrate.stderror, r.referenceFlowrate.count);
    std::fprintf(out, "difference:     %.2f +- %.2f 1/s (combined standard error sqrt(se1^2 + se2^2))\n",
                 r.verdict.difference, r.verdict.combinedError);
    std::fprintf(out, "samples used:   %d of a budget of %d, %.1f s wall on %d thread(s)\n", r.samplesUsed, r.budget,
                 st.wallSeconds, st.jobs);
    std::fprintf(out, "verdict: %s\n", verdictLine(st, r).c_str());
}

OptimizeRoundLines::OptimizeRoundLines(const OptimizeStudy& study, bool quiet)
    : st_(study), quiet_(quiet), tty_(isatty(STDERR_FILENO)) {}

void OptimizeRoundLines::operator()(const OptimizeResult& r, const std::string& stage) {
    if (quiet_) return;
    std::ostringstream line;
    line << (tty_ ? "\r" : "") << stage << ":";
    char q[64];
    for (std::size_t k = 0; k < r.points.size(); ++k) {
        const EvaluatedPoint& p = r.points[k];
        if (k < seen_.size() && seen_[k] == p.flowrates.size()) continue;
        const MeanError m = p.flowrate();
        std::snprintf(q, sizeof q, "%.2f +- %.2f", m.mean, m.stderror);
        line << " " << (p.value ? st_.symbol() + " = " + shortNumber(*p.value) : std::string("none")) << ": " << q
             << " (" << p.flowrates.size() << ");";
    }
    seen_.clear();
    for (const EvaluatedPoint& p : r.points) seen_.push_back(p.flowrates.size());
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    line << " " << r.samplesUsed << "/" << r.budget << " samples, " << formatClock(wall);
    std::fprintf(stderr, "%s\n", line.str().c_str());
}

std::string optimizePlotName(const OptimizeStudy& st) { return "flowrate_vs_obstacle_" + st.over + ".png"; }

void writeOptimizePlot(const std::string& outDir, const OptimizeStudy& st, const OptimizeResult& r) {
    using namespace render;
    PlotSpec spec;
    spec.width = 1100;
    spec.height = 720;
    const Experiment& e = st.experiment;
    spec.title = "Flowrate against obstacle " + st.over + ", θ = " + shortNumber(e.scene.hopper.angleDeg) + "°, " +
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
    best.label = "best, " + st.symbol() + " = " + shortNumber(*r.points[r.best].value) + " m: " +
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
    PlotWriter(outDir, "").save(spec, optimizePlotName(st));
}

void writeOptimizeReport(const std::string& path, const OptimizeStudy& st, const OptimizeResult& r, bool withPlot) {
    const Experiment& e = st.experiment;
    const SceneDef& s = e.scene;
    std::ostringstream md;
    md << "# Optimum obstacle " << st.over << ": " << e.name << "\n\n";
    md << "`" << st.commandLine << "`\n\n";
    md << "Scene: θ = " << shortNumber(s.hopper.angleDeg) << "°, neck W = " << shortNumber(s.hopper.neckWidth) << " m, "
       << st.fixedCaption() << ", N = " << s.particles.count << " discs of d = " << shortNumber(s.particles.diameter)
       << " m; samples of " << shortNumber(e.run.duration) << " s (" << shortNumber(e.run.warmup) << " s warm-up), seed "
       << e.run.seed << ".\n\n";
    md << "Search: " << st.symbol() << " in [" << shortNumber(st.settings.lo) << ", " << shortNumber(st.settings.hi)
       << "] m, a budget of " << r.budget << " samples (" << r.samplesUsed << " used), "
       << st.settings.samplesPerPoint << " per new point: a grid of " << r.plan.gridPoints << " points, "
       << r.refinements << " zoom round(s) down to a resolution of " << shortNumber(r.plan.resolution) << " m, "
       << r.sharpenings << " round(s) adding samples to the best point and its neighbours, then the fitted optimum "
       << "and no obstacle with half of what was left each (" << r.plan.reserve << " or more samples reserved).\n\n";
    md << "| stage | " << st.symbol() << " (m) | A/d | Q (1/s) | samples |\n|---|---|---|---|---|\n";
    for (int k : tableOrder(r)) {
        const EvaluatedPoint& p = r.points[k];
        const MeanError m = p.flowrate();
        char row[200];
        std::snprintf(row, sizeof row, "| %s | %s | %.2f | %.2f +- %.2f | %zu |\n",
                      (p.stage + (k == r.best ? " (best)" : "")).c_str(), p.value ? shortNumber(*p.value).c_str() : "none",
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
                  st.symbol().c_str(), shortNumber(*r.points[r.best].value).c_str(), r.bestFlowrate.mean,
                  r.bestFlowrate.stderror, r.bestFlowrate.count);
    md << line;
    std::snprintf(line, sizeof line, "| no obstacle | %.2f +- %.2f | %d |\n", r.referenceFlowrate.mean,
                  r.referenceFlowrate.stderror, r.referenceFlowrate.count);
    md << line;
    std::snprintf(line, sizeof line, "| difference (combined standard error) | %.2f +- %.2f (%.1f standard errors) | |\n\n",
                  r.verdict.difference, r.verdict.combinedError, r.verdict.sigmas);
    md << line;
    md << "**Verdict:** " << verdictLine(st, r) << ".\n\n";
    if (withPlot) md << "![flowrate against " << st.over << "](" << optimizePlotName(st) << ")\n\n";
    std::snprintf(line, sizeof line, "Wall time: %.1f s on %d thread(s).\n", st.wallSeconds, st.jobs);
    md << line;
    writeFileReplacing(path, md.str());
}

}  // namespace hopperlab
