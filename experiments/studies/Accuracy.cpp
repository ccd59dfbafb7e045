#include "studies/Accuracy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "sim/BinaryCollision.h"
#include "sim/ContactLaw.h"
#include "experiment/ExperimentLoader.h"
#include "execution/Runner.h"
#include "sim/TimeStep.h"

namespace hopperlab {

namespace fs = std::filesystem;

namespace {

// The base experiment at one (integrator, dt fraction): no sweep, no figures.
Experiment variant(const Experiment& e, Integrator integrator, double fraction) {
    Experiment v = e;
    v.sweep.clear();
    v.outputs = OutputsDef{};
    v.accuracy.reset();
    v.run.integrator = integrator;
    v.run.dt = 0.0;
    v.dtAuto = true;
    v.run.dtFraction = fraction;
    return v;
}

// Flowrate of one sample over [warmup, T] from its refill series.
double flowrateOver(const SampleResult& s, double warmup, double T) {
    const long long w = (long long)std::ceil(warmup - 1e-9), end = (long long)std::floor(T + 1e-9);
    if (end <= w || end > (long long)s.refillsAtSecond.size()) return NAN;
    const long long atWarmup = w == 0 ? 0 : s.refillsAtSecond[w - 1];
    return double(s.refillsAtSecond[end - 1] - atWarmup) / double(end - w);
}

}  // namespace

AccuracyReport runAccuracyStudy(const Experiment& e, int jobs, bool progress) {
    const AccuracyDef& a = *e.accuracy;
    AccuracyReport report;
    report.collisionTime = sceneCollisionTime(e.scene);
    const double referenceFraction = *std::min_element(a.dtFractions.begin(), a.dtFractions.end());
    const ParticleDef& particles = e.scene.particles;
    const double pairMass = 0.5 * particles.mass;
    const double analyticT = collisionTime(e.scene.contact, pairMass);

    std::vector<std::pair<Integrator, double>> runs;
    runs.push_back({Integrator::VelocityVerlet, referenceFraction});
    for (Integrator i : a.integrators)
        for (double f : a.dtFractions)
            if (!(i == Integrator::VelocityVerlet && f == referenceFraction)) runs.push_back({i, f});

    std::vector<std::vector<SampleResult>> samplesOf;
    for (const auto& [integrator, fraction] : runs) {
        if (progress)
            std::fprintf(stderr, "%s, dt = t_c * %g:\n", integratorTitle(integrator).c_str(), fraction);
        const Experiment v = variant(e, integrator, fraction);
        const ExperimentResult r = runExperiment(v, {.jobs = jobs, .progress = progress});
        AccuracyRow row;
        row.integrator = integrator;
        row.dtFraction = fraction;
        row.dt = r.points[0].dt;
        std::vector<double> q;
        double wall = 0.0;
        for (const SampleResult& s : r.points[0].samples) {
            q.push_back(s.failed ? NAN : s.flowrate);
            wall += s.wallSeconds;
            row.failed = row.failed || s.failed;
        }
        row.flowrate = meanAndError(q);
        row.wallPerSample = wall / double(q.size());
        const CollisionErrors c = binaryCollisionErrors(e.scene.contact, 0.5 * particles.diameter, particles.mass,
                                                        fraction * analyticT, integrator);
        row.restitutionError = c.restitution;
        row.contactTimeError = c.contactTime;
        row.reference = report.rows.empty();
        report.rows.push_back(row);
        samplesOf.push_back(r.points[0].samples);
    }
    // Paired differences against the reference (row 0), sample by sample.
    for (std::size_t k = 0; k < report.rows.size(); ++k) {
        std::vector<double> d;
        for (std::size_t s = 0; s < samplesOf[k].size(); ++s) {
            const SampleResult &x = samplesOf[k][s], &ref = samplesOf[0][s];
            d.push_back(x.failed || ref.failed ? NAN : x.flowrate - ref.flowrate);
        }
        const MeanError m = meanAndError(d);
        report.rows[k].difference = m.mean;
        report.rows[k].differenceError = m.stderror;
    }
    // Sampling error from the default-dt Verlet run when there is one.
    std::size_t from = 0;
    for (std::size_t k = 0; k < report.rows.size(); ++k)
        if (report.rows[k].integrator == Integrator::VelocityVerlet &&
            std::fabs(report.rows[k].dtFraction - RunDef{}.dtFraction) < 1e-12)
            from = k;
    std::ostringstream label;
    label << integratorTitle(report.rows[from].integrator) << ", dt = t_c * " << report.rows[from].dtFraction;
    report.samplingFrom = label.str();
    for (double T : a.durations) {
        if (T > e.run.duration || T <= e.run.warmup) continue;
        for (int n : a.sampleCounts) {
            if (n > int(samplesOf[from].size())) continue;
            std::vector<double> q;
            for (int s = 0; s < n; ++s)
                q.push_back(samplesOf[from][s].failed ? NAN : flowrateOver(samplesOf[from][s], e.run.warmup, T));
            report.sampling.push_back(
                {n, T, meanAndError(q).stderror, n * report.rows[from].wallPerSample * T / e.run.duration});
        }
    }
    return report;
}

}  // namespace hopperlab
