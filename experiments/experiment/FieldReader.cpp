#include "experiment/FieldReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

namespace hopperlab {

namespace {

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s;
}

}  // namespace

SourceMark markOf(const YAML::Node& n) {
    const YAML::Mark m = n.Mark();
    return {m.line + 1, m.column + 1};
}

void FieldReader::fail(const YAML::Node& n, const std::string& path, const std::string& message) const {
    throw InputError(file_, markOf(n), path, message);
}

void FieldReader::fail(SourceMark m, const std::string& path, const std::string& message) const {
    throw InputError(file_, m, path, message);
}

void FieldReader::expectMap(const YAML::Node& n, const std::string& path,
                            const std::vector<std::string>& allowed) const {
    if (!n.IsMap()) fail(n, path, "expected a map with keys " + join(allowed));
    std::set<std::string> seen;
    for (const auto& kv : n) {
        const std::string key = kv.first.Scalar();
        const std::string full = path.empty() ? key : path + "." + key;
        if (!kv.first.IsScalar()) fail(kv.first, path, "keys must be plain names");
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
            fail(kv.first, full, "unknown key; expected one of " + join(allowed));
        if (!seen.insert(key).second) fail(kv.first, full, "duplicate key");
    }
}

double FieldReader::number(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, "expected a number");
    const std::string& text = n.Scalar();
    std::string lower;
    for (char c : text) lower += char(std::tolower((unsigned char)c));
    if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos)
        fail(n, path, "expected a finite number, got '" + text + "'");
    std::size_t used = 0;
    double v = 0.0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        fail(n, path, "expected a number, got '" + text + "'");
    }
    if (used != text.size()) fail(n, path, "expected a number, got '" + text + "'");
    if (!std::isfinite(v)) fail(n, path, "expected a finite number, got '" + text + "'");
    marks[path] = markOf(n);
    return v;
}

double FieldReader::checked(const YAML::Node& n, const std::string& path, ValueRule rule) const {
    const double v = number(n, path);
    const std::string expected = checkValue(rule, v);
    if (!expected.empty()) fail(n, path, "expected " + expected + ", got " + n.Scalar());
    return v;
}

double FieldReader::parameter(const YAML::Node& n, const std::string& path, const SceneParameter& p) const {
    if (p.rule == ValueRule::Choice) {
        const std::string v = text(n, path);
        std::string expected;
        for (std::size_t k = 0; k < p.choices.size(); ++k) {
            if (v == p.choices[k]) return double(k);
            expected += std::string(k == 0 ? "" : k + 1 == p.choices.size() ? " or " : ", ") + "'" +
                        p.choices[k] + "'";
        }
        fail(n, path, "expected " + expected + ", got '" + v + "'");
    }
    if (p.unsetWord && n.IsScalar() && n.Scalar() == p.unsetWord) {
        marks[path] = markOf(n);
        return NAN;
    }
    return checked(n, path, p.rule);
}

long long FieldReader::integer(const YAML::Node& n, const std::string& path, long long lo, long long hi) const {
    const double v = number(n, path);
    if (v != std::floor(v) || v < double(lo) || v > double(hi))
        fail(n, path, "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                          ", got " + n.Scalar());
    return (long long)v;
}

std::string FieldReader::text(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, "expected a string");
    marks[path] = markOf(n);
    return n.Scalar();
}

bool hasControlBytes(const std::string& s) {
    for (unsigned char c : s)
        if (c < 0x20 || c == 0x7f) return true;
    return false;
}

std::string printable(const std::string& s) {
    std::string out;
    for (unsigned char c : s) {
        if (c < 0x20 || c == 0x7f) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            out += hex;
        } else {
            out += char(c);
        }
    }
    return out;
}

}  // namespace hopperlab
