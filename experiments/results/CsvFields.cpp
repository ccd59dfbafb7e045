#include "results/CsvFields.h"

#include <stdexcept>

#include "results/NumberText.h"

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
    const ExactNumber n = readExactNumber(field);
    if (!n.refusal.empty()) throw std::invalid_argument(where + column + ": '" + field + "' " + n.refusal);
    return n.value;
}

}  // namespace hopperlab
