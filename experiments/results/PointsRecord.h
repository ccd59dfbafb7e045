#pragma once
#include <string>
#include <vector>

namespace hopperlab {

// One row of points.csv, the per-point table `hopperlab export --per-point`
// writes (Export.h): what a study's record keeps of each point once its
// results file is gone (results files stay out of git).
struct PointRow {
    int point = 0;
    std::string label;            // "obstacle.diameter = 1.8", as Experiment::pointLabel gives it
    double apertureOverD = 0.0;   // nominal A/d (W/d without obstacle)
    double flowrate = 0.0;        // 1/s, the mean over the valid samples
    double flowrateError = 0.0;   // 1/s, its standard error
    int validSamples = 0;
};

// The rows of a points.csv, by the header's column names (point, label,
// aperture_over_d, valid_samples, flowrate_mean, flowrate_stderr; the other
// columns are skipped). Throws std::invalid_argument naming the file, the
// line and the column of anything that does not parse: a missing column, a
// number that is not one, points out of order.
std::vector<PointRow> parsePointsCsv(const std::string& text, const std::string& path);
std::vector<PointRow> readPointsCsv(const std::string& path);

}  // namespace hopperlab
