#include "experiment/SceneParameters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hopperlab {

namespace {

ObstacleDef& obstacleOf(SceneDef& s) {
    if (!s.hopper.obstacle) s.hopper.obstacle = ObstacleDef{};
    return *s.hopper.obstacle;
}

double obstacleValue(const SceneDef& s, double ObstacleDef::*member) {
    return s.hopper.obstacle ? (*s.hopper.obstacle).*member : NAN;
}

}  // namespace

const std::vector<SceneParameter>& sceneParameters() {
    static const std::vector<SceneParameter> table = {
        {"box.width", "box width", "Lx", "m", ValueRule::Positive,
         [](SceneDef& s, double v) { s.hopper.boxWidth = v; },
         [](const SceneDef& s) { return s.hopper.boxWidth; }},
        {"box.height", "box height", "Ly", "m", ValueRule::Positive,
         [](SceneDef& s, double v) { s.hopper.boxHeight = v; },
         [](const SceneDef& s) { return s.hopper.boxHeight; }},
        {"hopper.neck_width", "neck width", "W", "m", ValueRule::Positive,
         [](SceneDef& s, double v) { s.hopper.neckWidth = v; },
         [](const SceneDef& s) { return s.hopper.neckWidth; }},
        {"hopper.angle", "hopper angle θ", "θ", "deg", ValueRule::Angle,
         [](SceneDef& s, double v) { s.hopper.angleDeg = v; },
         [](const SceneDef& s) { return s.hopper.angleDeg; }},
        {"hopper.wall_thickness", "wall thickness r_w", "r_w", "m", ValueRule::NonNegative,
         [](SceneDef& s, double v) { s.hopper.wallThickness = v; },
         [](const SceneDef& s) { return s.hopper.wallThickness; }},
        {"obstacle.diameter", "obstacle diameter D", "D", "m", ValueRule::Positive,
         [](SceneDef& s, double v) { obstacleOf(s).diameter = v; },
         [](const SceneDef& s) { return obstacleValue(s, &ObstacleDef::diameter); }},
        {"obstacle.height", "obstacle height H", "H", "m", ValueRule::Positive,
         [](SceneDef& s, double v) { obstacleOf(s).height = v; },
         [](const SceneDef& s) { return obstacleValue(s, &ObstacleDef::height); }},
        {"particles.count", "particle count N", "N", "", ValueRule::Count,
         [](SceneDef& s, double v) { s.particles.count = int(v); },
         [](const SceneDef& s) { return double(s.particles.count); }},
        {"particles.diameter", "particle diameter d", "d", "m", ValueRule::Positive,
         [](SceneDef& s, double v) { s.particles.diameter = v; },
         [](const SceneDef& s) { return s.particles.diameter; }},
        {"particles.mass", "particle mass m", "m", "kg", ValueRule::Positive,
         [](SceneDef& s, double v) { s.particles.mass = v; },
         [](const SceneDef& s) { return s.particles.mass; }},
        {"particles.polydispersity", "polydispersity", "polydispersity", "", ValueRule::Fraction,
         [](SceneDef& s, double v) { s.particles.polydispersity = v; },
         [](const SceneDef& s) { return s.particles.polydispersity; }},
        {"contact.kn", "normal stiffness kn", "kn", "N/m", ValueRule::Positive,
         [](SceneDef& s, double v) { s.contact.kn = v; },
         [](const SceneDef& s) { return s.contact.kn; }},
        {"contact.kt_over_kn", "kt / kn", "kt/kn", "", ValueRule::NonNegative,
         [](SceneDef& s, double v) { s.contact.ktOverKn = v; },
         [](const SceneDef& s) { return s.contact.ktOverKn; }},
        {"contact.friction", "friction coefficient μ", "μ", "", ValueRule::NonNegative,
         [](SceneDef& s, double v) { s.contact.friction = v; },
         [](const SceneDef& s) { return s.contact.friction; }},
        {"contact.gamma_n", "normal damping γn", "γn", "1/s", ValueRule::NonNegative,
         [](SceneDef& s, double v) { s.contact.gammaN = v; },
         [](const SceneDef& s) { return s.contact.gammaN; }},
        {"contact.gamma_t", "tangential damping γt", "γt", "1/s", ValueRule::NonNegative,
         [](SceneDef& s, double v) { s.contact.gammaT = v; },
         [](const SceneDef& s) { return s.contact.gammaT; }},
        {"contact.wall_friction", "wall friction coefficient μ_w", "μ_w", "", ValueRule::NonNegative,
         [](SceneDef& s, double v) {
             if (std::isnan(v))
                 s.contact.wallFriction.reset();
             else
                 s.contact.wallFriction = v;
         },
         [](const SceneDef& s) { return s.contact.wallFriction.value_or(NAN); }, {}, "same"},
        {"contact.damping_mass", "damping mass", "damping mass", "", ValueRule::Choice,
         [](SceneDef& s, double v) { s.contact.dampingMass = v == 0.0 ? DampingMass::Effective : DampingMass::Particle; },
         [](const SceneDef& s) { return s.contact.dampingMass == DampingMass::Effective ? 0.0 : 1.0; },
         {"effective", "particle"}},
        {"gravity", "gravity g", "g", "m/s^2", ValueRule::NonNegative,
         [](SceneDef& s, double v) { s.gravity = v; },
         [](const SceneDef& s) { return s.gravity; }},
        {"refill", "refill", "refill", "", ValueRule::Choice,
         [](SceneDef& s, double v) { s.refill = v == 0.0 ? RefillMode::Keep : RefillMode::Rest; },
         [](const SceneDef& s) { return s.refill == RefillMode::Keep ? 0.0 : 1.0; },
         {"keep", "rest"}},
    };
    return table;
}

std::string unitOf(const std::string& path) {
    const SceneParameter* p = findSceneParameter(path);
    return p && *p->unit ? p->unit : "1";
}

const SceneParameter* findSceneParameter(const std::string& path) {
    for (const SceneParameter& p : sceneParameters())
        if (path == p.path) return &p;
    return nullptr;
}

std::string SceneParameter::word(double value) const {
    if (std::isnan(value) && unsetWord) return unsetWord;
    if (rule == ValueRule::Choice && value >= 0.0 && value < double(choices.size())) return choices[std::size_t(value)];
    return "";
}

std::optional<double> SceneParameter::valueOf(const std::string& text) const {
    if (unsetWord && text == unsetWord) return NAN;
    if (rule == ValueRule::Choice) {
        for (std::size_t k = 0; k < choices.size(); ++k)
            if (text == choices[k]) return double(k);
        return std::nullopt;
    }
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
    return std::nullopt;
}

std::string captionFor(const std::string& path, const std::optional<double>& value) {
    if (!value) return "no obstacle";
    const SceneParameter* p = findSceneParameter(path);
    std::ostringstream s;
    s << (p ? p->symbol : path.c_str()) << " = ";
    if (p && !p->word(*value).empty()) return s.str() + p->word(*value);
    s << *value;
    const std::string unit = p ? p->unit : "";
    if (unit == "deg")
        s << "°";
    else if (!unit.empty())
        s << " " << unit;
    return s.str();
}

std::string axisLabelFor(const std::string& path) {
    const SceneParameter* p = findSceneParameter(path);
    if (!p) return path;
    const std::string unit = p->unit;
    if (unit.empty()) return p->label;
    return std::string(p->label) + " (" + (unit == "deg" ? "°" : unit) + ")";
}

std::string checkValue(ValueRule rule, double v) {
    if (!std::isfinite(v)) return "a finite number";
    switch (rule) {
        case ValueRule::Positive:
            return v > 0.0 ? "" : "a positive number";
        case ValueRule::NonNegative:
            return v >= 0.0 ? "" : "a number >= 0";
        case ValueRule::Angle:
            return v > 0.0 && v < 90.0 ? "" : "an angle in degrees strictly between 0 and 90";
        case ValueRule::Count:
            return v >= 1.0 && v == std::floor(v) && v <= 1e7 ? ""
                                                               : "a whole number from 1 to 10000000";
        case ValueRule::Fraction:
            return v >= 0.0 && v < 1.0 ? "" : "a fraction in [0, 1)";
        case ValueRule::Choice:
            return v >= 0.0 && v == std::floor(v) ? "" : "one of the named choices";
    }
    return "a valid value";
}

}  // namespace hopperlab
