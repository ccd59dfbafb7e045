#include "results/Export.h"

#include <cmath>

#include "experiment/SceneParameters.h"
#include "results/NumberText.h"
#include "results/Statistics.h"

namespace hopperlab {

namespace {

// The fewest digits that read back as the same double (0.2, not
// 0.20000000000000001); an empty field for NaN, as pandas reads a missing value.
std::string number(double v) { return std::isnan(v) ? "" : exactNumber(v); }

// A text field, quoted when it holds a comma, a quote or a line break.
std::string field(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

// The columns every row starts with: where the row lies in the sweep.
std::string sweepHeader(const StoredResults& r) {
    std::string h;
    for (const std::string& parameter : r.experiment.sweptParameters()) (h += ',') += field(parameter);
    return h;
}

std::string sweepValues(const StoredResults& r, int point) {
    std::string row;
    for (const std::string& parameter : r.experiment.sweptParameters()) {
        const SweepValue v = r.experiment.parameterValue(point, parameter);
        // A named choice (refill, contact.damping_mass) by its YAML word.
        const SceneParameter* p = findSceneParameter(parameter);
        const std::string word = v && p ? p->word(*v) : std::string();
        (row += ',') += !word.empty() ? field(word) : v ? number(*v) : std::string();
    }
    return row;
}

std::string apertures(const StoredResults& r, int point) {
    std::string row;
    for (const std::vector<double>* column : {&r.aperture, &r.clearAperture, &r.apertureOverD})
        (row += ',') += number((*column)[std::size_t(point)]);
    return row;
}

}  // namespace

std::string samplesCsv(const StoredResults& r) {
    std::string csv = "point,sample,label" + sweepHeader(r) +
                      ",aperture,aperture_clear,aperture_over_d,flowrate,band_density,band_velocity,J,seed,failed,"
                      "failure\n";
    const std::size_t S = std::size_t(r.samples), K = std::size_t(r.snapshots);
    for (int p = 0; p < r.points; ++p) {
        const std::string label = field(r.experiment.pointLabel(p));
        for (std::size_t s = 0; s < S; ++s) {
            const std::size_t at = std::size_t(p) * S + s;
            // One sample's band averages and J, by the function that makes the per-point ones.
            SampleResult one;
            one.failed = r.failed[at] != 0;
            one.flowrate = r.flowrateSamples[at];
            one.bandDensity.assign(r.bandDensity.begin() + long(at * K), r.bandDensity.begin() + long((at + 1) * K));
            one.bandVelocity.assign(r.bandVelocity.begin() + long(at * K),
                                    r.bandVelocity.begin() + long((at + 1) * K));
            const PointSummary band = summarize({one}, r.neckWidth(p));
            const bool failed = one.failed;
            csv += std::to_string(p) + "," + std::to_string(s) + "," + label + sweepValues(r, p) + apertures(r, p) +
                   "," + number(r.flowrateSamples[at]) + "," + number(failed ? NAN : band.bandDensity) + "," +
                   number(failed ? NAN : band.bandVelocity) + "," + number(failed ? NAN : band.hydrodynamicFlowrate) +
                   "," + (r.seeds.empty() ? std::string() : std::to_string(r.seeds[at])) + "," +
                   (failed ? "1" : "0") + "," + field(r.failure[at]) + "\n";
        }
    }
    return csv;
}

std::string pointsCsv(const StoredResults& r) {
    std::string csv = "point,label" + sweepHeader(r) +
                      ",aperture,aperture_clear,aperture_over_d,valid_samples,flowrate_mean,flowrate_stderr,"
                      "band_density_mean,band_velocity_mean,J\n";
    const std::size_t S = std::size_t(r.samples);
    for (int p = 0; p < r.points; ++p) {
        int valid = 0;
        for (std::size_t s = 0; s < S; ++s) valid += r.failed[std::size_t(p) * S + s] ? 0 : 1;
        const std::size_t k = std::size_t(p);
        csv += std::to_string(p) + "," + field(r.experiment.pointLabel(p)) + sweepValues(r, p) + apertures(r, p) +
               "," + std::to_string(valid) + "," + number(r.flowrateMean[k]) + "," + number(r.flowrateStderr[k]) +
               "," + number(r.bandDensityMean[k]) + "," + number(r.bandVelocityMean[k]) + "," +
               number(r.hydrodynamicFlowrate[k]) + "\n";
    }
    return csv;
}

}  // namespace hopperlab
