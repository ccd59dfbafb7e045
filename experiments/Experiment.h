#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "SceneDef.h"

namespace hopperlab {

// A place in an experiment file, for error messages (1-based).
struct SourceMark {
    int line = 0;
    int column = 0;
};

// One swept value: a number, or "none" (no obstacle) for obstacle.* axes.
using SweepValue = std::optional<double>;

struct SweepAxis {
    std::string parameter;  // a scene path, e.g. "obstacle.diameter"
    std::vector<SweepValue> values;
    SourceMark mark;        // where the axis is written, for errors at its points
};

struct OutputsDef {
    std::string resultsFile = "results.h5";
};

// A validated experiment: a base scene, how each sample runs, the sweep
// (outer axis first; two or more axes nest) and what to write.
struct Experiment {
    std::string sourcePath;
    std::string sourceText;
    std::string name = "experiment";
    SceneDef scene;
    RunDef run;
    bool dtAuto = true;
    std::vector<SweepAxis> sweep;
    OutputsDef outputs;
    // Where each field was written ("scene.particles.count" -> line, column),
    // for errors found after parsing, at a sweep point.
    std::map<std::string, SourceMark> marks;

    int pointCount() const;
    // The value of every axis at point `index` (outer axis varies slowest).
    std::vector<SweepValue> pointValues(int index) const;
    // The base scene with point `index`'s values applied.
    SceneDef sceneAt(int index) const;
    // "obstacle.diameter = 2, hopper.angle = 30" (or "base scene").
    std::string pointLabel(int index) const;
};

// A bad input: what() reads "file:line:column: field.path: what was expected".
class InputError : public std::exception {
public:
    InputError(std::string file, SourceMark mark, std::string path, std::string message);
    const char* what() const noexcept override { return text_.c_str(); }
    const std::string& field() const { return path_; }
    SourceMark mark() const { return mark_; }

private:
    std::string file_, path_, message_, text_;
    SourceMark mark_;
};

}  // namespace hopperlab
