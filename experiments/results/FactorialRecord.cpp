#include "results/FactorialRecord.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "execution/DurableFile.h"
#include "experiment/SceneParameters.h"
#include "results/CsvFields.h"
#include "results/NumberText.h"

namespace hopperlab {

namespace {

// The columns after the five factors', in the order written; the numbers
// of one cell each column holds are in cellNumbers.
const std::vector<std::string>& numberColumns() {
    static const std::vector<std::string> columns = {
        "q_open", "q_open_stderr",  // the scan
        "best_d", "q_best_d_scan", "q_best_d_scan_stderr",
        "best_h", "q_best_h_scan", "q_best_h_scan_stderr",
        "confirmed",
        "q_open_fresh", "q_open_fresh_stderr",  // the confirmation
        "q_best_d_fresh", "q_best_d_fresh_stderr",
        "q_best_h_fresh", "q_best_h_fresh_stderr",
        "gain_d", "gain_d_stderr", "gain_h", "gain_h_stderr"};
    return columns;
}

// One cell's numbers in numberColumns() order, as pointers, so the writer
// and the reader cannot disagree on which column is which.
std::vector<double*> cellNumbers(GainCell& c) {
    return {&c.open.mean,       &c.open.stderror,
            &c.bestD,           &c.scanBestD.mean,      &c.scanBestD.stderror,
            &c.bestH,           &c.scanBestH.mean,      &c.scanBestH.stderror,
            nullptr,  // confirmed: 0 or 1, not a number of the cell
            &c.openFresh.mean,  &c.openFresh.stderror,
            &c.bestDFresh.mean, &c.bestDFresh.stderror,
            &c.bestHFresh.mean, &c.bestHFresh.stderror,
            &c.gainD,           &c.gainDError,          &c.gainH, &c.gainHError};
}

std::vector<std::string> splitCommas(const std::string& line, std::size_t fields) {
    // The last field (the source path) keeps any comma of its own.
    std::vector<std::string> out;
    std::size_t from = 0;
    while (out.size() + 1 < fields) {
        const std::size_t comma = line.find(',', from);
        if (comma == std::string::npos) break;
        out.push_back(line.substr(from, comma - from));
        from = comma + 1;
    }
    out.push_back(line.substr(from));
    return out;
}

}  // namespace

std::string factorialCsv(const std::vector<GainCell>& cells) {
    std::ostringstream csv;
    for (const std::string& f : verdictFactors()) csv << f << ",";
    for (const std::string& c : numberColumns()) csv << c << ",";
    csv << "source\n";
    for (GainCell c : cells) {
        for (std::size_t f = 0; f < c.values.size(); ++f) {
            const std::string word = findSceneParameter(verdictFactors()[f])->word(c.values[f]);
            csv << (word.empty() ? exactNumber(c.values[f]) : word) << ",";
        }
        // Exact, so that a recorded cell's best D and H are the scan's own
        // (an earlier summary wrote 10 digits, which read back as well).
        for (double* v : cellNumbers(c)) {
            if (v)
                csv << exactNumber(*v) << ",";
            else
                csv << (c.confirmed ? 1 : 0) << ",";
        }
        csv << c.source << "\n";
    }
    return csv.str();
}

std::vector<GainCell> parseFactorialCsv(const std::string& text, const std::string& path) {
    std::istringstream in(text);
    std::string line;
    std::vector<std::string> header;
    for (const std::string& f : verdictFactors()) header.push_back(f);
    for (const std::string& c : numberColumns()) header.push_back(c);
    header.push_back("source");
    if (!std::getline(in, line) || splitCommas(line, header.size() + 1) != header)
        throw std::invalid_argument(path + ": line 1: not a verdict-factorial table (expected the header '" +
                                    [&] {
                                        std::string h;
                                        for (const std::string& c : header) h += (h.empty() ? "" : ",") + c;
                                        return h;
                                    }() +
                                    "')");
    std::vector<GainCell> cells;
    for (int lineNumber = 2; std::getline(in, line); ++lineNumber) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        const std::string where = path + ": line " + std::to_string(lineNumber) + ": ";
        const std::vector<std::string> fields = splitCommas(line, header.size());
        if (fields.size() != header.size())
            throw std::invalid_argument(where + std::to_string(fields.size()) + " column(s), expected " +
                                        std::to_string(header.size()));
        GainCell c;
        for (std::size_t f = 0; f < verdictFactors().size(); ++f) {
            const std::optional<double> v = findSceneParameter(verdictFactors()[f])->valueOf(fields[f]);
            if (!v) throw std::invalid_argument(where + header[f] + ": '" + fields[f] + "' is not a value of it");
            c.values.push_back(*v);
        }
        const std::vector<double*> numbers = cellNumbers(c);
        for (std::size_t k = 0; k < numbers.size(); ++k) {
            const std::string& field = fields[verdictFactors().size() + k];
            const std::string& column = header[verdictFactors().size() + k];
            if (!numbers[k]) {
                if (field != "0" && field != "1")
                    throw std::invalid_argument(where + column + ": expected 0 or 1, got '" + field + "'");
                c.confirmed = field == "1";
                continue;
            }
            *numbers[k] = csvNumber(field, where, column);
        }
        // An unconfirmed cell has no gains; a confirmed one has every number.
        const bool gainsMeasured = std::isfinite(c.gainD) && std::isfinite(c.gainDError) && std::isfinite(c.gainH) &&
                                   std::isfinite(c.gainHError);
        if (c.confirmed != gainsMeasured)
            throw std::invalid_argument(where + (c.confirmed ? "confirmed, but its gains are not numbers"
                                                              : "not confirmed, but it has gains"));
        c.source = fields.back();
        c.label = cellLabel(c.values);
        c.slug = cellSlug(c.values);
        c.recorded = true;
        for (const GainCell& other : cells)
            if (other.slug == c.slug) throw std::invalid_argument(where + "cell " + c.label + " is in the table twice");
        cells.push_back(std::move(c));
    }
    return cells;
}

std::vector<GainCell> readFactorialCsv(const std::string& path) { return parseFactorialCsv(readTableFile(path), path); }

}  // namespace hopperlab
