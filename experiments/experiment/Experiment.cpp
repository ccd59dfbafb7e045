#include "experiment/Experiment.h"

#include <algorithm>
#include <sstream>

#include "sim/Random.h"
#include "experiment/SceneParameters.h"

namespace hopperlab {

InputError::InputError(std::string file, SourceMark mark, std::string path, std::string message)
    : file_(std::move(file)), path_(std::move(path)), message_(std::move(message)), mark_(mark) {
    std::ostringstream s;
    s << file_;
    if (mark_.line > 0) s << ":" << mark_.line << ":" << mark_.column;
    s << ": ";
    if (!path_.empty()) s << path_ << ": ";
    s << message_;
    text_ = s.str();
}

std::vector<double> SnapshotOutputs::resolvedTimes(double duration) const {
    if (!every) return times;
    std::vector<double> t;
    for (long k = 0; k * *every <= duration * (1 + 1e-12); ++k) t.push_back(k * *every);
    return t;
}

std::vector<double> TrajectoryOutputs::resolvedTimes(double duration) const {
    std::vector<double> t;
    for (long k = 0; k * every <= duration * (1 + 1e-12); ++k) t.push_back(k * every);
    return t;
}

std::vector<std::pair<int, int>> TrajectoryOutputs::tasks(int pointCount) const {
    std::vector<std::pair<int, int>> out;
    if (points.empty())
        for (int p = 0; p < pointCount; ++p)
            for (int s : samples) out.emplace_back(p, s);
    for (int p : points)
        for (int s : samples) out.emplace_back(p, s);
    return out;
}

int SweepAxis::size() const {
    if (!isUnion()) return int(values.size());
    int n = 0;
    for (const SweepAxis& m : members) n += m.size();
    return n;
}

bool SweepAxis::sweeps(const std::string& p) const {
    if (!isUnion()) return parameter == p;
    for (const SweepAxis& m : members)
        if (m.parameter == p) return true;
    return false;
}

int Experiment::pointCount() const {
    int n = 1;
    for (const SweepAxis& a : sweep) n *= a.size();
    return n;
}

std::vector<SweepSetting> Experiment::pointSettings(int index) const {
    std::vector<SweepSetting> settings(sweep.size());
    for (int a = int(sweep.size()) - 1; a >= 0; --a) {
        const SweepAxis& axis = sweep[a];
        const int n = axis.size();
        int along = index % n;
        index /= n;
        if (!axis.isUnion()) {
            settings[a] = {axis.parameter, axis.values[along], -1};
            continue;
        }
        for (std::size_t m = 0; m < axis.members.size(); ++m) {
            const SweepAxis& member = axis.members[m];
            if (along < member.size()) {
                settings[a] = {member.parameter, member.values[along], int(m)};
                break;
            }
            along -= member.size();
        }
    }
    return settings;
}

std::vector<std::string> Experiment::sweptParameters() const {
    std::vector<std::string> parameters;
    for (const SweepAxis& a : sweep) {
        if (!a.isUnion()) parameters.push_back(a.parameter);
        for (const SweepAxis& m : a.members) parameters.push_back(m.parameter);
    }
    return parameters;
}

int Experiment::axisOf(const std::string& parameter) const {
    for (std::size_t a = 0; a < sweep.size(); ++a)
        if (sweep[a].sweeps(parameter)) return int(a);
    return -1;
}

SweepValue Experiment::parameterValue(int index, const std::string& parameter) const {
    for (const SweepSetting& s : pointSettings(index))
        if (s.parameter == parameter) return s.value;
    const SceneDef s = sceneAt(index);
    const SceneParameter* p = findSceneParameter(parameter);
    if (!p || (parameter.rfind("obstacle.", 0) == 0 && !s.hopper.obstacle)) return std::nullopt;
    return p->get(s);
}

SceneDef Experiment::sceneAt(int index) const {
    SceneDef s = scene;
    bool none = false;
    for (const SweepSetting& setting : pointSettings(index)) {
        if (!setting.value) {
            none = true;  // "none": only obstacle.* axes accept it
            continue;
        }
        findSceneParameter(setting.parameter)->set(s, *setting.value);
    }
    // An axis with "none" wins over any numeric obstacle axis.
    if (none) s.hopper.obstacle.reset();
    return s;
}

std::uint64_t Experiment::seedOf(int point, int sample) const {
    if (replayOf) return sampleSeed(run.seed, std::uint64_t(replayOf->point), std::uint64_t(replayOf->sample));
    return sampleSeed(run.seed, std::uint64_t(point), std::uint64_t(sample));
}

Experiment replaySample(const Experiment& e, int point, int sample) {
    Experiment one = e;
    one.sweep.clear();
    for (const SweepSetting& setting : e.pointSettings(point)) {
        SweepAxis axis;
        axis.parameter = setting.parameter;
        axis.values = {setting.value};
        for (const SweepAxis& a : e.sweep)
            if (a.sweeps(setting.parameter)) axis.mark = a.mark;
        one.sweep.push_back(axis);
    }
    one.run.samples = 1;
    one.replayOf = SampleOrigin{point, sample};
    one.outputs.snapshots.reset();
    // A trajectory that the whole run would write of this sample is written
    // of its replay too (under the sample's own name, TrajectoryCapture.h).
    if (const auto& t = e.outputs.trajectory) {
        const auto tasks = t->tasks(e.pointCount());
        one.outputs.trajectory.reset();
        if (std::find(tasks.begin(), tasks.end(), std::pair{point, sample}) != tasks.end()) {
            one.outputs.trajectory = *t;
            one.outputs.trajectory->points = {0};
            one.outputs.trajectory->samples = {0};
        }
    }
    one.outputs.panels.clear();
    one.outputs.plots.clear();
    return one;
}

std::string Experiment::pointLabel(int index) const {
    if (sweep.empty()) return "base scene";
    std::ostringstream s;
    bool first = true;
    for (const SweepSetting& setting : pointSettings(index)) {
        if (!first) s << ", ";
        first = false;
        s << setting.parameter << " = ";
        const SceneParameter* p = findSceneParameter(setting.parameter);
        if (!setting.value)
            s << "none";
        else if (p && !p->word(*setting.value).empty())
            s << p->word(*setting.value);
        else
            s << *setting.value;
    }
    return s.str();
}

}  // namespace hopperlab
