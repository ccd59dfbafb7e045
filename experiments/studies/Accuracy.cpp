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
#include "figures/Figures.h"
#include "execution/Runner.h"
#include "sim/TimeStep.h"

namespace hopperlab {

namespace fs = std::filesystem;

namespace {

std::string integratorTitle(Integrator i) {
    return i == Integrator::Gear5 ? "Gear 5th order" : "velocity Verlet";
}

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
        const ExperimentResult r = runExperiment(v, {jobs, progress, {}});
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

std::vector<std::string> writeAccuracyReport(const AccuracyReport& report, const Experiment& e,
                                             const std::string& outDir) {
    std::vector<std::string> written;
    const AccuracyRow& ref = report.rows.front();
    {
        std::ofstream md(fs::path(outDir) / "accuracy.md");
        md << "# Error against cost: " << e.name << "\n\n";
        md << "Reference: velocity Verlet at dt = t_c * " << ref.dtFraction << " (t_c = " << report.collisionTime
           << " s), Q_ref = " << ref.flowrate.mean << " +- " << ref.flowrate.stderror << " 1/s over "
           << ref.flowrate.count << " samples of " << e.run.duration << " s (same seeds in every row).\n\n";
        md << "Collision errors: relative, RMS over 8 impact phases within a step.\n\n";
        md << "| integrator | dt / t_c | dt (s) | Q (1/s) | Q - Q_ref (1/s) | wall per sample (s) | "
              "restitution error | contact-time error |\n|---|---|---|---|---|---|---|---|\n";
        char line[512];
        for (const AccuracyRow& r : report.rows) {
            char difference[64] = "reference";
            if (!r.reference) std::snprintf(difference, sizeof difference, "%+.2f +- %.2f", r.difference, r.differenceError);
            std::snprintf(line, sizeof line, "| %s | %g | %.3g | %.2f +- %.2f | %s | %.2f | %.2e | %.2e |\n",
                          integratorTitle(r.integrator).c_str(), r.dtFraction, r.dt, r.flowrate.mean,
                          r.flowrate.stderror, difference, r.wallPerSample, r.restitutionError, r.contactTimeError);
            md << line;
        }
        md << "\nSampling error (" << report.samplingFrom << "):\n\n| samples | duration (s) | standard error (1/s) | "
           << "wall (s, one thread) |\n|---|---|---|---|\n";
        for (const SamplingRow& s : report.sampling) {
            std::snprintf(line, sizeof line, "| %d | %g | %.3f | %.1f |\n", s.samples, s.duration, s.stderror,
                          s.wallSeconds);
            md << line;
        }
        written.push_back("accuracy.md");
    }
    {
        std::ofstream csv(fs::path(outDir) / "accuracy.csv");
        csv << "integrator,dt_over_tc,dt,flowrate,flowrate_stderr,difference,difference_stderr,wall_per_sample,"
               "restitution_error,contact_time_error\n";
        for (const AccuracyRow& r : report.rows)
            csv << integratorName(r.integrator) << "," << r.dtFraction << "," << r.dt << "," << r.flowrate.mean << ","
                << r.flowrate.stderror << "," << r.difference << "," << r.differenceError << "," << r.wallPerSample
                << "," << r.restitutionError << "," << r.contactTimeError << "\n";
        written.push_back("accuracy.csv");
    }
    const render::Api& api = renderer();
    auto save = [&](const render::PlotSpec& spec, const std::string& name) {
        render::Image image;
        std::string error;
        if (!api.plot(spec, &image, &error) || !api.writePng((fs::path(outDir) / name).string(), image, &error))
            throw std::runtime_error(name + ": " + error);
        written.push_back(name);
    };
    std::vector<Integrator> integrators;
    for (const AccuracyRow& r : report.rows)
        if (std::find(integrators.begin(), integrators.end(), r.integrator) == integrators.end())
            integrators.push_back(r.integrator);

    render::PlotSpec cost;
    cost.title = "Flowrate error against cost";
    cost.xLabel = "wall time per sample (s)";
    cost.yLabel = "|Q − Q_ref| (s⁻¹)";
    cost.xLog = cost.yLog = true;
    for (std::size_t k = 0; k < integrators.size(); ++k) {
        render::Series s;
        s.label = integratorTitle(integrators[k]);
        s.colorIndex = int(k);
        std::vector<std::tuple<double, double, double>> points;  // in order of cost
        for (const AccuracyRow& r : report.rows)
            if (r.integrator == integrators[k] && !r.reference && std::isfinite(r.difference))
                points.emplace_back(r.wallPerSample, std::fabs(r.difference),
                                    std::isfinite(r.differenceError) ? r.differenceError : 0.0);
        std::sort(points.begin(), points.end());
        for (const auto& [x, y, err] : points) {
            s.x.push_back(x);
            s.y.push_back(y);
            s.yerr.push_back(err);
        }
        if (!s.x.empty()) cost.series.push_back(s);
    }
    cost.referenceLines.push_back({ref.flowrate.stderror, "standard error of Q_ref", -1});
    save(cost, "error_vs_wall_time.png");

    render::PlotSpec collision;
    collision.title = "Single binary collision against the analytic solution";
    collision.xLabel = "dt / t_c";
    collision.yLabel = "relative error";
    collision.xLog = collision.yLog = true;
    for (std::size_t k = 0; k < integrators.size(); ++k)
        for (int quantity = 0; quantity < 2; ++quantity) {
            render::Series s;
            s.label = integratorTitle(integrators[k]) + (quantity ? ", contact time" : ", restitution");
            s.colorIndex = int(k);
            s.fill = quantity ? render::MarkerFill::Open : render::MarkerFill::Filled;
            s.lineStyle = quantity ? render::LineStyle::Dashed : render::LineStyle::Solid;
            std::vector<std::pair<double, double>> xy;
            for (const AccuracyRow& r : report.rows)
                if (r.integrator == integrators[k])
                    xy.push_back({r.dtFraction, quantity ? r.contactTimeError : r.restitutionError});
            std::sort(xy.begin(), xy.end());
            for (const auto& [x, y] : xy) {
                s.x.push_back(x);
                s.y.push_back(y);
            }
            collision.series.push_back(s);
        }
    save(collision, "collision_error_vs_dt.png");

    render::PlotSpec sampling;
    sampling.title = "Sampling error of the flowrate (" + report.samplingFrom + ")";
    sampling.xLabel = "samples";
    sampling.yLabel = "standard error of Q (s⁻¹)";
    sampling.xLog = sampling.yLog = true;
    std::vector<double> durations;
    for (const SamplingRow& s : report.sampling)
        if (std::find(durations.begin(), durations.end(), s.duration) == durations.end()) durations.push_back(s.duration);
    for (std::size_t k = 0; k < durations.size(); ++k) {
        render::Series s;
        char label[64];
        std::snprintf(label, sizeof label, "%g s per sample", durations[k]);
        s.label = label;
        s.colorIndex = int(k);
        for (const SamplingRow& row : report.sampling)
            if (row.duration == durations[k] && std::isfinite(row.stderror) && row.stderror > 0) {
                s.x.push_back(row.samples);
                s.y.push_back(row.stderror);
            }
        if (!s.x.empty()) sampling.series.push_back(s);
    }
    save(sampling, "sampling_error.png");
    return written;
}

}  // namespace hopperlab
