#include "cli/CommandLineChecks.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace hopperlab {

namespace {

// Levenshtein distance, for "did you mean".
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// The closest of `names` to `typed`, if close enough to be a typo.
std::string closest(const std::string& typed, const std::vector<std::string>& names) {
    std::string best;
    std::size_t bestDistance = std::max<std::size_t>(2, typed.size() / 3) + 1;
    for (const std::string& n : names) {
        const std::size_t d = editDistance(typed, n);
        if (d < bestDistance || (n.rfind(typed, 0) == 0 && typed.size() >= 3 && d < bestDistance + 8)) {
            best = n;
            bestDistance = d;
        }
    }
    return best;
}

// "a, b, c", for the list of commands.
std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

}  // namespace

namespace {

// A bound as a user would type it: 3600, 0.5, 1e-6, 10000000.
std::string boundText(double v) {
    char text[32];
    if (v == std::floor(v) && std::fabs(v) < 1e15) {
        std::snprintf(text, sizeof text, "%.0f", v);
        return text;
    }
    std::snprintf(text, sizeof text, "%.6g", v);
    std::string s = text;
    // "1e-06" -> "1e-6", "1e+07" -> "1e7"
    if (const auto e = s.find('e'); e != std::string::npos) {
        std::string exponent = s.substr(e + 1);
        const bool negative = exponent[0] == '-';
        exponent.erase(0, exponent.find_first_not_of("+-0"));
        s = s.substr(0, e + 1) + (negative ? "-" : "") + exponent;
    }
    return s;
}

// Decimal notation only (strtod would also take hex and "infinity"), in range.
CLI::Validator rangeValidator(double lo, bool loIncluded, double hi, bool whole, const std::string& expected) {
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const char* begin = text.c_str();
            char* end = nullptr;
            errno = 0;
            const double v = std::strtod(begin, &end);
            bool ok = end != begin && *end == '\0' && errno != ERANGE && std::isfinite(v) &&
                      (loIncluded ? v >= lo : v > lo) && v <= hi &&
                      text.find_first_not_of("0123456789+-.eE") == std::string::npos;
            if (ok && whole) ok = text.find_first_not_of("0123456789+") == std::string::npos;
            return ok ? std::string() : expected + ", got '" + text + "'";
        },
        "", "numberIn");
}

}  // namespace

CLI::Validator numberIn(double lo, double hi, const std::string& what, bool whole) {
    return rangeValidator(lo, true, hi, whole,
                          "expected " + what + " in [" + boundText(lo) + ", " + boundText(hi) + "]");
}

CLI::Validator numberAbove(double lo, double hi, const std::string& what) {
    return rangeValidator(lo, false, hi, false,
                          "expected " + what + " more than " + boundText(lo) + " and at most " +
                              boundText(hi));
}

CLI::Validator notStandardInput(const std::string& what) {
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            return text == "-" ? "expected " + what + "; it cannot be read from standard input ('-')" : "";
        },
        "", "notStandardInput");
}

std::string unknownWord(CLI::App& app, int argc, char** argv) {
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands({})) commands.push_back(sub->get_name());
    int first = 1;
    while (first < argc && argv[first][0] == '-') ++first;  // --help, --version
    if (first >= argc) return "";
    const std::string command = argv[first];
    CLI::App* sub = nullptr;
    for (CLI::App* s : app.get_subcommands({}))
        if (s->get_name() == command) sub = s;
    if (!sub) {
        const std::string near = closest(command, commands);
        return "unknown command '" + command + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?") +
               " (commands: " + joined(commands) + "; hopperlab --help)";
    }
    std::vector<std::string> flags, takingValue;
    for (const CLI::Option* o : sub->get_options()) {
        std::vector<std::string> names;
        for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
        for (const std::string& n : o->get_snames()) names.push_back("-" + n);
        flags.insert(flags.end(), names.begin(), names.end());
        if (o->get_expected_min() > 0) takingValue.insert(takingValue.end(), names.begin(), names.end());
    }
    for (int k = first + 1; k < argc; ++k) {
        std::string word = argv[k];
        if (word == "--") break;
        // "--jobs -inf": the value of a flag is not a flag.
        if (std::find(takingValue.begin(), takingValue.end(), word) != takingValue.end()) {
            ++k;
            continue;
        }
        if (word.size() < 2 || word[0] != '-' || (word[1] != '-' && std::isdigit((unsigned char)word[1])) ||
            (word[1] == '.'))
            continue;
        if (const auto eq = word.find('='); eq != std::string::npos) word.resize(eq);
        if (word[1] != '-' && word.size() > 2) word.resize(2);  // -j4
        if (std::find(flags.begin(), flags.end(), word) != flags.end()) continue;
        std::vector<std::string> longFlags;
        for (const std::string& f : flags)
            if (f.rfind("--", 0) == 0) longFlags.push_back(f);
        const std::string near = closest(word, longFlags);
        return "hopperlab " + command + ": unknown flag '" + word + "'" +
               (near.empty() ? "" : "; did you mean '" + near + "'?") + " (hopperlab " + command + " --help)";
    }
    return "";
}

}  // namespace hopperlab
