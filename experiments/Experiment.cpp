#include "Experiment.h"

#include <sstream>

#include "SceneParameters.h"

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

int Experiment::pointCount() const {
    int n = 1;
    for (const SweepAxis& a : sweep) n *= int(a.values.size());
    return n;
}

std::vector<SweepValue> Experiment::pointValues(int index) const {
    std::vector<SweepValue> values(sweep.size());
    for (int a = int(sweep.size()) - 1; a >= 0; --a) {
        const int n = int(sweep[a].values.size());
        values[a] = sweep[a].values[index % n];
        index /= n;
    }
    return values;
}

SceneDef Experiment::sceneAt(int index) const {
    SceneDef s = scene;
    const std::vector<SweepValue> values = pointValues(index);
    for (std::size_t a = 0; a < sweep.size(); ++a) {
        if (!values[a]) {
            s.hopper.obstacle.reset();  // "none": only obstacle.* axes accept it
            continue;
        }
        findSceneParameter(sweep[a].parameter)->set(s, *values[a]);
    }
    // An axis with "none" wins over a later numeric obstacle axis.
    for (std::size_t a = 0; a < sweep.size(); ++a)
        if (!values[a]) s.hopper.obstacle.reset();
    return s;
}

std::string Experiment::pointLabel(int index) const {
    if (sweep.empty()) return "base scene";
    const std::vector<SweepValue> values = pointValues(index);
    std::ostringstream s;
    for (std::size_t a = 0; a < sweep.size(); ++a) {
        if (a) s << ", ";
        s << sweep[a].parameter << " = ";
        if (values[a])
            s << *values[a];
        else
            s << "none";
    }
    return s.str();
}

}  // namespace hopperlab
