#include "results/PointsRecord.h"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "execution/DurableFile.h"
#include "results/CsvFields.h"

namespace hopperlab {

namespace {

// An empty field is a point without a valid sample (NaN), as Export writes it.
double numberIn(const std::string& field, const std::string& where, const std::string& column) {
    return field.empty() ? NAN : csvNumber(field, where, column);
}

}  // namespace

std::vector<PointRow> parsePointsCsv(const std::string& text, const std::string& path) {
    std::istringstream in(text);
    std::string line;
    if (!std::getline(in, line)) throw std::invalid_argument(path + ": line 1: empty; expected a points table");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> header = csvFields(line, path + ": line 1: ");
    std::map<std::string, std::size_t> column;
    for (std::size_t k = 0; k < header.size(); ++k) column[header[k]] = k;
    const std::vector<std::string> needed = {"point",         "label",         "aperture_over_d",
                                             "valid_samples", "flowrate_mean", "flowrate_stderr"};
    for (const std::string& name : needed)
        if (!column.count(name))
            throw std::invalid_argument(path + ": line 1: no column '" + name +
                                        "'; expected the table of `hopperlab export --per-point`");
    std::vector<PointRow> rows;
    for (int lineNumber = 2; std::getline(in, line); ++lineNumber) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        const std::string where = path + ": line " + std::to_string(lineNumber) + ": ";
        const std::vector<std::string> f = csvFields(line, where);
        if (f.size() != header.size())
            throw std::invalid_argument(where + std::to_string(f.size()) + " column(s), expected " +
                                        std::to_string(header.size()));
        PointRow r;
        const double point = numberIn(f[column["point"]], where, "point");
        if (point != double(rows.size()))
            throw std::invalid_argument(where + "point: expected " + std::to_string(rows.size()) + ", got '" +
                                        f[column["point"]] + "'");
        r.point = int(point);
        r.label = f[column["label"]];
        r.apertureOverD = numberIn(f[column["aperture_over_d"]], where, "aperture_over_d");
        const double valid = numberIn(f[column["valid_samples"]], where, "valid_samples");
        if (!(valid >= 0.0) || valid != std::floor(valid))
            throw std::invalid_argument(where + "valid_samples: '" + f[column["valid_samples"]] +
                                        "' is not a count");
        r.validSamples = int(valid);
        r.flowrate = numberIn(f[column["flowrate_mean"]], where, "flowrate_mean");
        r.flowrateError = numberIn(f[column["flowrate_stderr"]], where, "flowrate_stderr");
        rows.push_back(r);
    }
    return rows;
}

std::vector<PointRow> readPointsCsv(const std::string& path) { return parsePointsCsv(readTableFile(path), path); }

}  // namespace hopperlab
