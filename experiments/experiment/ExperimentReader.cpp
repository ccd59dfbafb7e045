#include "experiment/ExperimentReader.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "experiment/EnumNames.h"
#include "experiment/FieldReader.h"
#include "experiment/OutputsReader.h"
#include "experiment/SceneParameters.h"

namespace hopperlab {

namespace {

// At most this many points along an axis, a union or the whole sweep,
// checked as they are read, so a long range is refused before it is
// expanded.
constexpr int kMaxSweepPoints = 100000;
// The longest experiment name, in bytes: it names the output folder.
constexpr std::size_t kMaxNameBytes = 100;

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

void readSceneSection(const FieldReader& r, const YAML::Node& node, const std::string& section,
                      SceneDef& scene) {
    r.expectMap(node, "scene." + section, keysUnder(section));
    for (const auto& kv : node) {
        const std::string path = section + "." + kv.first.Scalar();
        const SceneParameter* p = findSceneParameter(path);
        p->set(scene, r.parameter(kv.second, "scene." + path, *p));
    }
}

void readScene(const FieldReader& r, const YAML::Node& node, SceneDef& scene) {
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

Integrator readIntegrator(const FieldReader& r, const YAML::Node& v, const std::string& path) {
    const std::string name = r.text(v, path);
    for (const auto& [known, integrator] : integratorNames())
        if (name == known) return integrator;
    r.fail(v, path, "expected 'velocity_verlet' or 'gear5', got '" + name + "'");
}

void readRun(const FieldReader& r, const YAML::Node& node, Experiment& e) {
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

SweepAxis readAxis(const FieldReader& r, const YAML::Node& node, const std::string& path) {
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
SweepAxis readSweepItem(const FieldReader& r, const YAML::Node& node, const std::string& path) {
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

AccuracyDef readAccuracy(const FieldReader& r, const YAML::Node& node) {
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

// `sweep:`: one axis or union, or a list of them, which nest.
std::vector<SweepAxis> readSweep(const FieldReader& r, const YAML::Node& s) {
    std::vector<SweepAxis> sweep;
    // Checked after each axis, so many long axes are refused before their
    // values are all read.
    double points = 1.0;
    auto add = [&](SweepAxis axis) {
        points *= double(axis.size());
        if (points > kMaxSweepPoints)
            r.fail(s, "sweep", "the axes nest to " + std::to_string((long long)points) + " points; at most " +
                                   std::to_string(kMaxSweepPoints) + " are allowed");
        sweep.push_back(std::move(axis));
    };
    if (s.IsMap()) {
        add(readSweepItem(r, s, "sweep"));
    } else if (s.IsSequence()) {
        for (std::size_t k = 0; k < s.size(); ++k) add(readSweepItem(r, s[k], "sweep[" + std::to_string(k) + "]"));
    } else {
        r.fail(s, "sweep", "expected an axis {parameter, values | from, to, step} or a list of them");
    }
    std::set<std::string> seen;
    for (std::size_t k = 0; k < sweep.size(); ++k) {
        const std::string path = s.IsMap() ? "sweep" : "sweep[" + std::to_string(k) + "]";
        const SweepAxis& a = sweep[k];
        if (!a.isUnion() && !seen.insert(a.parameter).second)
            r.fail(a.mark, path + ".parameter", "'" + a.parameter + "' is swept twice");
        for (std::size_t m = 0; m < a.members.size(); ++m)
            if (!seen.insert(a.members[m].parameter).second)
                r.fail(a.members[m].mark, path + ".union[" + std::to_string(m) + "].parameter",
                       "'" + a.members[m].parameter + "' is swept twice");
    }
    return sweep;
}

}  // namespace

Experiment readExperiment(const YAML::Node& root, const std::string& sourceName) {
    FieldReader r(sourceName);
    if (!root.IsMap()) r.fail(root, "", "expected a map with keys name, scene, run, sweep, outputs");
    r.expectMap(root, "", {"name", "description", "scene", "run", "sweep", "outputs", "accuracy"});
    Experiment e;
    e.sourcePath = sourceName;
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
    if (root["sweep"]) e.sweep = readSweep(r, root["sweep"]);
    if (root["outputs"]) readOutputs(r, root["outputs"], e.outputs);
    if (root["accuracy"]) e.accuracy = readAccuracy(r, root["accuracy"]);
    e.marks = r.marks;
    return e;
}

}  // namespace hopperlab
