#include "results/CsvFields.h"

#include <cmath>
#include <stdexcept>

namespace hopperlab {

std::vector<std::string> csvFields(const std::string& line, const std::string& where) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (std::size_t k = 0; k < line.size(); ++k) {
        const char c = line[k];
        if (quoted) {
            if (c == '"' && k + 1 < line.size() && line[k + 1] == '"') out.back() += '"', ++k;
            else if (c == '"') quoted = false;
            else out.back() += c;
        } else if (c == '"' && out.back().empty()) {
            quoted = true;
        } else if (c == ',') {
            out.emplace_back();
        } else {
            out.back() += c;
        }
    }
    if (quoted) throw std::invalid_argument(where + "a quoted field is not closed");
    return out;
}

double csvNumber(const std::string& field, const std::string& where, const std::string& column) {
    std::size_t used = 0;
    double v = NAN;
    try {
        v = std::stod(field, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (field.empty() || used != field.size())
        throw std::invalid_argument(where + column + ": '" + field + "' is not a number");
    return v;
}

}  // namespace hopperlab
