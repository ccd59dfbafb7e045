#include "figures/Report.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "results/Statistics.h"

namespace hopperlab {

void printSummaryTable(std::FILE* out, const Experiment& e, const ExperimentResult& r) {
    std::size_t width = 5;
    for (const PointResult& p : r.points) width = std::max(width, p.label.size());
    std::fprintf(out, "%-*s  %6s  %16s  %8s  %7s  %9s\n", int(width), "point", "A/d", "Q (1/s)",
                 "J (1/s)", "samples", "wall (s)");
    double worstError = 0.0;
    SampleTime t;
    std::vector<MeanError> flowrates;  // per point, for the samples a tighter error would take
    for (const PointResult& p : r.points) {
        const PointSummary s = summarize(p.samples, p.scene.hopper.neckWidth);
        flowrates.push_back(s.flowrate);
        char q[64];
        if (std::isfinite(s.flowrate.stderror))
            std::snprintf(q, sizeof q, "%.2f +- %.2f", s.flowrate.mean, s.flowrate.stderror);
        else  // one valid sample: no error bar to give
            std::snprintf(q, sizeof q, "%.2f", s.flowrate.mean);
        char used[32];
        std::snprintf(used, sizeof used, "%d%s", s.flowrate.count,
                      s.failed ? (" (" + std::to_string(s.failed) + " failed)").c_str() : "");
        std::fprintf(out, "%-*s  %6.2f  %16s  %8.2f  %7s  %9.1f\n", int(width), p.label.c_str(),
                     p.aperture / p.scene.particles.diameter, q, s.hydrodynamicFlowrate, used,
                     s.time.seconds);
        t += s.time;
        if (std::isfinite(s.flowrate.stderror)) worstError = std::max(worstError, s.flowrate.stderror);
        for (std::size_t k = 0; k < p.samples.size(); ++k)
            if (p.samples[k].failed)
                std::fprintf(out, "  sample %zu failed: %s\n", k, p.samples[k].failure.c_str());
    }
    std::fprintf(out, "cost: %.1f s wall on %d thread(s), %.1f s of sample time (%.2f s per %g s sample)\n",
                 r.wallSeconds, r.jobs, t.seconds, t.perSample(), e.run.duration);
    // How many samples a tighter error bar would take (error ~ 1/sqrt(samples)).
    if (worstError > 0.0) {
        for (double target : {1.0, 0.5}) {
            if (target >= worstError) continue;
            int needed = 0;
            for (const MeanError& q : flowrates) needed = std::max(needed, samplesForError(q, target));
            std::fprintf(out, "for a standard error of %.1f/s at every point: ~%d samples per point (~%.0f s of sample time)\n",
                         target, needed, needed * double(r.points.size()) * t.perSample());
        }
    }
}

}  // namespace hopperlab
