#include "figures/RunReport.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "figures/Figures.h"
#include "figures/FrameCapture.h"
#include "experiment/OutputNames.h"
#include "execution/DurableFile.h"
#include "experiment/SceneParameters.h"
#include "results/Trajectory.h"
#include "experiment/ExperimentLoader.h"
#include "results/NumberText.h"

namespace hopperlab {

namespace fs = std::filesystem;

namespace {

std::string format(const char* pattern, ...) {
    char buf[1024];
    va_list args;
    va_start(args, pattern);
    std::vsnprintf(buf, sizeof buf, pattern, args);
    va_end(args);
    return buf;
}

std::string unitOf(const std::string& parameter) {
    const SceneParameter* p = findSceneParameter(parameter);
    return p ? (std::string(p->unit) == "deg" ? "deg" : p->unit) : "";
}

std::string symbolOf(const std::string& parameter) {
    const SceneParameter* p = findSceneParameter(parameter);
    return p ? p->symbol : parameter;
}

// Every local flowrate peak of every optimum curve, beside the global best.
void writeLocalPeaks(std::ostream& md, const std::vector<OptimumSummary>& optima) {
    bool any = false;
    for (const OptimumSummary& s : optima) any = any || !s.localPeaks.empty();
    if (!any) return;
    md << "\n## Local flowrate peaks\n\n"
          "Every point whose mean flowrate is above both its neighbours' (the ends of a scan are never peaks). "
          "Where: the vertex of the parabola through the three points; prominence: the height above the higher "
          "neighbour; errors: spread over "
       << kOptimumResamples
       << " bootstrap resamples. \"significant\": prominence above twice its error. \"beats\": the peak's "
          "flowrate exceeds no obstacle by more than the combined standard error. The peak is chosen from the "
          "samples that measure it, so its height is biased upward; re-measure it with fresh seeds.\n\n"
          "| group | over | held | where | Q at the peak (1/s) | prominence (1/s) | significant? | beats no obstacle? |\n"
          "|---|---|---|---|---|---|---|---|\n";
    for (const OptimumSummary& s : optima)
        for (const LocalPeak& p : s.localPeaks)
            md << "| " << s.group << " | " << symbolOf(s.parameter) << " | " << (s.held.empty() ? "-" : s.held)
               << " | " << withError(p.location, p.locationError, "%.3f") << " " << unitOf(s.parameter) << " | "
               << withError(p.value, p.valueError) << " | " << withError(p.prominence, p.prominenceError) << " | "
               << (p.significant() ? "yes" : "no") << " | " << (s.peakBeatsNoObstacle(p) ? "yes" : "no") << " |\n";
}

void writeOptima(std::ostream& md, const std::vector<OptimumSummary>& optima) {
    if (optima.empty()) return;
    md << "\n## Optimum obstacle\n\n"
          "Best flowrate: the maximum of a parabola through the best mean and up to two neighbours on each side "
          "(not the largest of the noisy means); its errors, and those of where it lies, are the spread over "
          << kOptimumResamples
          << " bootstrap resamples of the samples of every point. A/d is the aperture there. \"edge\": the best "
             "mean sits at an end of the scanned range, so the optimum may lie beyond it and the numbers are "
             "that end's. Without obstacle: mean +- standard error.\n\n"
             "| group | best over | held | points | Q without obstacle (1/s) | best Q (1/s) | optimum | A/d there "
             "| beats no obstacle? |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const OptimumSummary& s : optima) {
        md << "| " << s.group << " | " << symbolOf(s.parameter) << " | " << (s.held.empty() ? "-" : s.held) << " | "
           << s.points << " | " << withError(s.noObstacle, s.noObstacleError) << " | "
           << withError(s.best, s.bestError) << " | "
           << (s.points < 2 ? "- (one value scanned)"
                            : withError(s.location, s.locationError, "%.3f") + " " + unitOf(s.parameter) +
                                  (s.interior || !std::isfinite(s.best) ? "" : " (edge)"))
           << " | "
           << withError(s.apertureOverD, s.apertureOverDError) << " | " << (s.beatsNoObstacle() ? "yes" : "no")
           << " |\n";
    }
    // Several dimensions optimised for the same groups (a union of D and H
    // scans, say): side by side, one row per group, as the optimum figure.
    std::vector<std::string> parameters, groups;
    for (const OptimumSummary& s : optima) {
        if (std::find(parameters.begin(), parameters.end(), s.parameter) == parameters.end())
            parameters.push_back(s.parameter);
        if (std::find(groups.begin(), groups.end(), s.group) == groups.end()) groups.push_back(s.group);
    }
    if (parameters.size() < 2) return;
    md << "\nSide by side:\n\n| group | Q without obstacle (1/s) |";
    std::string rule = "|---|---|";
    for (const std::string& p : parameters) {
        const std::string sym = symbolOf(p);
        md << " best Q over " << sym << " (1/s) | optimal " << sym << " (" << unitOf(p) << ") | A/d there |";
        rule += "---|---|---|";
    }
    md << "\n" << rule << "\n";
    for (const std::string& g : groups) {
        std::string none = "-";
        std::string cells;
        for (const std::string& p : parameters) {
            const auto it = std::find_if(optima.begin(), optima.end(),
                                         [&](const OptimumSummary& s) { return s.group == g && s.parameter == p; });
            if (it == optima.end()) {
                cells += " - | - | - |";
                continue;
            }
            if (std::isfinite(it->noObstacle)) none = withError(it->noObstacle, it->noObstacleError);
            ((cells += ' ') += withError(it->best, it->bestError)) += " | ";
            cells += withError(it->location, it->locationError, "%.3f");
            if (!it->interior && std::isfinite(it->best)) cells += " (edge)";
            ((cells += " | ") += withError(it->apertureOverD, it->apertureOverDError)) += " |";
        }
        md << "| " << g << " | " << none << " |" << cells << "\n";
    }
}

// A breakpoint the data bound on both sides, with its error; one they do
// not bound is the fit's best guess only, and says so instead of quoting an
// error that is the distance to the end of the data.
std::string breakpointText(const PiecewiseLinearFit& f, std::size_t j) {
    if (f.breakpointResolved[j]) return withError(f.breakpoints[j], f.breakpointErrors[j], "%.3f");
    return format("%.3f (not resolved)", f.breakpoints[j]);
}

void writeZones(std::ostream& md, const std::vector<ZoneAnalysis>& zones) {
    for (const ZoneAnalysis& z : zones) {
        bool any = false;
        for (const auto* fits : {&z.velocity, &z.density})
            for (const ZoneFit& f : *fits) any = any || f.fit.ok;
        if (!any) continue;
        const std::string unit = unitOf(z.parameter);
        md << "\n## Zones of the neck band against " << axisLabelFor(z.parameter)
           << "\n\nContinuous three-zone linear fits with fitted breakpoints, one per curve of the band plot, "
              "weighted by 1/stderr^2 of the point means; breakpoint errors from the profile of chi^2 "
              "(a rise of max(1, chi^2/dof)); a breakpoint the rise does not bound on both sides within the "
              "data is not resolved.\n\n"
              "| group | quantity | breakpoints (" << unit << ") | slopes | points |\n|---|---|---|---|---|\n";
        for (const auto& [fits, name, slopeUnit] :
             {std::tuple{&z.velocity, "V", "m/s per " + unit}, std::tuple{&z.density, "rho", "1/m^2 per " + unit}})
            for (const ZoneFit& f : *fits) {
                if (!f.fit.ok) continue;
                std::string breaks, slopes;
                for (std::size_t j = 0; j < f.fit.breakpoints.size(); ++j)
                    breaks += (j ? ", " : "") + breakpointText(f.fit, j);
                for (std::size_t j = 0; j < f.fit.slopes.size(); ++j) slopes += (j ? ", " : "") + format("%.4g", f.fit.slopes[j]);
                md << "| " << (f.group.empty() ? "all points" : f.group) << " | " << name << " | " << breaks << " | "
                   << slopes << " " << slopeUnit << " | " << f.fit.points << " |\n";
            }
    }
}

void writeCriticalDensity(std::ostream& md, const VelocityDensityFit& vd) {
    const BandWindows& w = vd.windows;
    if (w.snapshots == 0) return;
    const PiecewiseLinearFit& f = vd.fit;
    md << "\n## Critical density\n\n";
    if (f.ok) {
        md << "Bilinear V(rho) through the " << vd.points << " points' time averages of the band (weighted by "
           << "their standard errors, rho from " << format("%.4g", vd.densityMin) << " to "
           << format("%.4g", vd.densityMax) << " 1/m^2): ";
        if (f.breakpointResolved[0])
            md << "rho_c = " << withError(f.breakpoints[0], f.breakpointErrors[0], "%.3f")
               << " 1/m^2 (error from the profile of the residuals)";
        else
            md << "rho_c is not resolved. The best break, at " << format("%.3f", f.breakpoints[0])
               << " 1/m^2, is not bounded on both sides: on one side the residuals stay within the threshold of "
                  "their minimum up to the end of the data, so the data pin no break down";
        md << ", slopes " << format("%.4g", f.slopes[0]) << " and " << format("%.4g", f.slopes[1]) << " m^3/s.";
    } else {
        md << "No critical density: the bilinear V(rho) is fitted through the points' time averages, as a scan "
              "over D traces it (the published Fig. 4(d)), and needs "
           << kVelocityDensityMinPoints << " points with band data; this run has " << vd.points << ".";
    }
    md << " The figure's cloud is of " << w.windows.size() << " windowed averages (" << format("%.2g", w.seconds)
       << " s of one sample each): a single snapshot counts whole discs, so its density takes only multiples "
          "of 1/(band area), and the windows average that counting away. Of "
       << w.snapshots << " band snapshots, " << w.emptySnapshots
       << " found no disc in the band: they count as density 0 in their window and give it no velocity.\n";
}

// Points whose flowrate drifted over the window, first: their numbers
// below are not those of a steady flow.
void writeSteadiness(std::ostream& md, const Experiment& e, const std::vector<SteadinessCheck>& checks) {
    std::vector<const SteadinessCheck*> drifting;
    for (const SteadinessCheck& c : checks)
        if (c.drifts()) drifting.push_back(&c);
    if (drifting.empty()) return;
    md << "\n## Not steady\n\nAt " << drifting.size() << " of " << checks.size()
       << " point(s) the flowrate of the measured window's second half differs from its first by more than "
       << kSteadinessSigmas << " standard errors (paired per sample, from the discharge curve N(t)): the flow "
          "was still changing, most often because run.warmup is too short. Their flowrates are not those of a "
          "steady flow.\n\n| point | first half (1/s) | second half (1/s) | difference (1/s) |\n|---|---|---|---|\n";
    for (const SteadinessCheck* c : drifting) {
        std::string label = pointCaption(e, c->point);
        if (label.empty()) label = "base scene";
        md << format("| %s | %.2f | %.2f | %+.2f +- %.2f |\n", label.c_str(), c->firstHalf, c->secondHalf,
                     c->difference, c->stderror);
    }
}

void writeFigures(std::ostream& md, const Experiment& e, const std::vector<std::string>& given,
                  const std::string& outDir) {
    std::vector<std::string> figures = given;
    const std::vector<std::pair<std::string, std::string>> frames = snapshotFigureNames(e);
    // `hopperlab plot` redraws the plots only: keep the frames a run left here.
    const bool framesGiven = std::any_of(given.begin(), given.end(), [](const std::string& f) {
        return f.rfind("snapshots/", 0) == 0 || f.rfind("panel_", 0) == 0;
    });
    if (!framesGiven)
        for (const auto& [name, caption] : frames)
            if (fs::exists(fs::path(outDir) / name)) figures.push_back(name);
    if (figures.empty()) return;
    // The same order whether `run` or `plot` wrote them: panels, plots, snapshots.
    std::stable_partition(figures.begin(), figures.end(), [](const std::string& f) { return f.rfind("panel_", 0) == 0; });
    auto captionOf = [&](const std::string& name) {
        for (const auto& [file, caption] : frames)
            if (file == name) return caption;
        return plotCaption(e, name);
    };
    md << "\n## Figures\n\n";
    std::vector<std::string> snapshots;
    for (const std::string& f : figures) {
        if (f.rfind("snapshots/", 0) == 0) {
            snapshots.push_back(f);
            continue;
        }
        const std::string caption = captionOf(f);
        md << "### " << f << "\n\n" << (caption.empty() ? "" : caption + "\n\n") << "![" << f << "](" << f << ")\n\n";
    }
    if (snapshots.empty()) return;
    md << "### Snapshots\n\n" << snapshots.size()
       << " frame(s), discs coloured by speed with one scale for the whole run:\n\n";
    for (const std::string& f : snapshots) {
        const std::string caption = captionOf(f);
        md << "- [" << (caption.empty() ? f : caption) << "](" << f << ")\n";
    }
}

// The trajectory files of outputs.trajectory that are in the folder (run
// writes them before the report; plot finds the run's), one line each.
void writeTrajectories(std::ostream& md, const Experiment& e, const std::string& outDir) {
    const auto& t = e.outputs.trajectory;
    if (!t) return;
    std::vector<std::pair<std::string, std::string>> found;  // file, point label
    for (const auto& [point, sample] : t->tasks(e.pointCount())) {
        const std::string file = trajectoryPath(e, point, sample);
        if (fs::exists(fs::path(outDir) / file))
            found.emplace_back(file, e.pointLabel(point) + ", sample " +
                                         std::to_string(trajectoryNameOf(e, point, sample).sample));
    }
    if (found.empty()) return;
    md << "\n## Trajectories\n\n" << found.size() << " file(s), " << trajectoryFormatName(t->format)
       << ", every disc every " << format("%g", t->every) << " s (experiments/README.md, \"Trajectories\"):\n\n";
    for (const auto& [file, label] : found) md << "- [" << label << "](" << file << ")\n";
}

// What the run cost, from results.h5 (nothing for files without timing):
// the wall time of the command that completed it, and the samples' own time.
void writeCost(std::ostringstream& md, const StoredResults& r) {
    const SampleTime t = sampleTime(r.sampleWallSeconds);
    if (!std::isfinite(r.wallSeconds) || t.timed == 0) return;
    md << "\n## Cost\n\n"
       << format("%.1f s of wall time on %d thread(s), the command that completed results.h5 (a resumed run counts "
                 "only its own part); %.1f s of sample time on one thread in all, %.2f s per %g s sample (warm-up "
                 "included).\n",
                 r.wallSeconds, r.jobs, t.seconds, t.perSample(), r.experiment.run.duration);
}

}  // namespace

std::string writeRunReport(const StoredResults& r, const std::vector<std::string>& figures, const std::string& outDir) {
    return writeRunReport(r, analyzeResults(r), figures, outDir);
}

std::string writeRunReport(const StoredResults& r, const ResultsAnalysis& a, const std::vector<std::string>& figures,
                           const std::string& outDir) {
    const Experiment& e = r.experiment;
    std::ostringstream md;
    md << "# " << e.name << "\n\n";
    md << r.points << " point(s) x " << r.samples << " sample(s) of " << e.run.duration << " s (warm-up "
       << e.run.warmup << " s), dt = " << (e.dtAuto ? "t_c * " + std::to_string(e.run.dtFraction) : std::to_string(e.run.dt))
       << ", seed " << e.run.seed << ". Errors are standard errors over samples unless said. The numbers below are "
          "also in results.h5 under /analysis.\n";
    if (const std::vector<int> none = pointsWithoutValidSample(r); !none.empty()) {
        md << "\n## Points without a valid sample\n\n" << noValidSampleNote(r)
           << ": every sample failed there (the run's table and results.h5 give each failure), so they are "
              "missing from the figures and fits, and their rows below show \"-\".\n\n";
        for (int k : none) {
            const std::string label = pointCaption(e, k);
            md << "- " << (label.empty() ? "base scene" : label) << "\n";
        }
    }
    writeSteadiness(md, e, a.steadiness);
    writeOptima(md, a.optima);
    writeLocalPeaks(md, a.optima);
    writeZones(md, a.zones);
    writeCriticalDensity(md, a.velocityDensity);
    writeFigures(md, e, figures, outDir);
    writeTrajectories(md, e, outDir);
    writeCost(md, r);
    md << "\n## Flowrate per point\n\n| point | A/d | Q (1/s) | J = rho V W (1/s) | rho (1/m^2) | V (m/s) |\n"
          "|---|---|---|---|---|---|\n";
    for (int k = 0; k < r.points; ++k) {
        std::string label = pointCaption(e, k);
        if (label.empty()) label = "base scene";
        md << format("| %s | %.2f | %s | %.2f | %.2f | %.2f |\n", label.c_str(), r.apertureOverD[k],
                     withError(r.flowrateMean[k], r.flowrateStderr[k]).c_str(), r.hydrodynamicFlowrate[k],
                     r.bandDensityMean[k], r.bandVelocityMean[k]);
    }
    writeFileReplacing((fs::path(outDir) / "report.md").string(), md.str());
    return "report.md";
}

}  // namespace hopperlab
