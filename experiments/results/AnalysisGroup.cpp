#include "results/AnalysisGroup.h"

#include <cmath>
#include <string>
#include <vector>

#include "results/Hdf5Writing.h"
#include "experiment/SceneParameters.h"

namespace hopperlab {

namespace {

using namespace hdf5;

// "m/s per m" for a slope of V against D; "m/s" against a unitless x.
std::string perUnitOf(const std::string& quantityUnit, const std::string& parameter) {
    const SceneParameter* p = findSceneParameter(parameter);
    const std::string unit = p ? p->unit : "";
    return unit.empty() ? quantityUnit : quantityUnit + " per " + unit;
}

// /analysis/local_peaks: one row per local maximum of every optimum curve,
// the row of /analysis/optimum it belongs to in `optimum`.
void writeLocalPeaks(hid_t file, const ResultsAnalysis& a) {
    struct PeakRow {
        long long optimum;
        LocalPeak peak;
        bool beats;
    };
    std::vector<PeakRow> rows;
    for (std::size_t k = 0; k < a.optima.size(); ++k)
        for (const LocalPeak& p : a.optima[k].localPeaks)
            rows.push_back({(long long)k, p, a.optima[k].peakBeatsNoObstacle(p)});
    auto of = [&rows](auto member) {
        return column<double>(rows, [member](const PeakRow& r) { return r.peak.*member; });
    };
    const std::string at = "/analysis/local_peaks";
    const Dim peak = indexScale(file, at + "/peak", rows.size(), "the local peak (0-based)");
    integers(file, at + "/optimum", {peak}, column<long long>(rows, &PeakRow::optimum), "1",
             "the row of /analysis/optimum (the curve) this peak lies on");
    doubles(file, at + "/value", {peak}, of(&LocalPeak::location), "m",
            "where the peak lies: the vertex of the parabola through it and its two neighbours");
    doubles(file, at + "/value_stderr", {peak}, of(&LocalPeak::locationError), "m",
            "its spread over bootstrap resamples of the samples");
    doubles(file, at + "/flowrate", {peak}, of(&LocalPeak::value), "1/s", "the peak point's mean flowrate");
    doubles(file, at + "/flowrate_stderr", {peak}, of(&LocalPeak::valueError), "1/s",
            "its spread over bootstrap resamples");
    doubles(file, at + "/prominence", {peak}, of(&LocalPeak::prominence), "1/s",
            "height above the higher of its two neighbours");
    doubles(file, at + "/prominence_stderr", {peak}, of(&LocalPeak::prominenceError), "1/s",
            "its spread over bootstrap resamples");
    flags(file, at + "/significant", {peak}, column<bool>(rows, [](const PeakRow& r) { return r.peak.significant(); }),
          "significant", "1: prominence above twice its error");
    flags(file, at + "/beats_none", {peak}, column<bool>(rows, &PeakRow::beats), "beats_none",
          "1: the peak's flowrate exceeds the no-obstacle one by more than the combined standard error");
    groupDescription(file, at, "every local maximum of the flowrate along each optimum curve (a point above both "
                               "neighbours; the ends are never peaks), chosen from the same samples that measure it");
}

}  // namespace

void writeAnalysisGroup(hid_t file, const ResultsAnalysis& a) {
    // Every row's value of each swept parameter, from the rows' `shared`.
    using Shared = const std::vector<double>*;
    auto sweepColumns = [&](const std::string& at, const Dim& row, const std::vector<Shared>& shared) {
        for (std::size_t i = 0; i < a.parameters.size(); ++i) {
            doubles(file, at + "/sweep/" + a.parameters[i], {row},
                    column<double>(shared, [i](Shared s) { return (*s)[i]; }), unitOf(a.parameters[i]).c_str(),
                    "the value of this swept parameter that every point of the row shares; NaN for the parameter "
                    "optimised or fitted against, one that varies, or no obstacle");
        }
    };
    {
        Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property");
        Handle group(H5Gcreate2(file, "/analysis", lcpl.id, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "/analysis");
        stringAttribute(group.id, "description",
                        "fits and optima computed from this file's data (hopperlab's analyzeResults, the numbers "
                        "of report.md and the plots), as the run wrote them; 'hopperlab plot' recomputes them for its figures "
                        "without rewriting them");
    }
    if (!a.optima.empty()) {
        const std::string at = "/analysis/optimum";
        const Dim row = indexScale(file, at + "/row", a.optima.size(), "the group of points (0-based)");
        const std::vector<OptimumSummary>& o = a.optima;
        strings(file, at + "/group", {row}, column<std::string>(o, &OptimumSummary::group),
                "the other swept values of the row's points");
        strings(file, at + "/parameter", {row}, column<std::string>(o, &OptimumSummary::parameter),
                "the obstacle dimension the best flowrate is taken over");
        strings(file, at + "/held", {row}, column<std::string>(o, &OptimumSummary::held),
                "the other obstacle dimension, held at this value (empty: it varies)");
        sweepColumns(at, row, column<Shared>(o, [](const OptimumSummary& r) { return &r.shared; }));
        doubles(file, at + "/value", {row}, column<double>(o, &OptimumSummary::location), "m",
                "where the best flowrate lies: the vertex of a parabola through the best mean and up to two neighbours on each side");
        doubles(file, at + "/value_stderr", {row}, column<double>(o, &OptimumSummary::locationError), "m",
                "standard deviation of that location over bootstrap resamples of the samples");
        doubles(file, at + "/flowrate", {row}, column<double>(o, &OptimumSummary::best), "1/s",
                "the best flowrate: the parabola's maximum");
        doubles(file, at + "/flowrate_stderr", {row}, column<double>(o, &OptimumSummary::bestError), "1/s",
                "standard deviation of the best flowrate over bootstrap resamples of the samples");
        doubles(file, at + "/none_flowrate", {row}, column<double>(o, &OptimumSummary::noObstacle), "1/s",
                "mean flowrate without obstacle for the same other values (NaN: not swept)");
        doubles(file, at + "/none_flowrate_stderr", {row}, column<double>(o, &OptimumSummary::noObstacleError), "1/s",
                "its standard error");
        doubles(file, at + "/aperture_over_d", {row}, column<double>(o, &OptimumSummary::apertureOverD), "1",
                "aperture A/d at the optimum");
        doubles(file, at + "/aperture_over_d_stderr", {row}, column<double>(o, &OptimumSummary::apertureOverDError), "1",
                "A/d across the optimum's +- its error, halved");
        flags(file, at + "/interior", {row}, column<bool>(o, &OptimumSummary::interior), "interior",
              "1: the best mean lies inside the scanned range; 0: at an end (the optimum may lie beyond it)");
        flags(file, at + "/beats_none", {row}, column<bool>(o, &OptimumSummary::beatsNoObstacle), "beats_none",
              "1: the best flowrate exceeds the no-obstacle one by more than the combined error");
        integers(file, at + "/points", {row}, column<long long>(o, &OptimumSummary::points), "1",
                 "obstacle points the optimum is taken over");
        groupDescription(file, at, "the best flowrate over an obstacle dimension, one row per group of points; "
                                   "errors from " + std::to_string(kOptimumResamples) + " bootstrap resamples of the samples");
        writeLocalPeaks(file, a);
    }
    for (const ZoneAnalysis& z : a.zones)
        for (const auto& [fits, name, unit] : {std::tuple{&z.velocity, "velocity", "m/s"}, std::tuple{&z.density, "density", "1/m^2"}}) {
            std::vector<const ZoneFit*> ok;
            for (const ZoneFit& f : *fits)
                if (f.fit.ok) ok.push_back(&f);
            if (ok.empty()) continue;
            const std::string at = "/analysis/zones/" + z.parameter + "/" + name;
            const hsize_t B = kBandBreakpoints;
            const Dim row = indexScale(file, at + "/row", ok.size(), "the curve (0-based)");
            const Dim breakpoint = indexScale(file, at + "/breakpoint", B, "the zone boundary (0-based, ascending)");
            const Dim zone = indexScale(file, at + "/zone", B + 1, "the zone (0-based, from low x)");
            const SceneParameter* x = findSceneParameter(z.parameter);
            const std::string xUnit = x ? x->unit : "";
            // Row-major [curve][breakpoint] and [curve][zone].
            std::vector<double> breaks, breakErrors, slopes;
            std::vector<bool> breakResolved;
            for (const ZoneFit* f : ok) {
                for (hsize_t j = 0; j < B; ++j) {
                    breaks.push_back(f->fit.breakpoints[j]);
                    breakErrors.push_back(f->fit.breakpointErrors[j]);
                    breakResolved.push_back(f->fit.breakpointResolved[j]);
                }
                for (double slope : f->fit.slopes) slopes.push_back(slope);
            }
            strings(file, at + "/group", {row}, column<std::string>(ok, &ZoneFit::group),
                    "the other swept values of the curve's points");
            sweepColumns(at, row, column<Shared>(ok, [](const ZoneFit* f) { return &f->shared; }));
            doubles(file, at + "/breakpoints", {row, breakpoint}, breaks, xUnit.c_str(), "the fitted zone boundaries, ascending");
            doubles(file, at + "/breakpoint_stderr", {row, breakpoint}, breakErrors, xUnit.c_str(),
                    "half-width of the interval where chi^2 rises by max(1, chi^2/dof), the other breakpoint held");
            flags(file, at + "/breakpoint_resolved", {row, breakpoint}, breakResolved, "resolved",
                  "1: chi^2 rises by max(1, chi^2/dof) on both sides within the data; 0: on one side it does not");
            doubles(file, at + "/slopes", {row, zone}, slopes, perUnitOf(unit, z.parameter).c_str(), "slope of each zone");
            doubles(file, at + "/intercept", {row}, column<double>(ok, [](const ZoneFit* f) { return f->fit.intercept; }),
                    unit, "the first zone's line at x = 0");
            integers(file, at + "/points", {row}, column<long long>(ok, [](const ZoneFit* f) { return f->fit.points; }),
                     "1", "points fitted");
            doubles(file, at + "/chi2", {row},
                    column<double>(ok, [](const ZoneFit* f) { return f->fit.residualSumOfSquares; }), "1",
                    "weighted residual sum of squares");
            groupDescription(file, at, std::string("continuous three-zone linear fit of the band ") + name + " against " +
                                           z.parameter + ", weights 1/stderr^2, one row per curve of the band plot");
        }
    if (!a.steadiness.empty()) {
        const std::string at = "/analysis/steadiness";
        const Dim point{hsize_t(a.steadiness.size()), "/point"};
        const std::vector<SteadinessCheck>& c = a.steadiness;
        doubles(file, at + "/first_half", {point}, column<double>(c, &SteadinessCheck::firstHalf), "1/s",
                "mean flowrate over the first half of the measured window");
        doubles(file, at + "/second_half", {point}, column<double>(c, &SteadinessCheck::secondHalf), "1/s",
                "mean flowrate over its second half");
        doubles(file, at + "/difference", {point}, column<double>(c, &SteadinessCheck::difference), "1/s",
                "second half - first half, mean over samples");
        doubles(file, at + "/difference_stderr", {point}, column<double>(c, &SteadinessCheck::stderror), "1/s",
                "its standard error over the samples (NaN: fewer than 2 samples)");
        integers(file, at + "/samples", {point}, column<long long>(c, &SteadinessCheck::samples), "1",
                 "samples with a whole discharge curve");
        flags(file, at + "/drifts", {point}, column<bool>(c, &SteadinessCheck::drifts), "drifts",
              "1: the difference exceeds 3 standard errors (not steady; a longer run.warmup may help)");
        groupDescription(file, at, "whether each point flowed steadily: the flowrate of the window's two halves "
                                   "from the discharge curve /samples/refills, paired per sample");
    }
    const BandWindows& w = a.velocityDensity.windows;
    if (w.snapshots > 0) {
        const std::string at = "/analysis/velocity_density";
        integers(file, at + "/snapshots", {}, {(long long)w.snapshots}, "1", "band snapshots taken (all points)");
        integers(file, at + "/empty_snapshots", {}, {(long long)w.emptySnapshots}, "1",
                 "of them, with no disc in the band: density 0 in a window's mean, no velocity");
        integers(file, at + "/windows", {}, {(long long)w.windows.size()}, "1",
                 "windowed averages of the band drawn in velocity_density.png (all points)");
        doubles(file, at + "/window_seconds", {}, {w.seconds}, "s",
                "length of a window: this many seconds of consecutive band snapshots of one sample");
        integers(file, at + "/points", {}, {(long long)a.velocityDensity.points}, "1",
                 "points' time averages the bilinear V(rho) is fitted to (it needs 4)");
        groupDescription(file, at, "the band's V against rho: the bilinear V(rho) through the points' time "
                                   "averages and its breakpoint, the critical density (present where 4 or more "
                                   "points have band data); the windowed averages behind the figure's cloud");
    }
    const PiecewiseLinearFit& vd = a.velocityDensity.fit;
    if (vd.ok) {
        const std::string at = "/analysis/velocity_density";
        doubles(file, at + "/critical_density", {}, {vd.breakpoints[0]}, "1/m^2", "breakpoint of the bilinear V(rho)");
        doubles(file, at + "/critical_density_stderr", {}, {vd.breakpointErrors[0]}, "1/m^2",
                "half-width of the interval where the weighted residuals rise by their value per degree of freedom");
        flags(file, at + "/critical_density_resolved", {}, {bool(vd.breakpointResolved[0])}, "resolved",
              "1: the residuals rise by that threshold on both sides within the data; 0: on one side they do not, "
              "and the breakpoint is not a measured critical density");
        const Dim side = indexScale(file, at + "/side", 2, "0: below the critical density, 1: above it");
        const Dim bound = indexScale(file, at + "/bound", 2, "0: the lower end, 1: the upper end");
        doubles(file, at + "/slopes", {side}, vd.slopes, "m^3/s", "slope of V against rho below and above the critical density");
        doubles(file, at + "/intercept", {}, {vd.intercept}, "m/s", "V at rho = 0 on the first line");
        doubles(file, at + "/density_range", {bound}, {a.velocityDensity.densityMin, a.velocityDensity.densityMax}, "1/m^2",
                "the range of the points' rho fitted over");
    }
}

}  // namespace hopperlab
