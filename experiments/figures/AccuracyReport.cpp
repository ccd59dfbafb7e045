#include "figures/AccuracyReport.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "execution/DurableFile.h"
#include "experiment/ExperimentLoader.h"
#include "figures/PlotWriter.h"

namespace hopperlab {

// The files writeAccuracyReport writes into its folder.
constexpr const char* kReport = "accuracy.md";
constexpr const char* kTable = "accuracy.csv";
constexpr const char* kCostFigure = "error_vs_wall_time.png";
constexpr const char* kCollisionFigure = "collision_error_vs_dt.png";
constexpr const char* kSamplingFigure = "sampling_error.png";

std::vector<std::string> accuracyReportFiles() {
    return {kReport, kTable, kCostFigure, kCollisionFigure, kSamplingFigure};
}

namespace fs = std::filesystem;

std::vector<std::string> writeAccuracyReport(const AccuracyReport& report, const Experiment& e,
                                             const std::string& outDir) {
    std::vector<std::string> written;
    const AccuracyRow& ref = report.rows.front();
    {
        std::ostringstream md;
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
        writeFileReplacing((fs::path(outDir) / kReport).string(), md.str());
        written.push_back(kReport);
    }
    {
        std::ostringstream csv;
        csv << "integrator,dt_over_tc,dt,flowrate,flowrate_stderr,difference,difference_stderr,wall_per_sample,"
               "restitution_error,contact_time_error\n";
        for (const AccuracyRow& r : report.rows)
            csv << integratorName(r.integrator) << "," << r.dtFraction << "," << r.dt << "," << r.flowrate.mean << ","
                << r.flowrate.stderror << "," << r.difference << "," << r.differenceError << "," << r.wallPerSample
                << "," << r.restitutionError << "," << r.contactTimeError << "\n";
        writeFileReplacing((fs::path(outDir) / kTable).string(), csv.str());
        written.push_back(kTable);
    }
    PlotWriter plots(outDir, "");
    auto save = [&](const render::PlotSpec& spec, const std::string& name) {
        plots.save(spec, name);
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
    save(cost, kCostFigure);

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
    save(collision, kCollisionFigure);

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
    save(sampling, kSamplingFigure);
    return written;
}

}  // namespace hopperlab
