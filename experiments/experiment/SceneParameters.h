#pragma once
#include <optional>
#include <string>
#include <vector>

#include "sim/SceneDef.h"

namespace hopperlab {

// Every numeric scene field, named by its YAML path. The loader reads the
// `scene:` section through this table and a sweep may vary any entry, so the
// names, the checks and the setters exist once.
enum class ValueRule {
    Positive,          // > 0
    NonNegative,       // >= 0
    Angle,             // in (0, 90) degrees
    Count,             // integer >= 1
    Fraction,          // in [0, 1)
    Choice,            // one of SceneParameter::choices, stored as its index
};

struct SceneParameter {
    const char* path;
    const char* label;   // for axes: "obstacle diameter D"
    const char* symbol;  // for captions: "D"
    const char* unit;
    ValueRule rule;
    void (*set)(SceneDef&, double);
    double (*get)(const SceneDef&);
    // ValueRule::Choice: the YAML words, in the order of their index.
    std::vector<const char*> choices = {};
    // A word that leaves the field unset (get() is NaN, set(NaN) unsets it),
    // so it follows another field: `wall_friction: same` follows friction.
    const char* unsetWord = nullptr;

    // The YAML text of a value: a choice's word, the unset word, or "".
    std::string word(double value) const;
    // The value of a text as word() and a number's shortest form write it
    // (a choice's word, the unset word or a number); nullopt when it is
    // none of them. It does not check the rule.
    std::optional<double> valueOf(const std::string& text) const;
};

const std::vector<SceneParameter>& sceneParameters();
const SceneParameter* findSceneParameter(const std::string& path);

// The unit a file states for a parameter's values: "m", "deg", ..., and
// "1" (CF's dimensionless) for a count, a ratio, a choice or an unknown path.
std::string unitOf(const std::string& path);

// "D = 2 m", "θ = 30°", "N = 414", or "no obstacle" for a missing value.
std::string captionFor(const std::string& path, const std::optional<double>& value);
// "obstacle diameter D (m)".
std::string axisLabelFor(const std::string& path);

// An empty string when `value` satisfies `rule`, otherwise what was expected.
std::string checkValue(ValueRule rule, double value);

}  // namespace hopperlab
