#include "results/OptimizeFile.h"

#include <algorithm>
#include <cmath>

#include "experiment/ExperimentLoader.h"
#include "results/Hdf5Writing.h"
#include "results/ResultsFile.h"
#include "sim/Random.h"

namespace hopperlab {

void writeOptimizeFile(const std::string& path, const OptimizeStudy& st, const OptimizeResult& r) {
    using namespace hdf5;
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
        // Its datasets are checksummed as results.h5's (Hdf5Writing.h), which
        // changes no path or type, so the version stays.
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
                const auto it = st.samples.find({p.point, int(s)});
                if (it == st.samples.end()) continue;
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

}  // namespace hopperlab
