#include "results/ResultsFile.h"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "results/Analysis.h"
#include "results/AnalysisGroup.h"
#include "results/Hdf5Writing.h"
#include "experiment/ExperimentLoader.h"
#include "sim/Probes.h"
#include "experiment/SceneParameters.h"

namespace hopperlab {

namespace {

using namespace hdf5;

// /sweep/<parameter>: the value of a swept scene parameter at each point,
// with its real unit ("m", "deg"; "1" for a number without one), its axis
// label as CF long_name, and for a choice (refill: keep, rest) the index of
// each word with CF flag_values and flag_meanings.
void sweepAxis(hid_t file, const std::string& parameter, const Dim& point, const std::vector<double>& values) {
    const SceneParameter* p = findSceneParameter(parameter);
    const std::string unit = unitOf(parameter);
    const std::string path = "/sweep/" + parameter;
    doubles(file, path, {point}, values, unit.c_str(),
            "value of this parameter at each point (for a union member, the base scene's at the points of the "
            "other members); NaN means no obstacle",
            p ? p->label : parameter.c_str());
    if (!p || p->choices.empty()) return;
    Handle set(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, path.c_str());
    std::vector<double> indices;
    std::string meanings;
    for (std::size_t k = 0; k < p->choices.size(); ++k) {
        indices.push_back(double(k));
        if (k) meanings += ' ';
        meanings += p->choices[k];
    }
    const hsize_t n = indices.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "flag values");
    Handle attr(H5Acreate2(set.id, "flag_values", H5T_IEEE_F64LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                "flag_values");
    check(H5Awrite(attr.id, H5T_NATIVE_DOUBLE, indices.data()), path + " flag_values");
    stringAttribute(set.id, "flag_meanings", meanings);
}

// The groups whose datasets run over the points.
const char* const kPointGroups[] = {"/", "/flowrate", "/band", "/samples", "/timing", "/points"};

// Each swept parameter as a coordinate of every dataset over the points:
// /sweep/<parameter> is linked (a hard link, no copy) into each group of
// kPointGroups, and each dataset there whose first axis is the point lists
// them in its CF `coordinates` attribute, so xarray opens any one group
// with the swept values as coordinates (Q against D in one line).
void sweepCoordinates(hid_t file, const std::vector<std::string>& parameters, hsize_t points) {
    if (parameters.empty()) return;
    std::string names;
    for (const std::string& p : parameters) names += (names.empty() ? "" : " ") + p;
    for (const char* group : kPointGroups) {
        if (H5Lexists(file, group, H5P_DEFAULT) <= 0 && std::string(group) != "/") continue;
        Handle g(H5Gopen2(file, group, H5P_DEFAULT), H5Gclose, group);
        std::vector<std::string> datasets;
        H5Literate(g.id, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr,
                   [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
                       static_cast<std::vector<std::string>*>(out)->push_back(name);
                       return 0;
                   },
                   &datasets);
        for (const std::string& name : datasets) {
            // A group (the root's /flowrate, /sweep, ...) does not open as a dataset.
            const hid_t id = H5Dopen2(g.id, name.c_str(), H5P_DEFAULT);
            if (id < 0) continue;
            Handle set(id, H5Dclose, name.c_str());
            Handle space(H5Dget_space(set.id), H5Sclose, name.c_str());
            hsize_t first = 0;
            if (H5DSis_scale(set.id) > 0 || H5Sget_simple_extent_ndims(space.id) < 1) continue;
            H5Sget_simple_extent_dims(space.id, &first, nullptr);
            if (first == points) stringAttribute(set.id, "coordinates", names);
        }
        for (const std::string& p : parameters)
            if (H5Lexists(g.id, p.c_str(), H5P_DEFAULT) <= 0)
                check(H5Lcreate_hard(file, ("/sweep/" + p).c_str(), g.id, p.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                      std::string(group) + "/" + p);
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
    // strings, /samples/seed and /samples/refills; 3: every dataset's data
    // checksummed (Fletcher32) (experiments/README.md, "Results file").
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
        sweepAxis(file, parameter, point, v);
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
    sweepCoordinates(file, e.sweptParameters(), P);
}

}  // namespace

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

// Frees the name `path` for a file of ours: whatever is there (an earlier
// partial file, a symbolic link planted at the name) is unlinked, never
// written through. Throws naming it when it cannot be (a folder).
void freeName(const std::string& path) {
    if (::unlink(path.c_str()) != 0 && errno != ENOENT)
        throw std::runtime_error(path + ": cannot remove it to write there: " + std::strerror(errno));
}

}  // namespace

std::string hdf5::writePartialFile(const std::string& path, const std::function<void(hid_t file)>& write) {
    const std::string partial = path + ".partial";
    initHdf5();
    try {
        freeName(partial);
        // H5F_ACC_EXCL creates with O_CREAT | O_EXCL, which fails on anything
        // at the name, a link planted since freeName too, instead of following it.
        // On a throw, `file` is closed while unwinding, before the handler removes it.
        Handle fcpl = fileCreation();
        Handle file(H5Fcreate(partial.c_str(), H5F_ACC_EXCL, fcpl.id, H5P_DEFAULT), H5Fclose, partial.c_str());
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

}  // namespace hopperlab
