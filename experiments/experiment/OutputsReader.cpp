#include "experiment/OutputsReader.h"

#include <string>
#include <vector>

#include "experiment/EnumNames.h"

namespace hopperlab {

namespace {

ImageSize readSize(const FieldReader& r, const YAML::Node& n, const std::string& path) {
    if (!n.IsSequence() || n.size() != 2) r.fail(n, path, "expected [width, height] in pixels");
    r.marks[path] = markOf(n);
    return {int(r.integer(n[0], path + "[0]", 16, 16384)), int(r.integer(n[1], path + "[1]", 16, 16384))};
}

std::vector<int> readIndices(const FieldReader& r, const YAML::Node& n, const std::string& path) {
    if (!n.IsSequence() || n.size() == 0) r.fail(n, path, "expected a non-empty list of indices");
    std::vector<int> v;
    for (std::size_t k = 0; k < n.size(); ++k)
        v.push_back(int(r.integer(n[k], path + "[" + std::to_string(k) + "]", 0, 1000000)));
    r.marks[path] = markOf(n);
    return v;
}

// A file name an output may take in the output folder: "" when fine.
std::string outputNameProblem(const std::string& name) {
    if (hasControlBytes(name)) return "a control character (" + printable(name) + ")";
    if (name == "." || name == ".." || name[0] == '.') return "a name starting with '.' ('" + name + "')";
    if (name.size() > 255) return "a name longer than 255 bytes";
    return "";
}

SnapshotOutputs readSnapshots(const FieldReader& r, const YAML::Node& node) {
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

TrajectoryOutputs readTrajectory(const FieldReader& r, const YAML::Node& node) {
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
        std::string all;
        for (const auto& [word, format] : trajectoryFormatNames()) {
            all += (all.empty() ? "" : ", ") + word;
            if (word == name) t.format = format, known = true;
        }
        if (!known) r.fail(node["format"], path + ".format", "unknown format '" + name + "'; expected one of " + all);
    }
    return t;
}

PanelOutputs readPanel(const FieldReader& r, const YAML::Node& node, const std::string& path) {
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

PlotOutputs readPlot(const FieldReader& r, const YAML::Node& node, const std::string& path) {
    r.expectMap(node, path, {"type", "x", "curves", "file", "size", "references"});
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
    if (node["references"]) p.references = readReferenceFlowrates(r, node["references"], path + ".references");
    r.marks[path] = markOf(node);
    return p;
}

}  // namespace

std::vector<ReferenceFlowrate> readReferenceFlowrates(const FieldReader& r, const YAML::Node& n,
                                                      const std::string& path) {
    if (!n.IsSequence() || n.size() == 0)
        r.fail(n, path, "expected a non-empty list of {label, flowrate, error, x} entries");
    std::vector<ReferenceFlowrate> v;
    for (std::size_t k = 0; k < n.size(); ++k) {
        const std::string at = path + "[" + std::to_string(k) + "]";
        const YAML::Node& e = n[k];
        r.expectMap(e, at, {"label", "flowrate", "error", "x"});
        ReferenceFlowrate ref;
        if (!e["label"]) r.fail(e, at, "missing 'label': the legend's words for this value");
        ref.label = r.text(e["label"], at + ".label");
        if (ref.label.empty()) r.fail(e["label"], at + ".label", "expected a non-empty label");
        if (!e["flowrate"]) r.fail(e, at, "missing 'flowrate': the value in 1/s");
        ref.flowrate = r.number(e["flowrate"], at + ".flowrate");
        if (e["error"]) ref.error = r.checked(e["error"], at + ".error", ValueRule::NonNegative);
        if (e["x"]) ref.x = r.number(e["x"], at + ".x");
        v.push_back(ref);
    }
    r.marks[path] = markOf(n);
    return v;
}

void readOutputs(const FieldReader& r, const YAML::Node& node, OutputsDef& out) {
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

}  // namespace hopperlab
