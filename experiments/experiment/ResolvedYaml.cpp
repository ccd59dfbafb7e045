#include "experiment/ResolvedYaml.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <vector>

#include "experiment/EnumNames.h"
#include "experiment/SceneParameters.h"

namespace hopperlab {

namespace {

// The shortest decimal that reads back as the same double: 1.6, not
// yaml-cpp's 1.6000000000000001, and exact where a fixed precision would
// round (0.1 + 0.2 stays 0.30000000000000004). An exponent gets a decimal
// point before it (1.0e+08, not 1e+08), which YAML 1.1 readers such as
// PyYAML need to read a float. yaml-cpp still writes the infinities and
// NaN in YAML's own words (.inf, .nan).
struct Number {
    double v;
};
YAML::Emitter& operator<<(YAML::Emitter& out, Number n) {
    if (!std::isfinite(n.v)) return out << n.v;
    char text[32];
    std::string s(text, std::to_chars(text, text + sizeof text, n.v).ptr);
    if (const auto e = s.find('e'); e != std::string::npos && s.find('.') == std::string::npos) s.insert(e, ".0");
    return out << s;
}

YAML::Emitter& numbers(YAML::Emitter& out, const std::vector<double>& values) {
    out << YAML::Flow << YAML::BeginSeq;
    for (double v : values) out << Number{v};
    return out << YAML::EndSeq;
}

}  // namespace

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
            out << Number{v};
    }
    if (open) out << YAML::EndMap;
    if (!e.scene.hopper.obstacle) out << YAML::Key << "obstacle" << YAML::Value << "none";
    out << YAML::EndMap;
    out << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "duration" << YAML::Value << Number{e.run.duration};
    out << YAML::Key << "warmup" << YAML::Value << Number{e.run.warmup};
    if (e.dtAuto)
        out << YAML::Key << "dt" << YAML::Value << "auto";
    else
        out << YAML::Key << "dt" << YAML::Value << Number{e.run.dt};
    out << YAML::Key << "dt_fraction" << YAML::Value << Number{e.run.dtFraction};
    out << YAML::Key << "samples" << YAML::Value << e.run.samples;
    out << YAML::Key << "seed" << YAML::Value << e.run.seed;
    out << YAML::Key << "integrator" << YAML::Value << integratorName(e.run.integrator);
    out << YAML::Key << "band" << YAML::Value << YAML::BeginMap << YAML::Key << "half_height"
        << YAML::Value << Number{e.run.band.halfHeight} << YAML::Key << "snapshots" << YAML::Value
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
                    out << Number{*v};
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
            out << YAML::Key << "every" << YAML::Value << Number{*s->every};
        } else {
            out << YAML::Key << "times" << YAML::Value << YAML::Flow << YAML::BeginSeq;
            for (double t : s->times) out << Number{t};
            out << YAML::EndSeq;
        }
        indices("samples", s->samples);
        indices("points", s->points);
        out << YAML::Key << "size" << YAML::Value;
        size(s->size);
        if (s->speedMax) out << YAML::Key << "speed_max" << YAML::Value << Number{*s->speedMax};
        out << YAML::EndMap;
    }
    if (const auto& t = e.outputs.trajectory) {
        out << YAML::Key << "trajectory" << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "every" << YAML::Value << Number{t->every};
        indices("samples", t->samples);
        indices("points", t->points);
        out << YAML::Key << "format" << YAML::Value << trajectoryFormatName(t->format);
        out << YAML::EndMap;
    }
    if (!e.outputs.panels.empty()) {
        out << YAML::Key << "panels" << YAML::Value << YAML::BeginSeq;
        for (const PanelOutputs& p : e.outputs.panels) {
            out << YAML::BeginMap << YAML::Key << "time" << YAML::Value << Number{p.time};
            out << YAML::Key << "sample" << YAML::Value << p.sample;
            indices("points", p.points);
            out << YAML::Key << "size" << YAML::Value;
            size(p.size);
            if (p.speedMax) out << YAML::Key << "speed_max" << YAML::Value << Number{*p.speedMax};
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
            if (!p.references.empty()) {
                out << YAML::Key << "references" << YAML::Value << YAML::BeginSeq;
                for (const ReferenceFlowrate& r : p.references) {
                    out << YAML::Flow << YAML::BeginMap << YAML::Key << "label" << YAML::Value << r.label
                        << YAML::Key << "flowrate" << YAML::Value << Number{r.flowrate};
                    if (r.error > 0.0) out << YAML::Key << "error" << YAML::Value << Number{r.error};
                    if (r.x) out << YAML::Key << "x" << YAML::Value << Number{*r.x};
                    out << YAML::EndMap;
                }
                out << YAML::EndSeq;
            }
            out << YAML::EndMap;
        }
        out << YAML::EndSeq;
    }
    out << YAML::EndMap;
    if (const auto& a = e.accuracy) {
        out << YAML::Key << "accuracy" << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "dt_fractions" << YAML::Value;
        numbers(out, a->dtFractions);
        out << YAML::Key << "integrators" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (Integrator i : a->integrators) out << integratorName(i);
        out << YAML::EndSeq;
        out << YAML::Key << "sample_counts" << YAML::Value << YAML::Flow << a->sampleCounts;
        out << YAML::Key << "durations" << YAML::Value;
        numbers(out, a->durations);
        out << YAML::EndMap;
    }
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

}  // namespace hopperlab
