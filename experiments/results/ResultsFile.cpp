#include "results/ResultsFile.h"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "results/Analysis.h"
#include "results/Hdf5Writing.h"
#include "experiment/ExperimentLoader.h"
#include "sim/Probes.h"
#include "experiment/SceneParameters.h"

namespace hopperlab {

namespace {

using namespace hdf5;

// What readers may rely on; bumped when a path or type changes (experiments/README.md, "Results file").
constexpr long long kResultsFormatVersion = 2;

// "m/s per m" for a slope of V against D; "m/s" against a unitless x.
std::string perUnitOf(const std::string& quantityUnit, const std::string& parameter) {
    const SceneParameter* p = findSceneParameter(parameter);
    const std::string unit = p ? p->unit : "";
    return unit.empty() ? quantityUnit : quantityUnit + " per " + unit;
}

// /analysis/local_peaks: one row per local maximum of every optimum curve,
// the row of /analysis/optimum it belongs to in `optimum`.
void writeLocalPeaks(hid_t file, const ResultsAnalysis& a) {
    std::vector<double> row, location, locationError, value, valueError, prominence, prominenceError, significant,
        beats;
    for (std::size_t k = 0; k < a.optima.size(); ++k)
        for (const LocalPeak& p : a.optima[k].localPeaks) {
            row.push_back(double(k));
            location.push_back(p.location);
            locationError.push_back(p.locationError);
            value.push_back(p.value);
            valueError.push_back(p.valueError);
            prominence.push_back(p.prominence);
            prominenceError.push_back(p.prominenceError);
            significant.push_back(p.significant() ? 1.0 : 0.0);
            beats.push_back(a.optima[k].peakBeatsNoObstacle(p) ? 1.0 : 0.0);
        }
    const std::string at = "/analysis/local_peaks";
    const Dim peak = indexScale(file, at + "/peak", row.size(), "the local peak (0-based)");
    integers(file, at + "/optimum", {peak}, std::vector<long long>(row.begin(), row.end()), "1",
             "the row of /analysis/optimum (the curve) this peak lies on");
    doubles(file, at + "/value", {peak}, location, "m", "where the peak lies: the vertex of the parabola through it and its two neighbours");
    doubles(file, at + "/value_stderr", {peak}, locationError, "m", "its spread over bootstrap resamples of the samples");
    doubles(file, at + "/flowrate", {peak}, value, "1/s", "the peak point's mean flowrate");
    doubles(file, at + "/flowrate_stderr", {peak}, valueError, "1/s", "its spread over bootstrap resamples");
    doubles(file, at + "/prominence", {peak}, prominence, "1/s", "height above the higher of its two neighbours");
    doubles(file, at + "/prominence_stderr", {peak}, prominenceError, "1/s", "its spread over bootstrap resamples");
    flags(file, at + "/significant", {peak}, std::vector<bool>(significant.begin(), significant.end()), "significant",
          "1: prominence above twice its error");
    flags(file, at + "/beats_none", {peak}, std::vector<bool>(beats.begin(), beats.end()), "beats_none",
          "1: the peak's flowrate exceeds the no-obstacle one by more than the combined standard error");
    groupDescription(file, at, "every local maximum of the flowrate along each optimum curve (a point above both "
                               "neighbours; the ends are never peaks), chosen from the same samples that measure it");
}

// /analysis: the fits and optima of analyzeResults (experiments/README.md, "Results
// file"), as tables: one row per fitted group, its swept values under
// sweep/<parameter>.
void writeAnalysisGroup(hid_t file, const ResultsAnalysis& a) {
    auto sweepColumns = [&](const std::string& at, const Dim& row, const std::vector<const std::vector<double>*>& rows) {
        for (std::size_t i = 0; i < a.parameters.size(); ++i) {
            std::vector<double> column;
            for (const std::vector<double>* r : rows) column.push_back((*r)[i]);
            doubles(file, at + "/sweep/" + a.parameters[i], {row}, column, "as in the scene",
                    "the value of this swept parameter that every point of the row shares; NaN for the parameter "
                    "optimised or fitted against, one that varies, or no obstacle");
        }
    };
    {
        Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property");
        Handle group(H5Gcreate2(file, "/analysis", lcpl.id, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "/analysis");
        stringAttribute(group.id, "description",
                        "fits and optima computed from this file's data (hopperlab's analyzeResults, the numbers "
                        "of report.md and the plots); 'hopperlab plot' rewrites it");
    }
    if (!a.optima.empty()) {
        const std::string at = "/analysis/optimum";
        const Dim row = indexScale(file, at + "/row", a.optima.size(), "the group of points (0-based)");
        std::vector<std::string> group, parameter, held;
        std::vector<const std::vector<double>*> shared;
        std::vector<double> value, valueError, best, bestError, none, noneError, ad, adError, interior, beats, points;
        for (const OptimumSummary& o : a.optima) {
            group.push_back(o.group);
            parameter.push_back(o.parameter);
            held.push_back(o.held);
            shared.push_back(&o.shared);
            value.push_back(o.location);
            valueError.push_back(o.locationError);
            best.push_back(o.best);
            bestError.push_back(o.bestError);
            none.push_back(o.noObstacle);
            noneError.push_back(o.noObstacleError);
            ad.push_back(o.apertureOverD);
            adError.push_back(o.apertureOverDError);
            interior.push_back(o.interior ? 1.0 : 0.0);
            beats.push_back(o.beatsNoObstacle() ? 1.0 : 0.0);
            points.push_back(o.points);
        }
        strings(file, at + "/group", {row}, group, "the other swept values of the row's points");
        strings(file, at + "/parameter", {row}, parameter, "the obstacle dimension the best flowrate is taken over");
        strings(file, at + "/held", {row}, held, "the other obstacle dimension, held at this value (empty: it varies)");
        sweepColumns(at, row, shared);
        doubles(file, at + "/value", {row}, value, "m",
                "where the best flowrate lies: the vertex of a parabola through the best mean and up to two neighbours on each side");
        doubles(file, at + "/value_stderr", {row}, valueError, "m",
                "standard deviation of that location over bootstrap resamples of the samples");
        doubles(file, at + "/flowrate", {row}, best, "1/s", "the best flowrate: the parabola's maximum");
        doubles(file, at + "/flowrate_stderr", {row}, bestError, "1/s",
                "standard deviation of the best flowrate over bootstrap resamples of the samples");
        doubles(file, at + "/none_flowrate", {row}, none, "1/s", "mean flowrate without obstacle for the same other values (NaN: not swept)");
        doubles(file, at + "/none_flowrate_stderr", {row}, noneError, "1/s", "its standard error");
        doubles(file, at + "/aperture_over_d", {row}, ad, "1", "aperture A/d at the optimum");
        doubles(file, at + "/aperture_over_d_stderr", {row}, adError, "1", "A/d across the optimum's +- its error, halved");
        flags(file, at + "/interior", {row}, std::vector<bool>(interior.begin(), interior.end()), "interior",
              "1: the best mean lies inside the scanned range; 0: at an end (the optimum may lie beyond it)");
        flags(file, at + "/beats_none", {row}, std::vector<bool>(beats.begin(), beats.end()), "beats_none",
              "1: the best flowrate exceeds the no-obstacle one by more than the combined error");
        integers(file, at + "/points", {row}, std::vector<long long>(points.begin(), points.end()), "1",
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
            std::vector<std::string> group;
            std::vector<const std::vector<double>*> shared;
            std::vector<double> breaks, breakErrors, slopes, intercept, points, chi2;
            for (const ZoneFit* f : ok) {
                group.push_back(f->group);
                shared.push_back(&f->shared);
                for (hsize_t j = 0; j < B; ++j) {
                    breaks.push_back(f->fit.breakpoints[j]);
                    breakErrors.push_back(f->fit.breakpointErrors[j]);
                }
                for (double slope : f->fit.slopes) slopes.push_back(slope);
                intercept.push_back(f->fit.intercept);
                points.push_back(f->fit.points);
                chi2.push_back(f->fit.residualSumOfSquares);
            }
            strings(file, at + "/group", {row}, group, "the other swept values of the curve's points");
            sweepColumns(at, row, shared);
            doubles(file, at + "/breakpoints", {row, breakpoint}, breaks, xUnit.c_str(), "the fitted zone boundaries, ascending");
            doubles(file, at + "/breakpoint_stderr", {row, breakpoint}, breakErrors, xUnit.c_str(),
                    "half-width of the interval where chi^2 rises by max(1, chi^2/dof), the other breakpoint held");
            doubles(file, at + "/slopes", {row, zone}, slopes, perUnitOf(unit, z.parameter).c_str(), "slope of each zone");
            doubles(file, at + "/intercept", {row}, intercept, unit, "the first zone's line at x = 0");
            integers(file, at + "/points", {row}, std::vector<long long>(points.begin(), points.end()), "1",
                     "points fitted");
            doubles(file, at + "/chi2", {row}, chi2, "1", "weighted residual sum of squares");
            groupDescription(file, at, std::string("continuous three-zone linear fit of the band ") + name + " against " +
                                           z.parameter + ", weights 1/stderr^2, one row per curve of the band plot");
        }
    if (!a.steadiness.empty()) {
        const std::string at = "/analysis/steadiness";
        const Dim point{hsize_t(a.steadiness.size()), "/point"};
        std::vector<double> first, second, difference, error, samples, drifts;
        for (const SteadinessCheck& c : a.steadiness) {
            first.push_back(c.firstHalf);
            second.push_back(c.secondHalf);
            difference.push_back(c.difference);
            error.push_back(c.stderror);
            samples.push_back(c.samples);
            drifts.push_back(c.drifts() ? 1.0 : 0.0);
        }
        doubles(file, at + "/first_half", {point}, first, "1/s", "mean flowrate over the first half of the measured window");
        doubles(file, at + "/second_half", {point}, second, "1/s", "mean flowrate over its second half");
        doubles(file, at + "/difference", {point}, difference, "1/s", "second half - first half, mean over samples");
        doubles(file, at + "/difference_stderr", {point}, error, "1/s",
                "its standard error over the samples (NaN: fewer than 2 samples)");
        integers(file, at + "/samples", {point}, std::vector<long long>(samples.begin(), samples.end()), "1",
                 "samples with a whole discharge curve");
        flags(file, at + "/drifts", {point}, std::vector<bool>(drifts.begin(), drifts.end()), "drifts",
              "1: the difference exceeds 3 standard errors (not steady; a longer run.warmup may help)");
        groupDescription(file, at, "whether each point flowed steadily: the flowrate of the window's two halves "
                                   "from the discharge curve /samples/refills, paired per sample");
    }
    const PiecewiseLinearFit& vd = a.velocityDensity.fit;
    if (vd.ok) {
        const std::string at = "/analysis/velocity_density";
        doubles(file, at + "/critical_density", {}, {vd.breakpoints[0]}, "1/m^2", "breakpoint of the bilinear V(rho)");
        doubles(file, at + "/critical_density_stderr", {}, {vd.breakpointErrors[0]}, "1/m^2",
                "half-width of the interval where the residual sum of squares rises by RSS/dof (snapshots taken as independent)");
        const Dim side = indexScale(file, at + "/side", 2, "0: below the critical density, 1: above it");
        const Dim bound = indexScale(file, at + "/bound", 2, "0: the lower end, 1: the upper end");
        doubles(file, at + "/slopes", {side}, vd.slopes, "m^3/s", "slope of V against rho below and above the critical density");
        doubles(file, at + "/intercept", {}, {vd.intercept}, "m/s", "V at rho = 0 on the first line");
        integers(file, at + "/snapshots", {}, {(long long)a.velocityDensity.snapshots}, "1",
                 "band snapshots fitted (all points pooled)");
        doubles(file, at + "/density_range", {bound}, {a.velocityDensity.densityMin, a.velocityDensity.densityMax}, "1/m^2",
                "the range of rho fitted over");
        groupDescription(file, at, "bilinear V(rho) over every band snapshot with a velocity");
    }
}

// Everything but `complete`: the run's attributes, the axes, the stored
// numbers (`stored`, built from `r` by storedResultsOf) and their analysis.
void writeAll(hid_t file, const Experiment& e, const ExperimentResult& r, const StoredResults& stored,
              const ResultsAnalysis& analysis) {
    const hsize_t P = r.points.size(), S = hsize_t(e.run.samples);
    stringAttribute(file, "experiment", resolvedYaml(e));
    stringAttribute(file, "experiment_source", e.sourceText);
    stringAttribute(file, "experiment_file", e.sourcePath);
    stringAttribute(file, "name", e.name);
    numberAttribute(file, "dt", r.points.empty() ? NAN : r.points[0].dt);
    numberAttribute(file, "duration", e.run.duration);
    numberAttribute(file, "warmup", e.run.warmup);
    integerAttribute(file, "samples", (long long)S);
    integerAttribute(file, "jobs", r.jobs);
    numberAttribute(file, "wall_seconds", r.wallSeconds);
    provenanceAttributes(file, r.provenance);
    // 2: dimension scales, integer counts and flags, UTF-8 variable-length
    // strings, /samples/seed and /samples/refills (experiments/README.md, "Results file").
    integerAttribute(file, "format_version", kResultsFormatVersion);
    stringAttribute(file, "Conventions", "CF-1.8");

    // The axes every dataset is attached to (netCDF-4 dimension scales).
    const std::vector<double>& times = stored.snapshotTimes;
    const Dim point = indexScale(file, "/point", P, "the sweep point (0-based, as --point takes it)");
    const Dim sample = indexScale(file, "/sample", S, "the sample of a point (0-based, as --sample takes it)");
    const Dim snapshot = valueScale(file, "/snapshot", times, "s",
                                    "simulated time of each band snapshot (to within one time step): warmup + "
                                    "(k + 1/2) (duration - warmup) / K, evenly spread over the measured window");
    if (e.replayOf) {
        integerAttribute(file, "replay_of_point", e.replayOf->point);
        integerAttribute(file, "replay_of_sample", e.replayOf->sample);
    }

    for (const std::string& parameter : e.sweptParameters()) {
        std::vector<double> v;
        for (hsize_t k = 0; k < P; ++k) {
            const SweepValue x = e.parameterValue(int(k), parameter);
            v.push_back(x ? *x : NAN);
        }
        doubles(file, "/sweep/" + parameter, {point}, v, "as in the scene",
                "value of this parameter at each point (for a union member, the base scene's at the points of the "
                "other members); NaN means no obstacle");
    }
    std::vector<std::string> members;
    for (hsize_t k = 0; k < P; ++k) {
        std::string m;
        for (const SweepSetting& s : e.pointSettings(int(k)))
            if (s.member >= 0) m += (m.empty() ? "" : ", ") + s.parameter;
        members.push_back(m);
    }
    // What is not part of the stored results: labels, time steps, counts, cost.
    std::vector<std::string> labels;
    std::vector<double> dt, valid, wall(P * S, NAN);
    for (hsize_t k = 0; k < P; ++k) {
        const PointResult& p = r.points[k];
        labels.push_back(p.label);
        dt.push_back(p.dt);
        // Valid: the samples that did not fail (the flowrate's count in storedResultsOf).
        valid.push_back(double(S - std::count(stored.failed.begin() + k * S, stored.failed.begin() + (k + 1) * S, 1)));
        for (hsize_t j = 0; j < S; ++j) wall[k * S + j] = p.samples[j].wallSeconds;
    }
    const std::vector<double>& aperture = stored.aperture;
    const std::vector<double>& clearAperture = stored.clearAperture;
    const std::vector<double>& apertureOverD = stored.apertureOverD;
    const std::vector<double>& qs = stored.flowrateSamples;
    const std::vector<double>& mean = stored.flowrateMean;
    const std::vector<double>& stderror = stored.flowrateStderr;
    const std::vector<double>& bandRho = stored.bandDensity;
    const std::vector<double>& bandV = stored.bandVelocity;
    const std::vector<long long>& curve = stored.refillsAtSnapshot;
    const std::vector<double>& density = stored.bandDensityMean;
    const std::vector<double>& velocity = stored.bandVelocityMean;
    const std::vector<double>& J = stored.hydrodynamicFlowrate;
    const std::vector<int>& failed = stored.failed;
    const std::vector<std::string>& failure = stored.failure;
    const std::vector<std::uint64_t>& seeds = stored.seeds;
    strings(file, "/points/label", {point}, labels, "the swept values of each point");
    strings(file, "/points/member", {point}, members,
            "the parameter of the union member each point belongs to (several: comma-separated; empty without union)");
    doubles(file, "/dt", {point}, dt, "s", "time step of each point");
    doubles(file, "/aperture", {point}, aperture, "m",
            "nominal aperture A: smallest gap between the obstacle's surface and a wall's core line (neck width W without obstacle)");
    doubles(file, "/aperture_clear", {point}, clearAperture, "m",
            "clear aperture: the same gap to the walls' surface, A - r_w (W - 2 r_w without obstacle)");
    doubles(file, "/aperture_over_d", {point}, apertureOverD, "1", "aperture divided by the particle diameter");
    doubles(file, "/flowrate/samples", {point, sample}, qs, "1/s", "refills per second over the measured window; NaN for a failed sample");
    doubles(file, "/flowrate/mean", {point}, mean, "1/s", "mean flowrate over the valid samples");
    doubles(file, "/flowrate/stderr", {point}, stderror, "1/s", "standard error sigma/sqrt(s) of the mean");
    integers(file, "/flowrate/valid_samples", {point}, std::vector<long long>(valid.begin(), valid.end()), "1",
             "samples that did not fail");
    doubles(file, "/band/density", {point, sample, snapshot}, bandRho, "1/m^2", "particle centres in the neck band per area, per snapshot; NaN only for a failed sample");
    doubles(file, "/band/velocity", {point, sample, snapshot}, bandV, "m/s", "mean downward velocity in the band per snapshot; NaN when no disc is in the band (or the sample failed: /samples/failed)");
    integers(file, "/samples/refills", {point, sample, snapshot}, curve, "1",
             "the discharge curve N(t): net refills since t = 0 at each band snapshot (its slope is the "
             "flowrate); -1 for a failed sample or a file resumed from a journal of hopperlab 0.15");
    doubles(file, "/band/density_mean", {point}, density, "1/m^2", "time and sample average of the band density");
    doubles(file, "/band/velocity_mean", {point}, velocity, "m/s", "time and sample average of the band velocity (positive downward)");
    doubles(file, "/band/J", {point}, J, "1/s", "hydrodynamic flowrate rho V W");
    doubles(file, "/timing/wall_seconds", {point, sample}, wall, "s", "wall time of each sample on one thread");
    flags(file, "/samples/failed", {point, sample}, std::vector<bool>(failed.begin(), failed.end()), "failed",
          "1 where a guard stopped the sample: its flowrate, band values and curve are then NaN or -1");
    strings(file, "/samples/failure", {point, sample}, failure, "the guard's message for a failed sample, else empty");
    unsignedIntegers(file, "/samples/seed", {point, sample}, seeds,
                     "the sample's random seed (initial placement and refills); 'hopperlab run FILE --point P "
                     "--sample S' reruns sample S of point P alone with it");

    writeAnalysisGroup(file, analysis);
}

std::vector<double> readDoubles(hid_t file, const std::string& path, const std::string& fileName,
                                std::size_t expected) {
    const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    if (set < 0) throw std::runtime_error(fileName + ": missing dataset " + path);
    Handle closeSet(set, H5Dclose, path.c_str());
    Handle space(H5Dget_space(set), H5Sclose, path.c_str());
    const hssize_t n = H5Sget_simple_extent_npoints(space.id);
    if (n < 0 || std::size_t(n) != expected)
        throw std::runtime_error(fileName + ": " + path + " has " + std::to_string(n) + " values, expected " +
                                 std::to_string(expected));
    std::vector<double> v(expected);
    if (expected) check(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), path);
    return v;
}

std::vector<std::string> readStrings(hid_t file, const std::string& path, const std::string& fileName,
                                     std::size_t expected) {
    const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    if (set < 0) throw std::runtime_error(fileName + ": missing dataset " + path);
    Handle closeSet(set, H5Dclose, path.c_str());
    Handle space(H5Dget_space(set), H5Sclose, path.c_str());
    Handle type(H5Dget_type(set), H5Tclose, path.c_str());
    const hssize_t n = H5Sget_simple_extent_npoints(space.id);
    if (n < 0 || std::size_t(n) != expected || H5Tget_class(type.id) != H5T_STRING || H5Tis_variable_str(type.id) <= 0)
        throw std::runtime_error(fileName + ": " + path + " is not " + std::to_string(expected) + " strings");
    std::vector<char*> text(expected, nullptr);
    Handle memType(H5Tcopy(H5T_C_S1), H5Tclose, path.c_str());
    check(H5Tset_size(memType.id, H5T_VARIABLE), path);
    check(H5Tset_cset(memType.id, H5Tget_cset(type.id)), path);  // HDF5 converts no character set
    if (expected) check(H5Dread(set, memType.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), path);
    std::vector<std::string> v;
    for (char* t : text) v.emplace_back(t ? t : "");
    H5Dvlen_reclaim(memType.id, space.id, H5P_DEFAULT, text.data());
    return v;
}

// An optional dataset of 64-bit integers, read as `memType` (empty when
// the file predates it): the seeds, the discharge curves.
template <typename T>
std::vector<T> readOptionalIntegers(hid_t file, const std::string& path, const std::string& fileName,
                                    std::size_t expected, hid_t memType) {
    if (H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) return {};
    Handle set(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, path.c_str());
    Handle space(H5Dget_space(set.id), H5Sclose, path.c_str());
    const hssize_t n = H5Sget_simple_extent_npoints(space.id);
    if (n < 0 || std::size_t(n) != expected)
        throw std::runtime_error(fileName + ": " + path + " has " + std::to_string(n) + " values, expected " +
                                 std::to_string(expected));
    std::vector<T> v(expected);
    if (expected) check(H5Dread(set.id, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), path);
    return v;
}

std::string readStringAttribute(hid_t object, const char* name, const std::string& fileName) {
    if (H5Aexists(object, name) <= 0) throw std::runtime_error(fileName + ": missing attribute " + name);
    Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, name);
    Handle type(H5Aget_type(attr.id), H5Tclose, name);
    if (H5Tget_class(type.id) != H5T_STRING) throw std::runtime_error(fileName + ": attribute " + name + " is not text");
    Handle memType(H5Tcopy(H5T_C_S1), H5Tclose, name);
    check(H5Tset_cset(memType.id, H5Tget_cset(type.id)), name);
    if (H5Tis_variable_str(type.id) > 0) {  // format 2
        check(H5Tset_size(memType.id, H5T_VARIABLE), name);
        char* text = nullptr;
        check(H5Aread(attr.id, memType.id, &text), name);
        std::string value = text ? text : "";
        H5free_memory(text);
        return value;
    }
    // Format 1 wrote fixed-length ASCII.
    std::string value(H5Tget_size(type.id), '\0');
    check(H5Tset_size(memType.id, value.size()), name);
    check(H5Aread(attr.id, memType.id, value.data()), name);
    value.resize(std::strlen(value.c_str()));
    return value;
}

}  // namespace

StoredResults readResults(const std::string& path) {
    initHdf5();
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) throw std::runtime_error(path + ": cannot open as an HDF5 results file");
    Handle file(id, H5Fclose, path.c_str());
    if (H5Aexists(file.id, "complete") <= 0)
        throw std::runtime_error(path + ": not a complete hopperlab results file (no 'complete' attribute)");
    StoredResults r;
    try {
        r.experiment = parseExperiment(readStringAttribute(file.id, "experiment", path), path + " (experiment)");
    } catch (const InputError& e) {
        throw std::runtime_error(std::string("stored experiment does not load: ") + e.what());
    }
    const Experiment& e = r.experiment;
    r.points = e.pointCount();
    r.samples = e.run.samples;
    r.snapshots = e.run.band.snapshots;
    const std::size_t P = r.points, PS = P * r.samples, PSK = PS * r.snapshots;
    r.flowrateMean = readDoubles(file.id, "/flowrate/mean", path, P);
    r.flowrateStderr = readDoubles(file.id, "/flowrate/stderr", path, P);
    r.flowrateSamples = readDoubles(file.id, "/flowrate/samples", path, PS);
    r.aperture = readDoubles(file.id, "/aperture", path, P);
    // Files written before thick walls have no clear aperture: NaN there.
    r.clearAperture = H5Lexists(file.id, "/aperture_clear", H5P_DEFAULT) > 0
                          ? readDoubles(file.id, "/aperture_clear", path, P)
                          : std::vector<double>(P, NAN);
    r.apertureOverD = readDoubles(file.id, "/aperture_over_d", path, P);
    r.bandDensity = readDoubles(file.id, "/band/density", path, PSK);
    r.bandVelocity = readDoubles(file.id, "/band/velocity", path, PSK);
    r.bandDensityMean = readDoubles(file.id, "/band/density_mean", path, P);
    r.bandVelocityMean = readDoubles(file.id, "/band/velocity_mean", path, P);
    r.hydrodynamicFlowrate = readDoubles(file.id, "/band/J", path, P);
    for (double f : readDoubles(file.id, "/samples/failed", path, PS)) r.failed.push_back(f != 0.0 ? 1 : 0);
    r.failure = readStrings(file.id, "/samples/failure", path, PS);
    r.seeds = readOptionalIntegers<std::uint64_t>(file.id, "/samples/seed", path, PS, H5T_NATIVE_UINT64);
    if (H5Lexists(file.id, "/snapshot", H5P_DEFAULT) > 0)
        r.snapshotTimes = readDoubles(file.id, "/snapshot", path, r.snapshots);
    r.refillsAtSnapshot = readOptionalIntegers<long long>(file.id, "/samples/refills", path, PSK, H5T_NATIVE_LLONG);
    return r;
}

namespace {

// Data on the disk before the name points at it: without this a crash or
// power cut just after the rename can leave an empty file under the final name.
void syncFile(const std::string& path, int flags) {
    const int fd = ::open(path.c_str(), flags);
    if (fd < 0 || ::fsync(fd) != 0) {
        const int error = errno;
        if (fd >= 0) ::close(fd);
        throw std::runtime_error("cannot sync " + path + " to disk: " + std::strerror(error));
    }
    ::close(fd);
}

std::string folderOf(const std::string& path) {
    const auto slash = path.rfind('/');
    return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

std::string hdf5::writePartialFile(const std::string& path, const std::function<void(hid_t file)>& write) {
    const std::string partial = path + ".partial";
    std::remove(partial.c_str());
    initHdf5();
    try {
        // On a throw, `file` is closed while unwinding, before the handler removes it.
        Handle file(H5Fcreate(partial.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                    partial.c_str());
        write(file.id);
        check(H5Fflush(file.id, H5F_SCOPE_GLOBAL), partial);
        closeChecked(file);
        syncFile(partial, O_RDONLY);
    } catch (const std::exception& ex) {
        std::remove(partial.c_str());
        throw std::runtime_error("cannot write " + path + ": " + ex.what() + "; " + path + " is left as it was");
    }
    return partial;
}

std::string writeResultsPartial(const std::string& path, const Experiment& e, const ExperimentResult& r,
                                const StoredResults& stored, const ResultsAnalysis& analysis) {
    return writePartialFile(path, [&](hid_t file) {
        writeAll(file, e, r, stored, analysis);
        integerAttribute(file, "complete", 1);
    });
}

void commitResults(const std::string& partial, const std::string& path) {
    if (std::rename(partial.c_str(), path.c_str()) != 0) {
        const int error = errno;
        std::remove(partial.c_str());
        throw std::runtime_error("cannot rename " + partial + " to " + path + ": " + std::strerror(error));
    }
    // The rename itself, on the disk.
    try {
        syncFile(folderOf(path), O_RDONLY | O_DIRECTORY);
    } catch (const std::exception&) {
        // The file is complete and in place; only its durability is unconfirmed.
    }
}

void writeResults(const std::string& path, const Experiment& e, const ExperimentResult& r) {
    const StoredResults stored = storedResultsOf(e, r);
    commitResults(writeResultsPartial(path, e, r, stored, analyzeResults(stored)), path);
}

void writeAnalysis(const std::string& path, const ResultsAnalysis& analysis) {
    initHdf5();
    // Into a copy, renamed over the file when complete: a failure leaves it as it was.
    const std::string temporary = path + ".analysis";
    const std::string untouched = "; " + path + " is left as it was";
    std::error_code ec;
    std::filesystem::copy_file(path, temporary, std::filesystem::copy_options::overwrite_existing, ec);
    if (ec) {
        std::remove(temporary.c_str());
        throw std::runtime_error("cannot write /analysis into " + path + ": cannot copy it to " + temporary + ": " +
                                 ec.message() + untouched);
    }
    try {
        Handle file(H5Fopen(temporary.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, temporary.c_str());
        if (H5Lexists(file.id, "/analysis", H5P_DEFAULT) > 0)
            check(H5Ldelete(file.id, "/analysis", H5P_DEFAULT), "/analysis");
        writeAnalysisGroup(file.id, analysis);
        check(H5Fflush(file.id, H5F_SCOPE_GLOBAL), temporary);
        closeChecked(file);
        syncFile(temporary, O_RDONLY);
    } catch (const std::exception& ex) {
        std::remove(temporary.c_str());
        throw std::runtime_error("cannot write /analysis into " + path + ": " + ex.what() + untouched);
    }
    commitResults(temporary, path);
}

}  // namespace hopperlab
