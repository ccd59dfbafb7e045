#include "experiment/ExperimentLoader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <sys/stat.h>

#include "experiment/FigureSizes.h"
#include "sim/Hopper.h"
#include "sim/Placement.h"
#include "experiment/SceneParameters.h"
#include "sim/TimeStep.h"

namespace hopperlab {

namespace {

constexpr int kMaxSweepPoints = 100000;
// Limits that keep hostile or mistaken input from costing more than a
// moment to reject: yaml-cpp parses nesting recursively, placementCapacity
// lays out every lattice site of the box, and a step count must fit a
// long long.
constexpr std::size_t kMaxFileBytes = 1 << 20;
constexpr int kMaxNesting = 64;
constexpr double kMaxLatticeSitesPerPoint = 2e6;
// About 10,000 distinct default hoppers (a few seconds); the fuzzer, which
// would spend most of its time there, gets a tenth.
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr double kMaxLatticeSitesPerExperiment = 4e6;
#else
constexpr double kMaxLatticeSitesPerExperiment = 4e7;
#endif
constexpr double kMaxStepsPerSample = 1e12;
constexpr std::size_t kMaxNameBytes = 100;

SourceMark markOf(const YAML::Node& n) {
    const YAML::Mark m = n.Mark();
    return {m.line + 1, m.column + 1};
}

// What yaml-cpp would accept, or choke on, but an experiment file must not
// hold, found before parsing with the place of the first offending
// character: bytes that are not UTF-8, control characters, tabs in the
// indentation, nesting deeper than kMaxNesting (flow brackets or block
// levels; yaml-cpp parses recursively), and a ',' token outside any [...]
// or {...} (yaml-cpp 0.7 loops forever on one at the top level, and it is
// never valid there). The scan knows just enough YAML to skip comments,
// quoted, plain and block scalars, so `name: a[b` or `x: a, b` is text.
void checkText(const std::string& text, const std::string& file) {
    if (text.size() > kMaxFileBytes)
        throw InputError(file, {}, "", "the file has more than 1 MiB; experiment files are smaller");
    auto fail = [&](int line, int column, const std::string& message) {
        throw InputError(file, {line, column}, "", message);
    };
    const std::string tooDeep = "nesting deeper than " + std::to_string(kMaxNesting) + " levels";
    auto at = [&](std::size_t k) { return k < text.size() ? text[k] : '\n'; };
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    auto flowIndicator = [](char c) { return c == ',' || c == '[' || c == ']' || c == '{' || c == '}'; };
    std::vector<int> indents;  // block indentation levels open at this line
    int line = 1, column = 0, flowDepth = 0, lineIndent = 0;
    int blockScalarParent = -1;  // indentation of the line that opened a | or > scalar
    bool lineStart = true, skipLine = false, afterBlank = true, plain = false;
    char quote = 0;  // ' or " inside a quoted scalar
    std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // a byte-order mark
    while (i < text.size()) {
        unsigned char c = static_cast<unsigned char>(text[i]);
        ++column;
        if (c >= 0x80) {
            const int extra = c >= 0xC2 && c <= 0xDF ? 1 : c >= 0xE0 && c <= 0xEF ? 2 : c >= 0xF0 && c <= 0xF4 ? 3 : -1;
            bool valid = extra > 0 && i + std::size_t(extra) < text.size();
            unsigned code = valid ? c & (0x3F >> extra) : 0;
            for (int k = 1; valid && k <= extra; ++k) {
                const unsigned char next = static_cast<unsigned char>(text[i + k]);
                valid = (next & 0xC0) == 0x80;
                code = (code << 6) | (next & 0x3F);
            }
            // Overlong forms, UTF-16 surrogates and code points past U+10FFFF.
            if (valid && ((extra == 2 && code < 0x800) || (extra == 3 && code < 0x10000) ||
                          (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF))
                valid = false;
            if (!valid) {
                char hex[8];
                std::snprintf(hex, sizeof hex, "0x%02X", c);
                fail(line, column, std::string("byte ") + hex + " is not UTF-8; experiment files must be UTF-8 text");
            }
            i += std::size_t(extra);
            c = 'a';  // a letter as far as YAML is concerned
        } else if (c == '\r' && at(i + 1) != '\n') {
            // A carriage return alone is a line break to yaml-cpp but not to
            // this scan (it would miss a ',' outside [...] on the next line,
            // on which yaml-cpp 0.7 loops forever: " : \r[\n," hangs it).
            fail(line, column, "a carriage return without a line feed; experiment files use LF or CRLF line endings");
        } else if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
            char code[16];
            std::snprintf(code, sizeof code, "U+%04X", c);
            fail(line, column, std::string("control character ") + code + " is not allowed in an experiment file");
        }
        ++i;
        if (c == '\n') {
            ++line;
            column = 0;
            lineStart = afterBlank = true;
            skipLine = plain = false;
            continue;
        }
        if (quote) {
            if (c == '\\' && quote == '"' && at(i) != '\n' && static_cast<unsigned char>(at(i)) < 0x80) {
                ++i, ++column;
            } else if (c == static_cast<unsigned char>(quote)) {
                if (quote == '\'' && at(i) == '\'')
                    ++i, ++column;  // '' inside '...'
                else
                    quote = 0;
            }
            continue;
        }
        if (lineStart && c != ' ') {
            lineStart = false;
            lineIndent = column;
            // The content lines of a | or > scalar are more indented than its parent.
            if (blockScalarParent >= 0 && (column > blockScalarParent || c == '\r'))
                skipLine = true;
            else if (c != '\r')
                blockScalarParent = -1;
            if (!skipLine && c == '\t' && flowDepth == 0)
                fail(line, column, "a tab in the indentation; YAML indents with spaces only");
            if (!skipLine && c != '#' && c != '\r' && flowDepth == 0) {
                while (!indents.empty() && indents.back() >= column) indents.pop_back();
                indents.push_back(column);
                if (int(indents.size()) > kMaxNesting) fail(line, column, tooDeep);
            }
            // yaml-cpp reads a '%' in the first column as a directive, to the end of the line.
            if (!skipLine && column == 1 && c == '%' && flowDepth == 0) {
                skipLine = true;
                continue;
            }
            // "---" and "..." mark documents; a node may follow.
            if (!skipLine && column == 1 &&
                (text.compare(i - 1, 3, "---") == 0 || text.compare(i - 1, 3, "...") == 0) && blank(at(i + 2))) {
                i += 2, column += 2;
                continue;
            }
        }
        if (skipLine || c == '\r') continue;
        if (c == ' ' || c == '\t') {
            afterBlank = true;
            continue;
        }
        const bool separated = afterBlank;
        afterBlank = false;
        if (c == '#' && separated) {
            skipLine = true;  // a comment, to the end of the line
            continue;
        }
        if (plain) {
            // A plain scalar ends at ": ", and in [...] or {...} at , [ ] { }.
            if (c == ':' && (blank(at(i)) || (flowDepth > 0 && flowIndicator(at(i))))) {
                plain = false;
                continue;
            }
            if (flowDepth == 0 || !flowIndicator(char(c))) continue;
            plain = false;
        }
        if (c == ',' && flowDepth == 0) fail(line, column, "',' outside a [...] or {...} list");
        if (c == '"' || c == '\'') {
            quote = char(c);
        } else if (c == '[' || c == '{') {
            if (++flowDepth > kMaxNesting) fail(line, column, tooDeep);
        } else if (c == ']' || c == '}') {
            if (flowDepth > 0) --flowDepth;
        } else if ((c == '-' || c == '?' || c == ':') && (blank(at(i)) || (flowDepth > 0 && flowIndicator(at(i))))) {
            // "- - - x": compact block sequences nest on one line.
            if (c == '-' && flowDepth == 0) {
                indents.push_back(column + 1);
                if (int(indents.size()) > kMaxNesting) fail(line, column, tooDeep);
            }
        } else if (c == '&' || c == '!' || c == '*') {
            // An anchor, tag or alias name (yaml-cpp ends it at a flow indicator too).
            while (!blank(at(i)) && !flowIndicator(at(i))) ++i, ++column;
        } else if ((c == '|' || c == '>') && flowDepth == 0) {
            blockScalarParent = lineIndent;
            skipLine = true;  // the header's indicators and comment
        } else if (c != ',') {
            plain = true;
        }
    }
}

// Carries the file name and the mark of each field read, so checks made
// after parsing (at sweep points) can still point at the right line.
class Reader {
public:
    Reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const YAML::Node& n, const std::string& path,
                           const std::string& message) const {
        throw InputError(file_, markOf(n), path, message);
    }
    [[noreturn]] void fail(SourceMark m, const std::string& path, const std::string& message) const {
        throw InputError(file_, m, path, message);
    }

    // A map whose keys must all be in `allowed`; duplicate keys are errors
    // (yaml-cpp keeps both, silently using the first).
    void expectMap(const YAML::Node& n, const std::string& path,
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

    double number(const YAML::Node& n, const std::string& path) const {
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

    double checked(const YAML::Node& n, const std::string& path, ValueRule rule) const {
        const double v = number(n, path);
        const std::string expected = checkValue(rule, v);
        if (!expected.empty()) fail(n, path, "expected " + expected + ", got " + n.Scalar());
        return v;
    }

    // A scene parameter's value: a number checked by its rule, the index of
    // one of its choices, or NaN for its unset word.
    double parameter(const YAML::Node& n, const std::string& path, const SceneParameter& p) const {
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

    long long integer(const YAML::Node& n, const std::string& path, long long lo,
                      long long hi) const {
        const double v = number(n, path);
        if (v != std::floor(v) || v < double(lo) || v > double(hi))
            fail(n, path, "expected a whole number from " + std::to_string(lo) + " to " +
                              std::to_string(hi) + ", got " + n.Scalar());
        return (long long)v;
    }

    std::string text(const YAML::Node& n, const std::string& path) const {
        if (!n.IsScalar()) fail(n, path, "expected a string");
        marks[path] = markOf(n);
        return n.Scalar();
    }

    const std::string& file() const { return file_; }
    mutable std::map<std::string, SourceMark> marks;

private:
    static std::string join(const std::vector<std::string>& v) {
        std::string s;
        for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
        return s;
    }
    std::string file_;
};

bool isNone(const YAML::Node& n) {
    return n.IsNull() || (n.IsScalar() && (n.Scalar() == "none" || n.Scalar() == "null"));
}

// Keys of one `scene:` subsection, taken from the parameter table.
std::vector<std::string> keysUnder(const std::string& section) {
    std::vector<std::string> keys;
    for (const SceneParameter& p : sceneParameters()) {
        const std::string path = p.path;
        if (path.rfind(section + ".", 0) == 0) keys.push_back(path.substr(section.size() + 1));
    }
    return keys;
}

void readSceneSection(const Reader& r, const YAML::Node& node, const std::string& section,
                      SceneDef& scene) {
    r.expectMap(node, "scene." + section, keysUnder(section));
    for (const auto& kv : node) {
        const std::string path = section + "." + kv.first.Scalar();
        const SceneParameter* p = findSceneParameter(path);
        p->set(scene, r.parameter(kv.second, "scene." + path, *p));
    }
}

void readScene(const Reader& r, const YAML::Node& node, SceneDef& scene) {
    r.expectMap(node, "scene",
                {"box", "hopper", "obstacle", "particles", "contact", "gravity", "refill"});
    scene.hopper.obstacle.reset();  // absent means none
    for (const auto& kv : node) {
        const std::string key = kv.first.Scalar();
        if (key == "gravity") {
            scene.gravity = r.checked(kv.second, "scene.gravity", ValueRule::NonNegative);
        } else if (key == "refill") {
            const SceneParameter& p = *findSceneParameter("refill");
            p.set(scene, r.parameter(kv.second, "scene.refill", p));
        } else if (key == "obstacle") {
            if (isNone(kv.second)) continue;
            scene.hopper.obstacle = ObstacleDef{};
            r.marks["scene.obstacle"] = markOf(kv.second);
            readSceneSection(r, kv.second, key, scene);
        } else {
            readSceneSection(r, kv.second, key, scene);
        }
    }
}

Integrator readIntegrator(const Reader& r, const YAML::Node& v, const std::string& path) {
    const std::string name = r.text(v, path);
    for (const auto& [known, integrator] : integratorNames())
        if (name == known) return integrator;
    r.fail(v, path, "expected 'velocity_verlet' or 'gear5', got '" + name + "'");
}

void readRun(const Reader& r, const YAML::Node& node, Experiment& e) {
    r.expectMap(node, "run", {"duration", "warmup", "dt", "dt_fraction", "samples", "seed", "band",
                              "integrator"});
    RunDef& run = e.run;
    for (const auto& kv : node) {
        const std::string key = kv.first.Scalar(), path = "run." + key;
        const YAML::Node& v = kv.second;
        if (key == "duration") {
            run.duration = r.checked(v, path, ValueRule::Positive);
        } else if (key == "warmup") {
            run.warmup = r.checked(v, path, ValueRule::NonNegative);
        } else if (key == "dt") {
            if (v.IsScalar() && v.Scalar() == "auto") {
                e.dtAuto = true;
                run.dt = 0.0;
                r.marks[path] = markOf(v);
            } else {
                e.dtAuto = false;
                run.dt = r.checked(v, path, ValueRule::Positive);
            }
        } else if (key == "dt_fraction") {
            run.dtFraction = r.checked(v, path, ValueRule::Positive);
            if (run.dtFraction > 0.2)
                r.fail(v, path, "expected at most 0.2 (dt = t_c / 5 is the stability limit)");
        } else if (key == "samples") {
            run.samples = int(r.integer(v, path, 1, 100000));
        } else if (key == "seed") {
            run.seed = std::uint64_t(r.integer(v, path, 0, (1LL << 53)));
        } else if (key == "integrator") {
            run.integrator = readIntegrator(r, v, path);
        } else if (key == "band") {
            r.expectMap(v, path, {"half_height", "snapshots"});
            for (const auto& b : v) {
                const std::string bk = b.first.Scalar();
                if (bk == "half_height")
                    run.band.halfHeight = r.checked(b.second, path + ".half_height", ValueRule::Positive);
                else
                    run.band.snapshots = int(r.integer(b.second, path + ".snapshots", 0, 1000000));
            }
        }
    }
    if (run.warmup >= run.duration)
        r.fail(r.marks.count("run.warmup") ? r.marks["run.warmup"] : markOf(node), "run.warmup",
               "must be shorter than run.duration (" + std::to_string(run.duration) + " s)");
}

SweepAxis readAxis(const Reader& r, const YAML::Node& node, const std::string& path) {
    r.expectMap(node, path, {"parameter", "values", "from", "to", "step"});
    SweepAxis axis;
    axis.mark = markOf(node);
    if (!node["parameter"]) r.fail(node, path, "missing 'parameter' (a scene path such as obstacle.diameter)");
    axis.parameter = r.text(node["parameter"], path + ".parameter");
    const SceneParameter* p = findSceneParameter(axis.parameter);
    if (!p) {
        std::string known;
        for (const SceneParameter& q : sceneParameters()) known += std::string(known.empty() ? "" : ", ") + q.path;
        r.fail(node["parameter"], path + ".parameter",
               "unknown scene parameter '" + axis.parameter + "'; expected one of " + known);
    }
    const bool obstacleAxis = axis.parameter.rfind("obstacle.", 0) == 0;
    auto value = [&](const YAML::Node& v, const std::string& vpath) -> SweepValue {
        if (obstacleAxis && isNone(v)) return std::nullopt;
        const double x = r.parameter(v, vpath, *p);
        // A NaN value would read as "no obstacle" or a failed sample downstream.
        if (std::isnan(x)) r.fail(v, vpath, "a sweep takes values, not '" + std::string(p->unsetWord) + "'");
        return x;
    };
    const bool hasValues = bool(node["values"]);
    const bool hasRange = node["from"] || node["to"] || node["step"];
    if (hasValues == hasRange)
        r.fail(node, path, "give either 'values: [...]' or 'from', 'to' and 'step'");
    if (hasRange && p->rule == ValueRule::Choice)
        r.fail(node, path, "'" + axis.parameter + "' is a choice: give 'values: [...]' with its words");
    if (hasValues) {
        const YAML::Node& list = node["values"];
        if (!list.IsSequence()) r.fail(list, path + ".values", "expected a list of values");
        if (list.size() == 0) r.fail(list, path + ".values", "expected at least one value");
        if (list.size() > std::size_t(kMaxSweepPoints))
            r.fail(list, path + ".values", "more than " + std::to_string(kMaxSweepPoints) + " values");
        for (std::size_t k = 0; k < list.size(); ++k)
            axis.values.push_back(value(list[k], path + ".values[" + std::to_string(k) + "]"));
    } else {
        for (const char* k : {"from", "to", "step"})
            if (!node[k]) r.fail(node, path, std::string("missing '") + k + "' of the range");
        const double from = *value(node["from"], path + ".from");
        const double to = *value(node["to"], path + ".to");
        const double step = r.number(node["step"], path + ".step");
        if (step == 0.0) r.fail(node["step"], path + ".step", "must not be zero");
        if ((to - from) / step < 0.0)
            r.fail(node["step"], path + ".step", "has the wrong sign to go from " +
                                                     node["from"].Scalar() + " to " + node["to"].Scalar());
        const double count = std::floor((to - from) / step + 1e-9) + 1.0;
        if (!(count <= kMaxSweepPoints)) {
            // An astronomic count (1e300 / 1e-300 is infinite) is not a long long.
            std::ostringstream points;
            if (count < 1e18)
                points << (long long)count;
            else
                points << "more than 10^18";
            r.fail(node, path, "the range has " + points.str() + " points; at most " +
                                   std::to_string(kMaxSweepPoints) + " are allowed");
        }
        for (int k = 0; k < int(count); ++k) {
            // Round to 12 significant digits so 0.1-steps give 1.3, not 1.2999999999999998.
            char rounded[32];
            std::snprintf(rounded, sizeof rounded, "%.12g", from + k * step);
            const double v = std::strtod(rounded, nullptr);
            const std::string expected = checkValue(p->rule, v);
            if (!expected.empty())
                r.fail(node, path, "point " + std::to_string(v) + " is not " + expected);
            axis.values.push_back(v);
        }
    }
    return axis;
}

// One item of `sweep:`: a plain axis, or `union: [axis, ...]`, whose
// members are plain axes.
SweepAxis readSweepItem(const Reader& r, const YAML::Node& node, const std::string& path) {
    if (!node.IsMap() || !node["union"]) return readAxis(r, node, path);
    for (const auto& kv : node)
        if (kv.first.IsScalar() && kv.first.Scalar() != "union")
            r.fail(kv.first, path + "." + kv.first.Scalar(),
                   "a union holds only 'union: [axis, ...]'; give this key in one of its axes");
    r.expectMap(node, path, {"union"});  // duplicate or non-scalar keys
    const YAML::Node& list = node["union"];
    const std::string upath = path + ".union";
    if (!list.IsSequence()) r.fail(list, upath, "expected a list of axes {parameter, values | from, to, step}");
    if (list.size() == 0) r.fail(list, upath, "expected at least one axis");
    SweepAxis u;
    u.mark = markOf(node);
    for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string mpath = upath + "[" + std::to_string(k) + "]";
        if (list[k].IsMap() && list[k]["union"])
            r.fail(list[k], mpath, "a union cannot hold another union; list its axes in the outer one");
        u.members.push_back(readAxis(r, list[k], mpath));
        // Checked after each member, so many long ranges are refused before
        // they are all expanded.
        if (u.size() > kMaxSweepPoints)
            r.fail(node, path, "the union has " + std::to_string(u.size()) + " points; at most " +
                                   std::to_string(kMaxSweepPoints) + " are allowed");
    }
    return u;
}

AccuracyDef readAccuracy(const Reader& r, const YAML::Node& node) {
    const std::string path = "accuracy";
    r.expectMap(node, path, {"dt_fractions", "integrators", "sample_counts", "durations"});
    AccuracyDef a;
    auto list = [&](const char* key) -> YAML::Node {
        const YAML::Node n = node[key];
        if (!n.IsSequence() || n.size() == 0) r.fail(n, path + "." + key, "expected a non-empty list");
        return n;
    };
    auto item = [&](const char* key, std::size_t k) { return path + "." + key + "[" + std::to_string(k) + "]"; };
    if (node["dt_fractions"]) {
        const YAML::Node n = list("dt_fractions");
        a.dtFractions.clear();
        for (std::size_t k = 0; k < n.size(); ++k) {
            a.dtFractions.push_back(r.checked(n[k], item("dt_fractions", k), ValueRule::Positive));
            if (a.dtFractions.back() > 0.2)
                r.fail(n[k], item("dt_fractions", k), "expected at most 0.2 (t_c / 5, the stability limit)");
        }
    }
    if (node["integrators"]) {
        const YAML::Node n = list("integrators");
        a.integrators.clear();
        for (std::size_t k = 0; k < n.size(); ++k) a.integrators.push_back(readIntegrator(r, n[k], item("integrators", k)));
    }
    if (node["sample_counts"]) {
        const YAML::Node n = list("sample_counts");
        a.sampleCounts.clear();
        for (std::size_t k = 0; k < n.size(); ++k)
            a.sampleCounts.push_back(int(r.integer(n[k], item("sample_counts", k), 1, 100000)));
    }
    if (node["durations"]) {
        const YAML::Node n = list("durations");
        a.durations.clear();
        for (std::size_t k = 0; k < n.size(); ++k)
            a.durations.push_back(r.checked(n[k], item("durations", k), ValueRule::Positive));
    }
    return a;
}

ImageSize readSize(const Reader& r, const YAML::Node& n, const std::string& path) {
    if (!n.IsSequence() || n.size() != 2) r.fail(n, path, "expected [width, height] in pixels");
    r.marks[path] = markOf(n);
    return {int(r.integer(n[0], path + "[0]", 16, 16384)), int(r.integer(n[1], path + "[1]", 16, 16384))};
}

std::vector<int> readIndices(const Reader& r, const YAML::Node& n, const std::string& path) {
    if (!n.IsSequence() || n.size() == 0) r.fail(n, path, "expected a non-empty list of indices");
    std::vector<int> v;
    for (std::size_t k = 0; k < n.size(); ++k)
        v.push_back(int(r.integer(n[k], path + "[" + std::to_string(k) + "]", 0, 1000000)));
    r.marks[path] = markOf(n);
    return v;
}

// Names are checked after YAML unescaping: "a\u0000b", "a\nb" and "\e[31m"
// are control bytes here, which the raw-text check never sees.
bool hasControlBytes(const std::string& s) {
    for (unsigned char c : s)
        if (c < 0x20 || c == 0x7f) return true;
    return false;
}

// The name as a message may show it: control bytes as \xNN.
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

// A file name an output may take in the output folder: "" when fine.
std::string outputNameProblem(const std::string& name) {
    if (hasControlBytes(name)) return "a control character (" + printable(name) + ")";
    if (name == "." || name == ".." || name[0] == '.') return "a name starting with '.' ('" + name + "')";
    if (name.size() > 255) return "a name longer than 255 bytes";
    return "";
}

SnapshotOutputs readSnapshots(const Reader& r, const YAML::Node& node) {
    const std::string path = "outputs.snapshots";
    r.expectMap(node, path, {"times", "every", "samples", "points", "size", "speed_max"});
    SnapshotOutputs s;
    if (bool(node["times"]) == bool(node["every"]))
        r.fail(node, path, "give either 'times: [...]' or 'every: seconds'");
    if (node["times"]) {
        const YAML::Node& t = node["times"];
        if (!t.IsSequence() || t.size() == 0) r.fail(t, path + ".times", "expected a non-empty list of times in s");
        for (std::size_t k = 0; k < t.size(); ++k)
            s.times.push_back(r.checked(t[k], path + ".times[" + std::to_string(k) + "]", ValueRule::NonNegative));
        r.marks[path + ".times"] = markOf(t);
    } else {
        s.every = r.checked(node["every"], path + ".every", ValueRule::Positive);
        r.marks[path + ".times"] = markOf(node["every"]);
    }
    if (node["samples"]) s.samples = readIndices(r, node["samples"], path + ".samples");
    if (node["points"]) s.points = readIndices(r, node["points"], path + ".points");
    if (node["size"]) s.size = readSize(r, node["size"], path + ".size");
    if (node["speed_max"]) s.speedMax = r.checked(node["speed_max"], path + ".speed_max", ValueRule::Positive);
    return s;
}

const std::vector<std::pair<std::string, TrajectoryFormat>>& trajectoryFormatNames() {
    static const std::vector<std::pair<std::string, TrajectoryFormat>> names = {
        {"h5md", TrajectoryFormat::H5md}, {"extxyz", TrajectoryFormat::Extxyz}};
    return names;
}

TrajectoryOutputs readTrajectory(const Reader& r, const YAML::Node& node) {
    const std::string path = "outputs.trajectory";
    r.expectMap(node, path, {"every", "samples", "points", "format"});
    TrajectoryOutputs t;
    if (!node["every"]) r.fail(node, path, "missing 'every': the seconds between two frames written");
    t.every = r.checked(node["every"], path + ".every", ValueRule::Positive);
    r.marks[path + ".every"] = markOf(node["every"]);
    if (node["samples"]) t.samples = readIndices(r, node["samples"], path + ".samples");
    if (node["points"]) t.points = readIndices(r, node["points"], path + ".points");
    if (node["format"]) {
        const std::string name = r.text(node["format"], path + ".format");
        bool known = false;
        for (const auto& [word, format] : trajectoryFormatNames())
            if (word == name) t.format = format, known = true;
        if (!known) r.fail(node["format"], path + ".format", "unknown format '" + name + "'; expected h5md or extxyz");
    }
    return t;
}

PanelOutputs readPanel(const Reader& r, const YAML::Node& node, const std::string& path) {
    r.expectMap(node, path, {"time", "sample", "points", "size", "speed_max"});
    PanelOutputs p;
    if (node["time"]) p.time = r.checked(node["time"], path + ".time", ValueRule::NonNegative);
    r.marks[path + ".time"] = markOf(node["time"] ? node["time"] : node);
    if (node["sample"]) p.sample = int(r.integer(node["sample"], path + ".sample", 0, 1000000));
    r.marks[path + ".sample"] = markOf(node["sample"] ? node["sample"] : node);
    if (node["points"]) p.points = readIndices(r, node["points"], path + ".points");
    if (node["size"]) p.size = readSize(r, node["size"], path + ".size");
    if (node["speed_max"]) p.speedMax = r.checked(node["speed_max"], path + ".speed_max", ValueRule::Positive);
    return p;
}

const std::vector<std::pair<std::string, PlotType>>& plotTypeNames() {
    static const std::vector<std::pair<std::string, PlotType>> names = {
        {"flowrate_vs_parameter", PlotType::FlowrateVsParameter},
        {"flowrate_vs_aperture", PlotType::FlowrateVsAperture},
        {"band_vs_parameter", PlotType::BandVsParameter},
        {"velocity_density", PlotType::VelocityDensity},
        {"optimum_vs_parameter", PlotType::OptimumVsParameter},
    };
    return names;
}

}  // namespace

const std::vector<std::pair<std::string, Integrator>>& integratorNames() {
    static const std::vector<std::pair<std::string, Integrator>> names = {
        {"velocity_verlet", Integrator::VelocityVerlet}, {"gear5", Integrator::Gear5}};
    return names;
}

std::string integratorName(Integrator integrator) {
    for (const auto& [name, i] : integratorNames())
        if (i == integrator) return name;
    return "?";
}

std::string trajectoryFormatName(TrajectoryFormat format) {
    for (const auto& [name, f] : trajectoryFormatNames())
        if (f == format) return name;
    return "?";
}

std::string plotTypeName(PlotType type) {
    for (const auto& [name, t] : plotTypeNames())
        if (t == type) return name;
    return "?";
}

namespace {

PlotOutputs readPlot(const Reader& r, const YAML::Node& node, const std::string& path) {
    r.expectMap(node, path, {"type", "x", "curves", "file", "size"});
    PlotOutputs p;
    if (!node["type"]) r.fail(node, path, "missing 'type'");
    const std::string type = r.text(node["type"], path + ".type");
    bool known = false;
    std::string all;
    for (const auto& [name, t] : plotTypeNames()) {
        all += (all.empty() ? "" : ", ") + name;
        if (name == type) p.type = t, known = true;
    }
    if (!known) r.fail(node["type"], path + ".type", "unknown plot type '" + type + "'; expected one of " + all);
    if (node["x"]) p.x = r.text(node["x"], path + ".x");
    if (node["curves"]) p.curves = r.text(node["curves"], path + ".curves");
    if (node["file"]) {
        p.file = r.text(node["file"], path + ".file");
        if (p.file.find('/') != std::string::npos || p.file.size() < 5 ||
            p.file.substr(p.file.size() - 4) != ".png")
            r.fail(node["file"], path + ".file", "expected a plain file name ending in .png");
        if (const std::string problem = outputNameProblem(p.file); !problem.empty())
            r.fail(node["file"], path + ".file", "expected a plain file name ending in .png, not " + problem);
    }
    if (node["size"]) p.size = readSize(r, node["size"], path + ".size");
    r.marks[path] = markOf(node);
    return p;
}

void readOutputs(const Reader& r, const YAML::Node& node, OutputsDef& out) {
    r.expectMap(node, "outputs", {"results", "snapshots", "trajectory", "panels", "plots"});
    if (node["results"]) {
        out.resultsFile = r.text(node["results"], "outputs.results");
        if (out.resultsFile.empty() || out.resultsFile.find('/') != std::string::npos)
            r.fail(node["results"], "outputs.results", "expected a plain file name such as results.h5");
        if (const std::string problem = outputNameProblem(out.resultsFile); !problem.empty())
            r.fail(node["results"], "outputs.results", "expected a plain file name such as results.h5, not " + problem);
    }
    if (node["snapshots"]) out.snapshots = readSnapshots(r, node["snapshots"]);
    if (node["trajectory"]) out.trajectory = readTrajectory(r, node["trajectory"]);
    auto list = [&](const char* key) {
        const YAML::Node& n = node[key];
        if (!n.IsSequence()) r.fail(n, std::string("outputs.") + key, "expected a list");
        return n;
    };
    if (node["panels"]) {
        const YAML::Node n = list("panels");
        for (std::size_t k = 0; k < n.size(); ++k)
            out.panels.push_back(readPanel(r, n[k], "outputs.panels[" + std::to_string(k) + "]"));
    }
    if (node["plots"]) {
        const YAML::Node n = list("plots");
        for (std::size_t k = 0; k < n.size(); ++k)
            out.plots.push_back(readPlot(r, n[k], "outputs.plots[" + std::to_string(k) + "]"));
    }
}

// Checks of the outputs against the run and the sweep, which the command
// line may change (--samples, --duration).
void validateOutputs(const Experiment& e) {
    Reader r(e.sourcePath);
    auto at = [&](const std::string& path) {
        auto it = e.marks.find(path);
        return it != e.marks.end() ? it->second : SourceMark{};
    };
    auto checkIndices = [&](const std::vector<int>& v, int limit, const std::string& path, const char* what) {
        for (int i : v)
            if (i >= limit)
                r.fail(at(path), path, std::string(what) + " " + std::to_string(i) + " does not exist; there are " +
                                           std::to_string(limit));
    };
    auto checkTime = [&](double t, const std::string& path) {
        if (t > e.run.duration)
            r.fail(at(path), path, "time " + std::to_string(t) + " s is past run.duration (" +
                                       std::to_string(e.run.duration) + " s)");
    };
    if (const auto& s = e.outputs.snapshots) {
        // Before resolving `every`, which would list every frame time.
        if ((s->every && e.run.duration / *s->every >= 100000) || s->times.size() > 100000)
            r.fail(at("outputs.snapshots.times"), "outputs.snapshots.times", "more than 100000 frames per sample");
        for (double t : s->resolvedTimes(e.run.duration)) checkTime(t, "outputs.snapshots.times");
        checkIndices(s->samples, e.run.samples, "outputs.snapshots.samples", "sample");
        checkIndices(s->points, e.pointCount(), "outputs.snapshots.points", "point");
        if (const std::string problem = snapshotSizeProblem(s->size, 1, s->speedMax); !problem.empty())
            r.fail(at("outputs.snapshots.size"), "outputs.snapshots.size", problem);
    }
    if (const auto& t = e.outputs.trajectory) {
        if (e.run.duration / t->every >= 100000)
            r.fail(at("outputs.trajectory.every"), "outputs.trajectory.every", "more than 100000 frames per sample");
        checkIndices(t->samples, e.run.samples, "outputs.trajectory.samples", "sample");
        checkIndices(t->points, e.pointCount(), "outputs.trajectory.points", "point");
    }
    for (std::size_t k = 0; k < e.outputs.panels.size(); ++k) {
        const PanelOutputs& p = e.outputs.panels[k];
        const std::string path = "outputs.panels[" + std::to_string(k) + "]";
        checkTime(p.time, path + ".time");
        checkIndices({p.sample}, e.run.samples, path + ".sample", "sample");
        checkIndices(p.points, e.pointCount(), path + ".points", "point");
        // A panel draws its points side by side: each needs its share of the width.
        const int scenes = p.points.empty() ? e.pointCount() : int(p.points.size());
        if (const std::string problem = snapshotSizeProblem(p.size, scenes, p.speedMax); !problem.empty())
            r.fail(at(path + ".size"), path + ".size", problem);
    }
    auto swept = [&](const std::string& parameter) { return e.axisOf(parameter) >= 0; };
    for (std::size_t k = 0; k < e.outputs.plots.size(); ++k) {
        const PlotOutputs& p = e.outputs.plots[k];
        const std::string path = "outputs.plots[" + std::to_string(k) + "]";
        if (const std::string problem = plotSizeProblem(p.size); !problem.empty())
            r.fail(at(path + ".size"), path + ".size", problem);
        const bool needsX = p.type == PlotType::FlowrateVsParameter || p.type == PlotType::BandVsParameter ||
                            p.type == PlotType::OptimumVsParameter;
        if (needsX && p.x.empty()) r.fail(at(path), path + ".x", "missing: the swept parameter to plot against");
        if (!p.x.empty() && !swept(p.x))
            r.fail(at(path), path + ".x", "'" + p.x + "' is not a sweep parameter of this experiment");
        if (!p.curves.empty() && (!swept(p.curves) || p.curves == p.x))
            r.fail(at(path), path + ".curves", "'" + p.curves + "' is not another sweep parameter of this experiment");
        if (p.type != PlotType::OptimumVsParameter) continue;
        // The best flowrate is taken over an obstacle dimension at each x, so
        // x must vary on its own axis and some other axis must scan D or H.
        if (e.sweep[e.axisOf(p.x)].isUnion())
            r.fail(at(path), path + ".x",
                   "'" + p.x + "' is swept by a union member; plot the optimum against a whole axis such as hopper.angle");
        bool optimised = false;
        for (const std::string& q : {std::string("obstacle.diameter"), std::string("obstacle.height")})
            optimised = optimised || (q != p.x && swept(q));
        if (!optimised)
            r.fail(at(path), path + ".type",
                   "optimum_vs_parameter needs an obstacle.diameter or obstacle.height axis (or union member) "
                   "besides x to take the best flowrate over");
    }
}

}  // namespace

Experiment parseExperiment(const std::string& text, const std::string& sourceName) {
    Reader r(sourceName);
    checkText(text, sourceName);
    std::vector<YAML::Node> documents;
    try {
        documents = YAML::LoadAll(text);
    } catch (const YAML::DeepRecursion& ex) {
        throw InputError(sourceName, {ex.mark.line + 1, ex.mark.column + 1}, "",
                         "nesting deeper than the YAML parser allows");
    } catch (const YAML::Exception& ex) {
        throw InputError(sourceName, {ex.mark.line + 1, ex.mark.column + 1}, "",
                         "YAML syntax error: " + ex.msg);
    }
    if (documents.size() > 1)
        r.fail(documents[1], "", "a second YAML document or top-level value; an experiment file holds one map");
    if (documents.empty() || documents[0].IsNull())
        r.fail(SourceMark{1, 1}, "", "the file is empty; expected a map with keys name, scene, run, sweep, outputs");
    const YAML::Node root = documents[0];
    if (!root.IsMap()) r.fail(root, "", "expected a map with keys name, scene, run, sweep, outputs");
    r.expectMap(root, "", {"name", "description", "scene", "run", "sweep", "outputs", "accuracy"});
    Experiment e;
    e.sourcePath = sourceName;
    e.sourceText = text;
    e.scene.hopper.obstacle.reset();
    if (root["name"]) {
        e.name = r.text(root["name"], "name");
        // The name is the default output folder, out/<name>.
        if (e.name.empty() || e.name.size() > kMaxNameBytes || e.name.find_first_of("/\\") != std::string::npos ||
            e.name[0] == '.')
            r.fail(root["name"], "name",
                   "expected a plain folder name (no '/', not starting with '.', at most 100 bytes), got '" +
                       printable(e.name) + "'");
        if (hasControlBytes(e.name))
            r.fail(root["name"], "name",
                   "expected a plain folder name without control characters, got '" + printable(e.name) + "'");
    }
    if (root["description"]) r.text(root["description"], "description");
    if (root["scene"]) readScene(r, root["scene"], e.scene);
    if (root["run"]) readRun(r, root["run"], e);
    if (root["sweep"]) {
        const YAML::Node& s = root["sweep"];
        // Checked after each axis, so many long axes are refused before
        // their values are all read.
        double points = 1.0;
        auto add = [&](SweepAxis axis) {
            points *= double(axis.size());
            if (points > kMaxSweepPoints)
                r.fail(s, "sweep", "the axes nest to " + std::to_string((long long)points) +
                                       " points; at most " + std::to_string(kMaxSweepPoints) + " are allowed");
            e.sweep.push_back(std::move(axis));
        };
        if (s.IsMap()) {
            add(readSweepItem(r, s, "sweep"));
        } else if (s.IsSequence()) {
            for (std::size_t k = 0; k < s.size(); ++k) add(readSweepItem(r, s[k], "sweep[" + std::to_string(k) + "]"));
        } else {
            r.fail(s, "sweep", "expected an axis {parameter, values | from, to, step} or a list of them");
        }
        std::set<std::string> seen;
        for (std::size_t k = 0; k < e.sweep.size(); ++k) {
            const std::string path = s.IsMap() ? "sweep" : "sweep[" + std::to_string(k) + "]";
            const SweepAxis& a = e.sweep[k];
            if (!a.isUnion() && !seen.insert(a.parameter).second)
                r.fail(a.mark, path + ".parameter", "'" + a.parameter + "' is swept twice");
            for (std::size_t m = 0; m < a.members.size(); ++m)
                if (!seen.insert(a.members[m].parameter).second)
                    r.fail(a.members[m].mark, path + ".union[" + std::to_string(m) + "].parameter",
                           "'" + a.members[m].parameter + "' is swept twice");
        }
    }
    if (root["outputs"]) readOutputs(r, root["outputs"], e.outputs);
    if (root["accuracy"]) e.accuracy = readAccuracy(r, root["accuracy"]);
    e.marks = r.marks;
    validatePoints(e);
    validateOutputs(e);
    return e;
}

Experiment loadExperiment(const std::string& path) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0)
        throw InputError(path, {}, "", "cannot open the experiment file: " + std::string(strerror(errno)));
    if (S_ISDIR(st.st_mode)) throw InputError(path, {}, "", "is a directory, not an experiment file");
    // Not /dev/zero or a pipe, which would be read forever.
    if (!S_ISREG(st.st_mode)) throw InputError(path, {}, "", "is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, {}, "", "cannot open the experiment file");
    // One byte past the limit is enough for parseExperiment to refuse it.
    std::string text(kMaxFileBytes + 1, '\0');
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(in.gcount()));
    if (in.bad()) throw InputError(path, {}, "", "cannot read the experiment file: " + std::string(strerror(errno)));
    return parseExperiment(text, path);
}

void applyOverrides(Experiment& e, const RunOverrides& o) {
    if (o.samples) {
        if (*o.samples < 1) throw InputError("command line", {}, "--samples", "expected a whole number >= 1");
        e.run.samples = *o.samples;
    }
    if (o.duration) {
        if (!(*o.duration > e.run.warmup) || !std::isfinite(*o.duration))
            throw InputError("command line", {}, "--duration",
                             "expected a time longer than run.warmup (" + std::to_string(e.run.warmup) + " s)");
        e.run.duration = *o.duration;
        validatePoints(e);  // the steps per sample
    }
    validateOutputs(e);
}

void validatePoints(const Experiment& e) {
    const auto& marks = e.marks;
    Reader r(e.sourcePath);
    // Where a field that the sweep does not set is written; at a sweep
    // point, with the point's index (as outputs.*.points count them) and
    // values first: a field valid in the base scene can fail where another
    // axis moves (120 discs fit d = 0.3 m, not d = 1.5 m), and the message
    // must say at which value. Its mark: the field's line, else the sweep's.
    auto fieldAt = [&](const std::string& field, int point) -> std::pair<SourceMark, std::string> {
        auto it = marks.find(field);
        SourceMark mark = it != marks.end() ? it->second : SourceMark{};
        if (e.sweep.empty()) return {mark, field};
        if (it == marks.end()) mark = e.sweep.front().mark;
        return {mark, "sweep point " + std::to_string(point) + " (" + e.pointLabel(point) + "): " + field};
    };
    // Blame a swept field's axis, or the field itself, or its section.
    // A union member is blamed only at its own points.
    auto blame = [&](const std::vector<std::string>& fields, int point) -> std::pair<SourceMark, std::string> {
        const std::vector<SweepSetting> settings = e.pointSettings(point);
        for (std::size_t a = 0; a < e.sweep.size(); ++a)
            for (const std::string& f : fields) {
                if (settings[a].parameter != f) continue;
                const std::string axis = "sweep[" + std::to_string(a) + "]";
                const std::string where = " (" + e.pointLabel(point) + ")";
                if (settings[a].member < 0) return {e.sweep[a].mark, axis + where};
                return {e.sweep[a].members[settings[a].member].mark,
                        axis + ".union[" + std::to_string(settings[a].member) + "]" + where};
            }
        for (const std::string& f : fields)
            if (marks.count("scene." + f)) return fieldAt("scene." + f, point);
        return fieldAt("scene." + fields.front(), point);
    };
    // Points that differ only in what placement ignores (count, mass,
    // contact, ...) share one capacity; the lattice work is capped.
    auto geometryOf = [](const SceneDef& s) {
        const HopperDef& h = s.hopper;
        return std::vector<double>{h.boxWidth, h.boxHeight, h.neckWidth, h.angleDeg,
                                   h.obstacle ? h.obstacle->diameter : -1.0, h.obstacle ? h.obstacle->height : -1.0,
                                   s.particles.diameter, s.particles.polydispersity};
    };
    auto latticeSitesOf = [](const SceneDef& s) {
        const double spacing = 1.1 * s.particles.diameter * (1.0 + s.particles.polydispersity);
        return (s.hopper.boxWidth / spacing + 1.0) * (s.hopper.boxHeight / (0.866 * spacing) + 1.0);
    };
    // The lattice work of the whole sweep, known before any of it is done.
    std::map<std::vector<double>, int> capacities;
    double latticeSites = 0.0;
    for (int k = 0; k < e.pointCount(); ++k) {
        const SceneDef s = e.sceneAt(k);
        const double sites = latticeSitesOf(s);
        if (sites <= kMaxLatticeSitesPerPoint && capacities.emplace(geometryOf(s), -1).second) latticeSites += sites;
    }
    if (latticeSites > kMaxLatticeSitesPerExperiment) {
        std::ostringstream msg;
        msg << "checking where the discs of every point fit would lay out " << latticeSites
            << " lattice sites; at most " << kMaxLatticeSitesPerExperiment << ": sweep fewer or smaller boxes";
        r.fail(e.sweep.empty() ? SourceMark{} : e.sweep.front().mark, "sweep", msg.str());
    }
    for (int k = 0; k < e.pointCount(); ++k) {
        const SceneDef s = e.sceneAt(k);
        const HopperDef& h = s.hopper;
        if (h.neckWidth >= h.boxWidth) {
            auto [m, path] = blame({"hopper.neck_width", "box.width"}, k);
            r.fail(m, path, "the neck (" + std::to_string(h.neckWidth) + " m) must be narrower than the box");
        }
        const double widest = s.particles.diameter * (1.0 + s.particles.polydispersity);
        if (widest >= h.neckWidth) {
            auto [m, path] = blame({"particles.diameter", "hopper.neck_width"}, k);
            r.fail(m, path, "a disc of diameter " + std::to_string(s.particles.diameter) +
                                " m cannot pass a neck of " + std::to_string(h.neckWidth) + " m");
        }
        const Hopper hopper(h);
        // Thick walls narrow every gap by their radius: the clear gap must
        // still pass the widest disc.
        if (h.wallThickness > 0.0 && hopper.clearAperture() < widest) {
            auto [m, path] = blame({"hopper.wall_thickness"}, k);
            std::ostringstream msg;
            msg << "walls of thickness r_w = " << h.wallThickness << " m leave a clear "
                << (h.obstacle ? "aperture" : "neck") << " of " << hopper.clearAperture()
                << " m, narrower than a disc (" << widest << " m)";
            r.fail(m, path, msg.str());
        }
        if (h.obstacle) {
            if (h.obstacle->height + 0.5 * h.obstacle->diameter >= 0.5 * h.boxHeight) {
                auto [m, path] = blame({"obstacle.height", "obstacle.diameter", "obstacle"}, k);
                std::ostringstream msg;
                msg << "the obstacle (D = " << h.obstacle->diameter << " m, H = " << h.obstacle->height
                    << " m) reaches " << h.obstacle->height + 0.5 * h.obstacle->diameter
                    << " m above the neck, past the top of the box (box.height / 2 = " << 0.5 * h.boxHeight << " m)";
                r.fail(m, path, msg.str());
            }
            if (hopper.aperture() <= 0.0) {
                auto [m, path] = blame({"obstacle.diameter", "obstacle.height", "obstacle"}, k);
                std::ostringstream msg;
                msg << "the obstacle (D = " << h.obstacle->diameter << " m, H = " << h.obstacle->height
                    << " m) overlaps a hopper wall by " << -hopper.aperture() << " m";
                r.fail(m, path, msg.str());
            }
        }
        const double sites = latticeSitesOf(s);
        if (!(sites <= kMaxLatticeSitesPerPoint)) {
            auto [m, path] = blame({"box.width", "box.height", "particles.diameter"}, k);
            std::ostringstream msg;
            msg << "the box (" << h.boxWidth << " m x " << h.boxHeight << " m) holds about " << sites
                << " lattice sites for discs of " << s.particles.diameter << " m; at most "
                << kMaxLatticeSitesPerPoint << " are allowed";
            r.fail(m, path, msg.str());
        }
        int& capacity = capacities[geometryOf(s)];
        if (capacity < 0) capacity = placementCapacity(hopper, s.particles);
        if (s.particles.count > capacity) {
            auto [m, path] = blame({"particles.count"}, k);
            std::ostringstream msg;
            msg << s.particles.count << " discs of diameter " << s.particles.diameter
                << " m cannot be placed in this hopper; at most " << capacity << " can";
            r.fail(m, path, msg.str());
        }
        const double tc = sceneCollisionTime(s);
        if (!std::isfinite(tc)) {
            auto [m, path] = blame({"contact.gamma_n", "contact.kn"}, k);
            r.fail(m, path, "the normal contact is overdamped (gamma_n^2 / 4 >= kn / m_eff): discs never separate");
        }
        if (!e.dtAuto && e.run.dt > largestStableTimeStep(s)) {
            std::ostringstream msg;
            msg << "dt = " << e.run.dt << " s is above the stability limit t_c / 5 = "
                << largestStableTimeStep(s) << " s (t_c = " << tc << " s)";
            auto [m, path] = fieldAt("run.dt", k);
            r.fail(m, path, msg.str());
        }
        const double dt = resolveTimeStep(s, e.run);
        if (!(e.run.duration / dt <= kMaxStepsPerSample)) {
            std::ostringstream msg;
            msg << e.run.duration << " s at dt = " << dt << " s is " << e.run.duration / dt
                << " steps per sample; at most " << kMaxStepsPerSample << " are allowed";
            auto [m, path] = fieldAt("run.duration", k);
            r.fail(m, path, msg.str());
        }
    }
}

std::string resolvedYaml(const Experiment& e) {
    YAML::Emitter out;
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << e.name;
    out << YAML::Key << "scene" << YAML::Value << YAML::BeginMap;
    std::string section;
    bool open = false;
    for (const SceneParameter& p : sceneParameters()) {
        const std::string path = p.path;
        const auto dot = path.find('.');
        const std::string sec = dot == std::string::npos ? "" : path.substr(0, dot);
        if (sec == "obstacle" && !e.scene.hopper.obstacle) continue;
        if (sec != section && open) {
            out << YAML::EndMap;
            open = false;
        }
        if (!sec.empty() && sec != section) {
            out << YAML::Key << sec << YAML::Value << YAML::BeginMap;
            open = true;
        }
        section = sec;
        out << YAML::Key << (sec.empty() ? path : path.substr(dot + 1)) << YAML::Value;
        const double v = p.get(e.scene);
        if (!p.word(v).empty())
            out << p.word(v);
        else
            out << YAML::Precision(12) << v;
    }
    if (open) out << YAML::EndMap;
    if (!e.scene.hopper.obstacle) out << YAML::Key << "obstacle" << YAML::Value << "none";
    out << YAML::EndMap;
    out << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "duration" << YAML::Value << e.run.duration;
    out << YAML::Key << "warmup" << YAML::Value << e.run.warmup;
    if (e.dtAuto)
        out << YAML::Key << "dt" << YAML::Value << "auto";
    else
        out << YAML::Key << "dt" << YAML::Value << e.run.dt;
    out << YAML::Key << "dt_fraction" << YAML::Value << e.run.dtFraction;
    out << YAML::Key << "samples" << YAML::Value << e.run.samples;
    out << YAML::Key << "seed" << YAML::Value << e.run.seed;
    out << YAML::Key << "integrator" << YAML::Value << integratorName(e.run.integrator);
    out << YAML::Key << "band" << YAML::Value << YAML::BeginMap << YAML::Key << "half_height"
        << YAML::Value << e.run.band.halfHeight << YAML::Key << "snapshots" << YAML::Value
        << e.run.band.snapshots << YAML::EndMap;
    out << YAML::EndMap;
    if (!e.sweep.empty()) {
        auto axis = [&](const SweepAxis& a) {
            out << YAML::BeginMap << YAML::Key << "parameter" << YAML::Value << a.parameter;
            out << YAML::Key << "values" << YAML::Value << YAML::Flow << YAML::BeginSeq;
            const SceneParameter* p = findSceneParameter(a.parameter);
            for (const SweepValue& v : a.values) {
                if (!v)
                    out << "none";
                else if (p && !p->word(*v).empty())
                    out << p->word(*v);
                else
                    out << *v;
            }
            out << YAML::EndSeq << YAML::EndMap;
        };
        out << YAML::Key << "sweep" << YAML::Value << YAML::BeginSeq;
        for (const SweepAxis& a : e.sweep) {
            if (!a.isUnion()) {
                axis(a);
                continue;
            }
            out << YAML::BeginMap << YAML::Key << "union" << YAML::Value << YAML::BeginSeq;
            for (const SweepAxis& m : a.members) axis(m);
            out << YAML::EndSeq << YAML::EndMap;
        }
        out << YAML::EndSeq;
    }
    out << YAML::Key << "outputs" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "results" << YAML::Value << e.outputs.resultsFile;
    auto size = [&](const ImageSize& s) {
        out << YAML::Flow << YAML::BeginSeq << s.width << s.height << YAML::EndSeq;
    };
    auto indices = [&](const char* key, const std::vector<int>& v) {
        if (v.empty()) return;
        out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (int i : v) out << i;
        out << YAML::EndSeq;
    };
    if (const auto& s = e.outputs.snapshots) {
        out << YAML::Key << "snapshots" << YAML::Value << YAML::BeginMap;
        if (s->every) {
            out << YAML::Key << "every" << YAML::Value << *s->every;
        } else {
            out << YAML::Key << "times" << YAML::Value << YAML::Flow << YAML::BeginSeq;
            for (double t : s->times) out << t;
            out << YAML::EndSeq;
        }
        indices("samples", s->samples);
        indices("points", s->points);
        out << YAML::Key << "size" << YAML::Value;
        size(s->size);
        if (s->speedMax) out << YAML::Key << "speed_max" << YAML::Value << *s->speedMax;
        out << YAML::EndMap;
    }
    if (const auto& t = e.outputs.trajectory) {
        out << YAML::Key << "trajectory" << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "every" << YAML::Value << t->every;
        indices("samples", t->samples);
        indices("points", t->points);
        out << YAML::Key << "format" << YAML::Value << trajectoryFormatName(t->format);
        out << YAML::EndMap;
    }
    if (!e.outputs.panels.empty()) {
        out << YAML::Key << "panels" << YAML::Value << YAML::BeginSeq;
        for (const PanelOutputs& p : e.outputs.panels) {
            out << YAML::BeginMap << YAML::Key << "time" << YAML::Value << p.time;
            out << YAML::Key << "sample" << YAML::Value << p.sample;
            indices("points", p.points);
            out << YAML::Key << "size" << YAML::Value;
            size(p.size);
            if (p.speedMax) out << YAML::Key << "speed_max" << YAML::Value << *p.speedMax;
            out << YAML::EndMap;
        }
        out << YAML::EndSeq;
    }
    if (!e.outputs.plots.empty()) {
        out << YAML::Key << "plots" << YAML::Value << YAML::BeginSeq;
        for (const PlotOutputs& p : e.outputs.plots) {
            out << YAML::BeginMap << YAML::Key << "type" << YAML::Value << plotTypeName(p.type);
            if (!p.x.empty()) out << YAML::Key << "x" << YAML::Value << p.x;
            if (!p.curves.empty()) out << YAML::Key << "curves" << YAML::Value << p.curves;
            if (!p.file.empty()) out << YAML::Key << "file" << YAML::Value << p.file;
            out << YAML::Key << "size" << YAML::Value;
            size(p.size);
            out << YAML::EndMap;
        }
        out << YAML::EndSeq;
    }
    out << YAML::EndMap;
    if (const auto& a = e.accuracy) {
        out << YAML::Key << "accuracy" << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "dt_fractions" << YAML::Value << YAML::Flow << a->dtFractions;
        out << YAML::Key << "integrators" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (Integrator i : a->integrators) out << integratorName(i);
        out << YAML::EndSeq;
        out << YAML::Key << "sample_counts" << YAML::Value << YAML::Flow << a->sampleCounts;
        out << YAML::Key << "durations" << YAML::Value << YAML::Flow << a->durations;
        out << YAML::EndMap;
    }
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

}  // namespace hopperlab
