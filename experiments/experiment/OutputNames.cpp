#include "experiment/OutputNames.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include "experiment/SceneParameters.h"

namespace hopperlab {

namespace {

std::string indexTag(const char* what, int i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%03d", what, i);
    return buf;
}

}  // namespace

std::string figureTimeTag(double t) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "t%08.3f", t);
    return buf;
}

std::string defaultPlotName(const PlotOutputs& p) {
    std::string x = p.x;
    std::replace(x.begin(), x.end(), '.', '_');
    switch (p.type) {
        case PlotType::FlowrateVsParameter: return "flowrate_vs_" + x + ".png";
        case PlotType::FlowrateVsAperture: return "flowrate_vs_aperture.png";
        case PlotType::BandVsParameter: return "band_vs_" + x + ".png";
        case PlotType::VelocityDensity: return "velocity_density.png";
        case PlotType::OptimumVsParameter: return "optimum_vs_" + x + ".png";
    }
    return "plot.png";
}

std::string plotFileWithSuffix(const std::string& file, const std::string& suffix) {
    return file.substr(0, file.size() - 4) + suffix + ".png";
}

std::vector<std::string> plotFiles(const PlotOutputs& p) {
    const std::string file = p.file.empty() ? defaultPlotName(p) : p.file;
    switch (p.type) {
        case PlotType::BandVsParameter:
            return {plotFileWithSuffix(file, "_velocity"), plotFileWithSuffix(file, "_density"), plotFileWithSuffix(file, "_flowrate")};
        case PlotType::OptimumVsParameter:
            return {plotFileWithSuffix(file, "_flowrate"), plotFileWithSuffix(file, "_location"), plotFileWithSuffix(file, "_aperture")};
        default:
            return {file};
    }
}

std::string snapshotFileName(int point, int sample, double t) {
    return "snapshots/" + indexTag("point", point) + "_" + indexTag("sample", sample) + "_" + figureTimeTag(t) + ".png";
}

std::string panelFileName(int sample, double t) {
    return "panel_" + indexTag("sample", sample) + "_" + figureTimeTag(t) + ".png";
}

std::string pointCaption(const Experiment& e, int point) {
    const bool hasObstacle = e.sceneAt(point).hopper.obstacle.has_value();
    std::string caption;
    bool saidNoObstacle = false;
    for (const SweepSetting& s : e.pointSettings(point)) {
        const bool obstacleAxis = s.parameter.rfind("obstacle.", 0) == 0;
        // Without an obstacle its other dimensions mean nothing: say "no obstacle" once.
        if (obstacleAxis && !hasObstacle) {
            if (saidNoObstacle) continue;
            saidNoObstacle = true;
        }
        const SweepValue v = obstacleAxis && !hasObstacle ? SweepValue{} : s.value;
        caption += (caption.empty() ? "" : ", ") + captionFor(s.parameter, v);
    }
    return caption;
}

std::vector<std::pair<std::string, std::string>> snapshotFigureNames(const Experiment& e) {
    std::vector<std::pair<std::string, std::string>> names;
    auto allPoints = [&](const std::vector<int>& listed) {
        std::vector<int> v = listed;
        if (v.empty())
            for (int k = 0; k < e.pointCount(); ++k) v.push_back(k);
        return v;
    };
    auto seconds = [](double t) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g s", t);
        return std::string(buf);
    };
    for (const PanelOutputs& panel : e.outputs.panels)
        names.push_back({panelFileName(panel.sample, panel.time),
                         "The scenes side by side at t = " + seconds(panel.time) + " (sample " +
                             std::to_string(panel.sample) + "), coloured by speed."});
    if (const auto& s = e.outputs.snapshots)
        for (int point : allPoints(s->points))
            for (int sample : s->samples)
                for (double t : s->resolvedTimes(e.run.duration)) {
                    std::string caption = pointCaption(e, point);
                    names.push_back({snapshotFileName(point, sample, t),
                                     "point " + std::to_string(point) + (caption.empty() ? "" : " (" + caption + ")") +
                                         ", sample " + std::to_string(sample) + ", t = " + seconds(t)});
                }
    return names;
}


void validateOutputNames(const Experiment& e) {
    auto markOf = [&](const std::string& path) {
        const auto it = e.marks.find(path);
        return it != e.marks.end() ? it->second : SourceMark{};
    };
    auto fail = [&](const std::string& path, const std::string& message) {
        throw InputError(e.sourcePath, markOf(path), path, message);
    };
    // Every name in the folder, and the field that asked for it.
    std::map<std::string, std::string> owner;
    auto claim = [&](const std::string& name, const std::string& field, const std::string& path) {
        const auto [it, added] = owner.emplace(name, field);
        if (!added)
            fail(path, "writes " + name + ", which " + it->second + " writes too; choose another name");
    };
    const std::string& results = e.outputs.resultsFile;
    claim("report.md", "the run's report", "outputs.results");
    if (e.outputs.snapshots) claim("snapshots", "outputs.snapshots (its folder)", "outputs.snapshots.times");
    if (e.outputs.trajectory) claim("trajectories", "outputs.trajectory (its folder)", "outputs.trajectory.every");
    claim(results, "outputs.results", "outputs.results");
    claim(results + ".journal", "the journal of outputs.results", "outputs.results");
    claim(results + ".partial", "the partial file of outputs.results", "outputs.results");
    for (std::size_t k = 0; k < e.outputs.plots.size(); ++k) {
        const std::string path = "outputs.plots[" + std::to_string(k) + "]";
        const std::string field = e.marks.count(path + ".file") ? path + ".file" : path;
        for (const std::string& name : plotFiles(e.outputs.plots[k])) claim(name, field, field);
    }
    for (std::size_t k = 0; k < e.outputs.panels.size(); ++k) {
        const PanelOutputs& p = e.outputs.panels[k];
        const std::string path = "outputs.panels[" + std::to_string(k) + "].time";
        claim(panelFileName(p.sample, p.time), path, path);
    }
    if (const auto& s = e.outputs.snapshots) {
        // The names of one point and sample; every other pair repeats them.
        std::map<std::string, double> tags;
        for (double t : s->resolvedTimes(e.run.duration)) {
            const auto [it, added] = tags.emplace(figureTimeTag(t), t);
            if (!added) {
                char message[256];
                std::snprintf(message, sizeof message,
                              "frames at t = %.9g s and t = %.9g s would both be written as ..._%s.png; file names "
                              "keep 1 ms, so times must be at least 1 ms apart",
                              it->second, t, it->first.c_str());
                fail("outputs.snapshots.times", message);
            }
        }
    }
    auto listedOnce = [&](const std::vector<int>& list, const std::string& path, const char* what) {
        std::set<int> seen;
        for (int i : list)
            if (!seen.insert(i).second) fail(path, std::to_string(i) + " is listed twice (its " + what + " would be written twice)");
    };
    if (const auto& s = e.outputs.snapshots) {
        listedOnce(s->samples, "outputs.snapshots.samples", "frames");
        listedOnce(s->points, "outputs.snapshots.points", "frames");
    }
    if (const auto& t = e.outputs.trajectory) {
        listedOnce(t->samples, "outputs.trajectory.samples", "trajectory");
        listedOnce(t->points, "outputs.trajectory.points", "trajectory");
    }
}

}  // namespace hopperlab
