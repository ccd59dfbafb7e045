#include "results/StoredResults.h"

#include <cmath>
#include <stdexcept>

#include "experiment/ExperimentLoader.h"
#include "sim/Probes.h"
#include "results/Statistics.h"

namespace hopperlab {

StoredResults storedResultsOf(const Experiment& e, const ExperimentResult& r) {
    StoredResults stored;
    // The experiment as readResults gives it back: parsed from its resolved YAML.
    try {
        stored.experiment = parseExperiment(resolvedYaml(e), e.sourcePath + " (experiment)");
    } catch (const InputError& ex) {
        throw std::runtime_error(std::string("the resolved experiment does not load: ") + ex.what());
    }
    const std::size_t P = r.points.size(), S = std::size_t(e.run.samples), K = std::size_t(e.run.band.snapshots);
    stored.points = int(P);
    stored.samples = int(S);
    stored.snapshots = int(K);
    for (std::size_t b = 0; b < K; ++b) stored.snapshotTimes.push_back(bandSnapshotTime(e.run, int(b)));
    stored.flowrateSamples.assign(P * S, NAN);
    stored.failed.assign(P * S, 0);
    stored.failure.assign(P * S, "");
    stored.seeds.assign(P * S, 0);
    stored.bandDensity.assign(P * S * K, NAN);
    stored.bandVelocity.assign(P * S * K, NAN);
    stored.refillsAtSnapshot.assign(P * S * K, -1);
    stored.wallSeconds = r.wallSeconds;
    stored.jobs = r.jobs;
    stored.sampleWallSeconds.assign(P * S, NAN);
    for (std::size_t k = 0; k < P; ++k) {
        const PointResult& p = r.points[k];
        const PointSummary s = summarize(p.samples, p.scene.hopper.neckWidth);
        stored.aperture.push_back(p.aperture);
        stored.clearAperture.push_back(p.clearAperture);
        stored.apertureOverD.push_back(p.aperture / p.scene.particles.diameter);
        stored.flowrateMean.push_back(s.flowrate.mean);
        stored.flowrateStderr.push_back(s.flowrate.stderror);
        stored.bandDensityMean.push_back(s.bandDensity);
        stored.bandVelocityMean.push_back(s.bandVelocity);
        stored.hydrodynamicFlowrate.push_back(s.hydrodynamicFlowrate);
        for (std::size_t j = 0; j < S; ++j) {
            const SampleResult& sr = p.samples[j];
            const std::size_t at = k * S + j;
            stored.failed[at] = sr.failed ? 1 : 0;
            stored.failure[at] = sr.failure;
            stored.seeds[at] = e.seedOf(int(k), int(j));
            stored.sampleWallSeconds[at] = sr.wallSeconds;
            if (sr.failed) continue;
            stored.flowrateSamples[at] = sr.flowrate;
            for (std::size_t b = 0; b < K && b < sr.bandDensity.size(); ++b) {
                stored.bandDensity[at * K + b] = sr.bandDensity[b];
                stored.bandVelocity[at * K + b] = sr.bandVelocity[b];
            }
            for (std::size_t b = 0; b < K && b < sr.refillsAtSnapshot.size(); ++b)
                stored.refillsAtSnapshot[at * K + b] = sr.refillsAtSnapshot[b];
        }
    }
    return stored;
}

}  // namespace hopperlab
